#include "mdock/transport/codec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "mdock/util/angles.hpp"

namespace mdock::transport {

namespace {

char kCameraFrame[] = "child_camera";
char kChildBaseFrame[] = "child_base_link";
char kOdomFrame[] = "odom";
char kMotherBaseFrame[] = "mother_base_link";
char kStationFrame[] = "station";

}  // namespace

builtin_interfaces_msg_dds__Time_ TimeFromSeconds(double t_s) {
  builtin_interfaces_msg_dds__Time_ t{};
  // sec carries the seconds since 1970 as an unsigned 32-bit count (its bits in the int32
  // field), so that stamps stay ordered past 2038-01-19 (until 2106); later or non-finite
  // times saturate. Every conversion is checked first: none is undefined.
  constexpr double kLastSecond = 4294967295.0;
  if (!(t_s > 0.0)) return t;
  if (t_s >= kLastSecond) {
    const std::uint32_t last = UINT32_MAX;
    std::memcpy(&t.sec, &last, sizeof last);
    return t;
  }
  double whole = std::floor(t_s);
  long long ns = std::llround((t_s - whole) * 1e9);
  if (ns >= 1000000000LL) {  // rounded up to the next second
    whole += 1.0;
    ns -= 1000000000LL;
  }
  const auto seconds = static_cast<std::uint32_t>(std::min(whole, kLastSecond));
  std::memcpy(&t.sec, &seconds, sizeof seconds);
  t.nanosec = static_cast<uint32_t>(ns);
  return t;
}

double SecondsFromTime(const builtin_interfaces_msg_dds__Time_& t) {
  std::uint32_t seconds = 0;
  std::memcpy(&seconds, &t.sec, sizeof seconds);
  return static_cast<double>(seconds) + static_cast<double>(t.nanosec) * 1e-9;
}

geometry_msgs_msg_dds__Twist_ TwistFromChildCommand(const control::ChildCommand& c) {
  geometry_msgs_msg_dds__Twist_ t{};
  t.linear.x = c.v_mps;
  t.angular.z = c.omega_radps;
  return t;
}

control::ChildCommand ChildCommandFromTwist(const geometry_msgs_msg_dds__Twist_& t) {
  return {t.linear.x, t.angular.z};
}

geometry_msgs_msg_dds__Twist_ TwistFromMotherOmega(double omega_radps) {
  geometry_msgs_msg_dds__Twist_ t{};
  t.angular.z = omega_radps;
  return t;
}

mdock_msgs_msg_dds__ImageFeatures_ WireFromFeatureMessage(const control::FeatureMessage& m) {
  mdock_msgs_msg_dds__ImageFeatures_ w{};
  w.header.stamp = TimeFromSeconds(m.capture_time_s);
  w.header.frame_id = kCameraFrame;
  w.seq = m.seq;
  w.found = m.features.found;
  w.uh_px = m.features.uh_px;
  w.vh_px = m.features.vh_px;
  w.kh = m.features.kh;
  w.su_px = m.features.su_px;
  w.child_state = static_cast<uint8_t>(m.child_state);
  w.child_id = static_cast<uint8_t>(m.child_id);
  w.priority = m.priority;
  w.failure = static_cast<uint8_t>(m.failure);
  return w;
}

bool FeatureMessageFromWire(const mdock_msgs_msg_dds__ImageFeatures_& w,
                            control::FeatureMessage* out) {
  if (w.child_state > static_cast<uint8_t>(control::ChildState::kFailed)) return false;
  if (w.child_id > control::kMaxTeamChildren) return false;
  if (w.failure > static_cast<uint8_t>(control::FailureCause::kChildFailed)) return false;
  // A child never sends NaN or infinity; one on the wire would reach the mother's turn.
  if (!std::isfinite(w.uh_px) || !std::isfinite(w.vh_px) || !std::isfinite(w.kh) ||
      !std::isfinite(w.su_px)) {
    return false;
  }
  control::FeatureMessage m;
  m.seq = w.seq;
  m.capture_time_s = SecondsFromTime(w.header.stamp);
  m.features = {w.found, w.uh_px, w.vh_px, w.kh, w.su_px};
  m.child_state = static_cast<control::ChildState>(w.child_state);
  m.child_id = w.child_id;
  m.priority = w.priority;
  m.failure = static_cast<control::FailureCause>(w.failure);
  *out = m;
  return true;
}

namespace {

// What both robots' task states carry.
mdock_msgs_msg_dds__TaskState_ TaskStateWire(Robot robot, char* frame, control::DockingMode mode,
                                             std::uint8_t state, const char* state_name,
                                             control::FailureCause failure, const char* cause,
                                             std::uint32_t steps, double stamp_s) {
  mdock_msgs_msg_dds__TaskState_ w{};
  w.header.stamp = TimeFromSeconds(stamp_s);
  w.header.frame_id = frame;
  w.robot = static_cast<uint8_t>(robot);
  w.mode = static_cast<uint8_t>(mode);
  w.state = state;
  w.state_name = const_cast<char*>(state_name);
  w.failure = static_cast<uint8_t>(failure);
  w.cause = const_cast<char*>(cause ? cause : "");
  w.steps = steps;
  return w;
}

}  // namespace

mdock_msgs_msg_dds__TaskState_ WireFromChildTask(const control::ChildTaskState& s,
                                                 control::DockingMode mode, const char* cause,
                                                 std::uint32_t steps, std::uint32_t frames,
                                                 std::uint32_t frames_found, double stamp_s) {
  mdock_msgs_msg_dds__TaskState_ w =
      TaskStateWire(Robot::kChild, kChildBaseFrame, mode, static_cast<uint8_t>(s.state),
                    control::ToString(s.state), s.failure, cause, steps, stamp_s);
  w.frames = frames;
  w.frames_found = frames_found;
  w.c4_events = static_cast<uint32_t>(s.c4_events);
  w.retries = static_cast<uint32_t>(s.retries);
  return w;
}

mdock_msgs_msg_dds__TaskState_ WireFromMotherTask(const control::MotherTaskState& s,
                                                  control::DockingMode mode, const char* cause,
                                                  std::uint32_t steps, std::uint32_t taken,
                                                  double stamp_s) {
  mdock_msgs_msg_dds__TaskState_ w =
      TaskStateWire(Robot::kMother, kMotherBaseFrame, mode, static_cast<uint8_t>(s.state),
                    control::ToString(s.state), s.failure, cause, steps, stamp_s);
  w.frames = taken;
  w.frames_found = static_cast<uint32_t>(s.accepted);
  w.rejected = static_cast<uint32_t>(s.rejected);
  return w;
}

bool TaskReportFromWire(const mdock_msgs_msg_dds__TaskState_& w, TaskReport* out) {
  if (w.robot > static_cast<uint8_t>(Robot::kMother)) return false;
  if (w.mode > static_cast<uint8_t>(control::DockingMode::kIndependent)) return false;
  const uint8_t last_state = w.robot == static_cast<uint8_t>(Robot::kChild)
                                 ? static_cast<uint8_t>(control::ChildState::kFailed)
                                 : static_cast<uint8_t>(control::MotherState::kFailed);
  if (w.state > last_state) return false;
  if (w.failure > static_cast<uint8_t>(control::FailureCause::kChildFailed)) return false;
  TaskReport r;
  r.robot = static_cast<Robot>(w.robot);
  r.mode = static_cast<control::DockingMode>(w.mode);
  r.state = w.state;
  r.failure = static_cast<control::FailureCause>(w.failure);
  r.cause = w.cause ? w.cause : "";
  r.steps = w.steps;
  r.frames = w.frames;
  r.frames_found = w.frames_found;
  r.rejected = w.rejected;
  r.c4_events = w.c4_events;
  r.retries = w.retries;
  r.peers = w.peers;
  r.docking_id = w.docking_id;
  r.stamp_s = SecondsFromTime(w.header.stamp);
  *out = std::move(r);
  return true;
}

mdock_msgs_msg_dds__PlatformState_ WireFromPlatformReading(const PlatformReading& r,
                                                           double stamp_s) {
  mdock_msgs_msg_dds__PlatformState_ w{};
  w.header.stamp = TimeFromSeconds(stamp_s);
  w.header.frame_id = kStationFrame;
  w.position = r.position;
  w.raised = r.raised;
  w.lowered = r.lowered;
  w.child_on_platform = r.child_on_platform;
  w.undock_request = r.undock_request;
  w.docking_id = r.docking_id;
  w.child_held = r.child_held;
  for (std::size_t k = 0; k < r.capsule_child.size(); ++k) w.capsule_child[k] = r.capsule_child[k];
  return w;
}

PlatformReading PlatformReadingFromWire(const mdock_msgs_msg_dds__PlatformState_& w) {
  PlatformReading r{w.position,       w.raised,     w.lowered,   w.child_on_platform,
                    w.undock_request, w.docking_id, w.child_held};
  for (std::size_t k = 0; k < r.capsule_child.size(); ++k) r.capsule_child[k] = w.capsule_child[k];
  return r;
}

mdock_msgs_msg_dds__PlatformCommand_ WireFromPlatformCommand(control::PlatformCommand c,
                                                             double stamp_s, int capsule) {
  mdock_msgs_msg_dds__PlatformCommand_ w{};
  w.header.stamp = TimeFromSeconds(stamp_s);
  w.header.frame_id = kStationFrame;
  w.command = static_cast<uint8_t>(c);
  w.capsule = static_cast<int8_t>(capsule >= 0 && capsule < control::kMaxCapsules ? capsule : -1);
  return w;
}

bool PlatformCommandFromWire(const mdock_msgs_msg_dds__PlatformCommand_& w,
                             control::PlatformCommand* out, int* capsule) {
  if (w.command > static_cast<uint8_t>(control::PlatformCommand::kLower)) return false;
  if (w.capsule < -1 || w.capsule >= control::kMaxCapsules) return false;
  *out = static_cast<control::PlatformCommand>(w.command);
  if (capsule) *capsule = w.capsule;
  return true;
}

nav_msgs_msg_dds__Odometry_ WireFromOdometry(const PlanarOdometry& o, double stamp_s) {
  nav_msgs_msg_dds__Odometry_ w{};
  w.header.stamp = TimeFromSeconds(stamp_s);
  w.header.frame_id = kOdomFrame;
  w.child_frame_id = kChildBaseFrame;
  w.pose.pose.position.x = o.x_m;
  w.pose.pose.position.y = o.y_m;
  w.pose.pose.orientation.z = std::sin(o.yaw_rad / 2.0);
  w.pose.pose.orientation.w = std::cos(o.yaw_rad / 2.0);
  w.twist.twist.linear.x = o.v_mps;
  w.twist.twist.angular.z = o.omega_radps;
  return w;
}

PlanarOdometry OdometryFromWire(const nav_msgs_msg_dds__Odometry_& w) {
  const auto& q = w.pose.pose.orientation;
  PlanarOdometry o;
  o.x_m = w.pose.pose.position.x;
  o.y_m = w.pose.pose.position.y;
  // Yaw of a general quaternion (a planar robot's has x = y = 0).
  o.yaw_rad = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  o.v_mps = w.twist.twist.linear.x;
  o.omega_radps = w.twist.twist.angular.z;
  return o;
}

void OdometryIncrement(const PlanarOdometry& from, const PlanarOdometry& to, double* distance_m,
                       double* yaw_rad) {
  const double turn = util::WrapToPi(to.yaw_rad - from.yaw_rad);
  const double mean_heading = from.yaw_rad + turn / 2.0;
  *distance_m =
      (to.x_m - from.x_m) * std::cos(mean_heading) + (to.y_m - from.y_m) * std::sin(mean_heading);
  *yaw_rad = turn;
}

}  // namespace mdock::transport
