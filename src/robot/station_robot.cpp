#include "mdock/robot/station_robot.hpp"

#include "mdock/util/fail.hpp"
#include "mdock/util/range_check.hpp"

namespace mdock::robot {

namespace {

control::StationParams ParamsFor(const RobotConfig& config, const control::Calibration& calibration,
                                 control::DockingMode mode, const StationConfig& station) {
  control::StationParams p;
  p.mother = MotherTaskParamsFor(config, calibration, mode);
  p.camera = config.camera;
  p.mount = config.mount();
  p.mother_centre_behind_ih_m = -LayOutStation(config.team).ih_x_m;
  // The corridor: the served child's width and 15 cm more either side (its path curves).
  p.corridor_half_width_m = config.team.child_width_m + 0.15;
  p.capsules = station.capsules;
  p.max_retries = station.max_retries;
  p.serve_s = station.serve_s;
  p.lost_s = station.lost_s;
  std::vector<std::string> problems;
  for (const std::string& e : p.Validate()) problems.push_back("station: " + e);
  if (!problems.empty()) util::FailInvalidArgument("mother robot: " + util::JoinProblems(problems));
  return p;
}

}  // namespace

StationRobot::StationRobot(const RobotConfig& config, const control::Calibration& calibration,
                           control::DockingMode mode, const StationConfig& station,
                           const control::StationMission& mission,
                           const std::array<int, control::kMaxTeamChildren>& stowed)
    : params_(ParamsFor(config, calibration, mode, station)),
      sweep_limit_m_(SweepRadiusM(config) + config.margins.sweep_clearance_m) {
  std::vector<std::string> problems;
  task_ = control::StartMission(params_, mission, stowed, &problems);
  if (!problems.empty()) util::FailInvalidArgument(util::JoinProblems(problems));
}

StationRobotOutputs StationRobot::Step(const StationRobotInputs& in) {
  control::StationInputs s;
  s.dt_s = in.dt_s;
  for (int i = 0; i < control::kMaxTeamChildren; ++i) {
    if (!in.arrived[i]) continue;
    s.links[i].arrived = true;
    s.links[i].message = in.messages[i];
    s.links[i].age_s = in.stamp_clock_s - in.messages[i].capture_time_s;
    heard_[i] = true;
    arrival_steady_s_[i] = in.steady_s;
  }
  s.child_on_platform = in.platform.child_on_platform;
  s.platform_raised = in.platform.raised;
  s.platform_lowered = in.platform.lowered;
  s.yaw_rad = in.yaw_rad;
  const control::StationStep step = control::StepStation(params_, task_, s);
  task_ = step.next;

  StationRobotOutputs out;
  out.omega_radps = step.command.omega_radps;
  out.platform = step.command.platform;
  out.platform_capsule = step.command.platform_capsule;
  out.transfer = step.command.transfer;
  out.transfer_capsule = step.command.transfer_capsule;
  out.transitioned = step.transitioned;
  out.transition = step.transition;
  out.mother_transitioned = step.mother_transitioned;
  out.mother_transition = step.mother_transition;
  // The served child's link is dead: no turning on its last word.
  const std::uint32_t served = step.command.served_child_id;
  if (served != 0 && heard_[served - 1] &&
      in.steady_s - arrival_steady_s_[served - 1] > params_.mother.feature_timeout_s) {
    out.stale = out.omega_radps != 0.0;
    out.omega_radps = 0.0;
  }
  out.sweep_blocked = in.proximity.NearestM() < sweep_limit_m_;
  if (out.sweep_blocked) out.omega_radps = 0.0;

  control::MotherStatus& status = out.status;
  status.seq = ++status_seq_;
  status.stamp_s = in.stamp_clock_s;
  status.state = task_.mother.state;
  status.served_child_id = served;
  status.release_child_id = step.command.release_child_id;
  status.release_park = step.command.release_park;
  status.sweep_blocked = out.sweep_blocked;
  status.station_state = static_cast<std::uint8_t>(task_.state);
  return out;
}

}  // namespace mdock::robot
