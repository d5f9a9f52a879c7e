// DdsType<T> for every IDL type mdock sends (idl/, compiled to C by idlc): the ROS 2 types
// it uses and mdock_msgs.
#pragma once

#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/Twist.h"
#include "mdock/transport/dds.hpp"
#include "mdock_msgs/msg/ImageFeatures.h"
#include "mdock_msgs/msg/MotherStatus.h"
#include "mdock_msgs/msg/PlatformCommand.h"
#include "mdock_msgs/msg/PlatformState.h"
#include "mdock_msgs/msg/StationMission.h"
#include "mdock_msgs/msg/StationState.h"
#include "mdock_msgs/msg/TaskState.h"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/Image.h"
#include "sensor_msgs/msg/LaserScan.h"

namespace mdock::transport {

MDOCK_DDS_TYPE(geometry_msgs_msg_dds__Twist_);
MDOCK_DDS_TYPE(nav_msgs_msg_dds__Odometry_);
MDOCK_DDS_TYPE(sensor_msgs_msg_dds__Image_);
MDOCK_DDS_TYPE(mdock_msgs_msg_dds__ImageFeatures_);
MDOCK_DDS_TYPE(mdock_msgs_msg_dds__PlatformCommand_);
MDOCK_DDS_TYPE(mdock_msgs_msg_dds__PlatformState_);
MDOCK_DDS_TYPE(mdock_msgs_msg_dds__TaskState_);
MDOCK_DDS_TYPE(mdock_msgs_msg_dds__MotherStatus_);
MDOCK_DDS_TYPE(mdock_msgs_msg_dds__StationMission_);
MDOCK_DDS_TYPE(mdock_msgs_msg_dds__StationState_);
MDOCK_DDS_TYPE(sensor_msgs_msg_dds__LaserScan_);

// Short names for the wire types.
namespace wire {
using Twist = geometry_msgs_msg_dds__Twist_;
using Odometry = nav_msgs_msg_dds__Odometry_;
using Image = sensor_msgs_msg_dds__Image_;
using ImageFeatures = mdock_msgs_msg_dds__ImageFeatures_;
using PlatformCommand = mdock_msgs_msg_dds__PlatformCommand_;
using PlatformState = mdock_msgs_msg_dds__PlatformState_;
using TaskState = mdock_msgs_msg_dds__TaskState_;
using MotherStatus = mdock_msgs_msg_dds__MotherStatus_;
using StationMission = mdock_msgs_msg_dds__StationMission_;
using StationState = mdock_msgs_msg_dds__StationState_;
using LaserScan = sensor_msgs_msg_dds__LaserScan_;
using Time = builtin_interfaces_msg_dds__Time_;
}  // namespace wire

}  // namespace mdock::transport
