#include "mdock/transport/team_codec.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "mdock/transport/codec.hpp"

namespace mdock::transport {

namespace {

char kMotherBaseFrame[] = "mother_base_link";
char kStationFrame[] = "station";
constexpr double kTwoPi = 6.283185307179586;

bool IdOk(std::uint32_t id) { return id <= static_cast<std::uint32_t>(control::kMaxTeamChildren); }

}  // namespace

mdock_msgs_msg_dds__MotherStatus_ WireFromMotherStatus(const control::MotherStatus& s) {
  mdock_msgs_msg_dds__MotherStatus_ w{};
  w.header.stamp = TimeFromSeconds(s.stamp_s);
  w.header.frame_id = kMotherBaseFrame;
  w.seq = s.seq;
  w.mother_state = static_cast<uint8_t>(s.state);
  w.station_state = s.station_state;
  w.served_child_id = static_cast<uint8_t>(s.served_child_id);
  w.release_child_id = static_cast<uint8_t>(s.release_child_id);
  w.release_park_given = s.release_park.given;
  w.release_park.x = s.release_park.x_m;
  w.release_park.y = s.release_park.y_m;
  w.release_park.theta = s.release_park.yaw_rad;
  w.sweep_blocked = s.sweep_blocked;
  w.halted = s.halted;
  return w;
}

bool MotherStatusFromWire(const mdock_msgs_msg_dds__MotherStatus_& w, control::MotherStatus* out) {
  if (w.mother_state > static_cast<uint8_t>(control::MotherState::kFailed)) return false;
  if (w.station_state > static_cast<uint8_t>(control::StationState::kDone)) return false;
  if (!IdOk(w.served_child_id) || !IdOk(w.release_child_id)) return false;
  if (w.release_park_given &&
      !(std::isfinite(w.release_park.x) && std::isfinite(w.release_park.y) &&
        std::isfinite(w.release_park.theta)))
    return false;
  control::MotherStatus s;
  s.seq = w.seq;
  s.stamp_s = SecondsFromTime(w.header.stamp);
  s.state = static_cast<control::MotherState>(w.mother_state);
  s.station_state = w.station_state;
  s.served_child_id = w.served_child_id;
  s.release_child_id = w.release_child_id;
  s.release_park = {w.release_park_given, w.release_park.x, w.release_park.y, w.release_park.theta};
  s.sweep_blocked = w.sweep_blocked;
  s.halted = w.halted;
  *out = s;
  return true;
}

mdock_msgs_msg_dds__StationMission_ WireFromMission(const MissionMessage& m, double stamp_s) {
  mdock_msgs_msg_dds__StationMission_ w{};
  w.header.stamp = TimeFromSeconds(stamp_s);
  w.header.frame_id = kStationFrame;
  w.docking_id = m.docking_id;
  w.retrieve_mask = m.mission.retrieve_mask;
  w.deploy_mask = m.mission.deploy_mask;
  w.policy = static_cast<uint8_t>(m.mission.policy);
  for (int i = 0; i < control::kMaxTeamChildren; ++i)
    w.stowed_capsule[i] = static_cast<int8_t>(m.stowed[i] >= 0 ? m.stowed[i] : -1);
  return w;
}

bool MissionFromWire(const mdock_msgs_msg_dds__StationMission_& w, MissionMessage* out) {
  const std::uint32_t ids = (1u << control::kMaxTeamChildren) - 1u;
  if ((w.retrieve_mask | w.deploy_mask) & ~ids) return false;
  if (w.policy > static_cast<uint8_t>(control::GrantPolicy::kPriority)) return false;
  MissionMessage m;
  m.docking_id = w.docking_id;
  m.mission.retrieve_mask = w.retrieve_mask;
  m.mission.deploy_mask = w.deploy_mask;
  m.mission.policy = static_cast<control::GrantPolicy>(w.policy);
  for (int i = 0; i < control::kMaxTeamChildren; ++i) {
    if (w.stowed_capsule[i] < -1 || w.stowed_capsule[i] >= control::kMaxCapsules) return false;
    m.stowed[i] = w.stowed_capsule[i];
  }
  *out = m;
  return true;
}

mdock_msgs_msg_dds__StationState_ WireFromStation(const control::StationTaskState& s, int capsules,
                                                  std::uint32_t docking_id, const char* cause,
                                                  double stamp_s) {
  mdock_msgs_msg_dds__StationState_ w{};
  w.header.stamp = TimeFromSeconds(stamp_s);
  w.header.frame_id = kStationFrame;
  w.docking_id = docking_id;
  w.state = static_cast<uint8_t>(s.state);
  w.state_name = const_cast<char*>(control::ToString(s.state));
  w.cause = const_cast<char*>(cause ? cause : "");
  w.current_child_id = static_cast<uint8_t>(s.current);
  w.mother_state = static_cast<uint8_t>(s.mother.state);
  w.capsules = static_cast<uint8_t>(capsules);
  for (int k = 0; k < control::kMaxCapsules; ++k)
    w.capsule_child[k] = static_cast<uint8_t>(s.capsule_child[k]);
  for (int i = 0; i < control::kMaxTeamChildren; ++i) {
    const control::ChildRecord& r = s.children[i];
    w.job[i] = static_cast<uint8_t>(r.job);
    w.capsule[i] = static_cast<int8_t>(r.capsule);
    w.failure[i] = static_cast<uint8_t>(r.failure);
    w.serves[i] = static_cast<uint8_t>(std::min(r.serves, 255));
    w.wait_s[i] = r.wait_s;
    w.finished_s[i] = r.finished_s;
  }
  return w;
}

bool StationFromWire(const mdock_msgs_msg_dds__StationState_& w, StationReport* out) {
  if (w.state > static_cast<uint8_t>(control::StationState::kDone)) return false;
  if (w.mother_state > static_cast<uint8_t>(control::MotherState::kFailed)) return false;
  if (!IdOk(w.current_child_id) || w.capsules > control::kMaxCapsules) return false;
  StationReport r;
  r.docking_id = w.docking_id;
  r.peers = w.peers;
  r.cause = w.cause ? w.cause : "";
  control::StationTaskState& s = r.station;
  s.state = static_cast<control::StationState>(w.state);
  s.current = w.current_child_id;
  s.mother.state = static_cast<control::MotherState>(w.mother_state);
  for (int k = 0; k < control::kMaxCapsules; ++k) {
    if (!IdOk(w.capsule_child[k])) return false;
    s.capsule_child[k] = w.capsule_child[k];
  }
  for (int i = 0; i < control::kMaxTeamChildren; ++i) {
    control::ChildRecord& c = s.children[i];
    if (w.job[i] > static_cast<uint8_t>(control::ChildJob::kFailed)) return false;
    if (w.failure[i] > static_cast<uint8_t>(control::FailureCause::kChildFailed)) return false;
    if (w.capsule[i] < -1 || w.capsule[i] >= control::kMaxCapsules) return false;
    if (!std::isfinite(w.wait_s[i]) || !std::isfinite(w.finished_s[i])) return false;
    c.job = static_cast<control::ChildJob>(w.job[i]);
    c.capsule = w.capsule[i];
    c.failure = static_cast<control::FailureCause>(w.failure[i]);
    c.serves = w.serves[i];
    c.wait_s = w.wait_s[i];
    c.finished_s = w.finished_s[i];
  }
  *out = std::move(r);
  return true;
}

sensor_msgs_msg_dds__LaserScan_ WireFromRangeScan(
    const robot::RangeScan& scan, double range_max_m, const char* frame_id, double stamp_s,
    std::array<float, robot::RangeScan::kMaxBeams>* storage) {
  sensor_msgs_msg_dds__LaserScan_ w{};
  w.header.stamp = TimeFromSeconds(stamp_s);
  w.header.frame_id = const_cast<char*>(frame_id);
  const int beams = std::max(0, std::min(scan.beams, robot::RangeScan::kMaxBeams));
  w.angle_min = 0.0f;
  w.angle_increment = beams > 0 ? static_cast<float>(kTwoPi / beams) : 0.0f;
  w.angle_max = beams > 0 ? static_cast<float>(kTwoPi * (beams - 1) / beams) : 0.0f;
  w.range_min = 0.0f;
  w.range_max = static_cast<float>(range_max_m);
  for (int i = 0; i < beams; ++i) (*storage)[i] = static_cast<float>(scan.range_m[i]);
  w.ranges._buffer = storage->data();
  w.ranges._length = w.ranges._maximum = static_cast<uint32_t>(beams);
  w.ranges._release = false;
  return w;
}

bool RangeScanFromWire(const sensor_msgs_msg_dds__LaserScan_& w, robot::RangeScan* out) {
  const std::uint32_t beams = w.ranges._length;
  if (beams > static_cast<std::uint32_t>(robot::RangeScan::kMaxBeams)) return false;
  if (beams > 0) {
    if (!w.ranges._buffer) return false;
    const double step = kTwoPi / beams;
    if (std::abs(w.angle_min) > 1e-4 || std::abs(w.angle_increment - step) > 1e-4) return false;
  }
  robot::RangeScan s;
  s.beams = static_cast<int>(beams);
  for (std::uint32_t i = 0; i < beams; ++i) {
    const float r = w.ranges._buffer[i];
    // NaN is an invalid reading (REP 117) and -inf one too near to measure: for a safety
    // ring both are an obstacle at once, never a clear beam.
    s.range_m[i] = std::isnan(r) ? 0.0 : std::max(0.0, static_cast<double>(r));
  }
  *out = s;
  return true;
}

}  // namespace mdock::transport
