// Between the task machines' messages and their DDS (ROS 2) wire types.
#pragma once

#include <cstdint>
#include <string>

#include "geometry_msgs/msg/Twist.h"
#include "mdock/control/child_control_law.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/control/station_task.hpp"
#include "mdock/robot/messages.hpp"
#include "mdock_msgs/msg/ImageFeatures.h"
#include "mdock_msgs/msg/PlatformCommand.h"
#include "mdock_msgs/msg/PlatformState.h"
#include "mdock_msgs/msg/TaskState.h"
#include "nav_msgs/msg/Odometry.h"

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
// False (and *out untouched) when the child state on the wire is not one we know, or a
// feature is not a finite number.
bool FeatureMessageFromWire(const mdock_msgs_msg_dds__ImageFeatures_& w,
                            control::FeatureMessage* out);

// A robot's task state as it goes on the wire (mdock_msgs/TaskState). Strings point into
// static storage (the task machines' state names and transition causes).
enum class Robot : std::uint8_t { kChild = 0, kMother = 1 };
struct TaskReport {
  Robot robot = Robot::kChild;
  control::DockingMode mode = control::DockingMode::kCoordinated;
  std::uint8_t state = 0;  // control::ChildState or control::MotherState
  control::FailureCause failure = control::FailureCause::kNone;
  std::string cause;
  std::uint32_t steps = 0, frames = 0, frames_found = 0, rejected = 0, c4_events = 0, retries = 0;
  std::uint32_t peers = 0;  // the features link's other end is there when >= 1
  std::uint32_t docking_id = 0;
  double stamp_s = 0.0;
  control::ChildState child_state() const { return static_cast<control::ChildState>(state); }
  control::MotherState mother_state() const { return static_cast<control::MotherState>(state); }
};
mdock_msgs_msg_dds__TaskState_ WireFromChildTask(const control::ChildTaskState& s,
                                                 control::DockingMode mode, const char* cause,
                                                 std::uint32_t steps, std::uint32_t frames,
                                                 std::uint32_t frames_found, double stamp_s);
mdock_msgs_msg_dds__TaskState_ WireFromMotherTask(const control::MotherTaskState& s,
                                                  control::DockingMode mode, const char* cause,
                                                  std::uint32_t steps, std::uint32_t taken,
                                                  double stamp_s);
// False (and *out untouched) for a robot, mode, state or failure we do not know.
bool TaskReportFromWire(const mdock_msgs_msg_dds__TaskState_& w, TaskReport* out);

// The lifting platform's sensors.
using robot::PlatformReading;
mdock_msgs_msg_dds__PlatformState_ WireFromPlatformReading(const PlatformReading& r,
                                                           double stamp_s);
PlatformReading PlatformReadingFromWire(const mdock_msgs_msg_dds__PlatformState_& w);

// capsule: a team's raise goes to this capsule's level (0-based); -1 the top.
mdock_msgs_msg_dds__PlatformCommand_ WireFromPlatformCommand(control::PlatformCommand c,
                                                             double stamp_s, int capsule = -1);
// False for a command or capsule we do not know.
bool PlatformCommandFromWire(const mdock_msgs_msg_dds__PlatformCommand_& w,
                             control::PlatformCommand* out, int* capsule = nullptr);

// Planar odometry: the child's base in the odom frame (x forward at the start, y left).
struct PlanarOdometry {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double v_mps = 0.0, omega_radps = 0.0;
};
// frame_id "odom", child_frame_id "child_base_link"; orientation a quaternion about z.
nav_msgs_msg_dds__Odometry_ WireFromOdometry(const PlanarOdometry& o, double stamp_s);
PlanarOdometry OdometryFromWire(const nav_msgs_msg_dds__Odometry_& w);
// What the encoders report between two odometry poses: the signed distance along the
// mean heading and the turn (wrapped to (-pi, pi]), as control::ChildInputs takes them.
void OdometryIncrement(const PlanarOdometry& from, const PlanarOdometry& to, double* distance_m,
                       double* yaw_rad);

}  // namespace mdock::transport
