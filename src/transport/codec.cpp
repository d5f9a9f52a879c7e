#include "mdock/transport/codec.hpp"

#include <cmath>

namespace mdock::transport {

namespace {

char kCameraFrame[] = "child_camera";

}  // namespace

builtin_interfaces_msg_dds__Time_ TimeFromSeconds(double t_s) {
  builtin_interfaces_msg_dds__Time_ t{};
  if (!(t_s > 0.0)) return t;
  double whole = std::floor(t_s);
  long long ns = std::llround((t_s - whole) * 1e9);
  if (ns >= 1000000000LL) {  // rounded up to the next second
    whole += 1.0;
    ns -= 1000000000LL;
  }
  t.sec = static_cast<int32_t>(whole);
  t.nanosec = static_cast<uint32_t>(ns);
  return t;
}

double SecondsFromTime(const builtin_interfaces_msg_dds__Time_& t) {
  return static_cast<double>(t.sec) + static_cast<double>(t.nanosec) * 1e-9;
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
  return w;
}

bool FeatureMessageFromWire(const mdock_msgs_msg_dds__ImageFeatures_& w, control::FeatureMessage* out) {
  if (w.child_state > static_cast<uint8_t>(control::ChildState::kFailed)) return false;
  control::FeatureMessage m;
  m.seq = w.seq;
  m.capture_time_s = SecondsFromTime(w.header.stamp);
  m.features = {w.found, w.uh_px, w.vh_px, w.kh, w.su_px};
  m.child_state = static_cast<control::ChildState>(w.child_state);
  *out = m;
  return true;
}

}  // namespace mdock::transport
