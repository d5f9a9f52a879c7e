// Between the task machines' messages and their DDS (ROS 2) wire types.
#pragma once

#include "geometry_msgs/msg/Twist.h"
#include "mdock_msgs/msg/ImageFeatures.h"
#include "mdock/control/child_control_law.hpp"
#include "mdock/control/mother_task.hpp"

namespace mdock::transport {

// builtin_interfaces/Time from seconds (0 for negative or NaN; to the nearest nanosecond).
builtin_interfaces_msg_dds__Time_ TimeFromSeconds(double t_s);
double SecondsFromTime(const builtin_interfaces_msg_dds__Time_& t);

// The child's command as a Twist: linear.x forward (m/s), angular.z counter-clockwise
// (rad/s), as ROS 2's REP 103 has it.
geometry_msgs_msg_dds__Twist_ TwistFromChildCommand(const control::ChildCommand& c);
control::ChildCommand ChildCommandFromTwist(const geometry_msgs_msg_dds__Twist_& t);
// The mother turns on the spot: angular.z only.
geometry_msgs_msg_dds__Twist_ TwistFromMotherOmega(double omega_radps);

// The features message. frame_id points into static storage ("child_camera"); a received
// message's strings belong to DDS.
mdock_msgs_msg_dds__ImageFeatures_ WireFromFeatureMessage(const control::FeatureMessage& m);
// False (and *out untouched) when the child state on the wire is not one we know.
bool FeatureMessageFromWire(const mdock_msgs_msg_dds__ImageFeatures_& w, control::FeatureMessage* out);

}  // namespace mdock::transport
