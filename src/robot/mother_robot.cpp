#include "mdock/robot/mother_robot.hpp"

#include <string>
#include <vector>

#include "mdock/util/fail.hpp"
#include "mdock/util/range_check.hpp"

namespace mdock::robot {

namespace {

control::MotherTaskParams CheckedParams(const RobotConfig& config,
                                        const control::Calibration& calibration,
                                        control::DockingMode mode) {
  control::MotherTaskParams params = MotherTaskParamsFor(config, calibration, mode);
  std::vector<std::string> problems;
  for (const std::string& p : params.Validate()) problems.push_back("mother task: " + p);
  if (!problems.empty()) util::FailInvalidArgument("mother robot: " + util::JoinProblems(problems));
  return params;
}

}  // namespace

MotherRobot::MotherRobot(const RobotConfig& config, const control::Calibration& calibration,
                         control::DockingMode mode)
    : params_(CheckedParams(config, calibration, mode)),
      sweep_limit_m_(SweepRadiusM(config) + config.margins.sweep_clearance_m) {}

bool MotherRobot::SweepOccupied(const RangeScan& ring) const {
  return ring.NearestM() < sweep_limit_m_;
}

MotherOutputs MotherRobot::Step(const MotherInputs& in) {
  MotherOutputs out;
  bool arrived = in.message_arrived;
  if (arrived) ++message_counts_.arrived;
  if (in.platform.docking_id != 0 && in.platform.docking_id != docking_id_) {
    out.restarted = true;
    out.restarted_from = task_.state;
    out.restarted_after_steps = steps_;
    docking_id_ = in.platform.docking_id;
    task_ = control::MotherTaskState{};
    begun_ = heard_ = false;
    steps_ = 0;
    last_cause_ = "";
    if (arrived) ++message_counts_.dropped_at_restart;
    arrived = false;  // it may be the last docking's
  }
  if (arrived) {
    latest_ = in.message;
    latest_arrival_steady_s_ = in.message_arrival_steady_s;
    heard_ = true;
  }
  out.sweep_blocked = SweepOccupied(in.proximity);
  if (!begun_ && !in.docking_requested && !arrived) {
    out.waiting = true;
    out.status = Status(in.stamp_clock_s, out.sweep_blocked);
    return out;
  }
  begun_ = true;

  control::MotherInputs m;
  m.new_message = arrived;
  m.message = latest_;
  m.message_age_s = heard_ ? in.stamp_clock_s - latest_.capture_time_s : 1e9;
  m.dt_s = in.dt_s;
  m.child_on_platform = in.platform.child_on_platform;
  m.platform_raised = in.platform.raised;
  m.platform_lowered = in.platform.lowered;
  m.undock_request = in.platform.undock_request;
  const control::MotherStep step = control::StepMother(params_, task_, m);
  message_counts_.accepted += static_cast<std::uint64_t>(step.next.accepted - task_.accepted);
  message_counts_.rejected += static_cast<std::uint64_t>(step.next.rejected - task_.rejected);
  task_ = step.next;
  ++steps_;
  out.transitioned = step.transitioned;
  out.transition = step.transition;
  if (step.transitioned) last_cause_ = step.transition.cause;
  out.message_age_s = m.message_age_s;
  out.platform = step.command.platform;
  out.omega_radps = step.command.omega_radps;
  // The link's watchdog, whatever the machine says: silent too long, no turning.
  if (heard_ && in.steady_s - latest_arrival_steady_s_ > params_.feature_timeout_s) {
    out.stale = out.omega_radps != 0.0;
    out.omega_radps = 0.0;
  }
  // Sweep safety, whatever the machine says: a robot inside her sweep, no turning.
  if (out.sweep_blocked) out.omega_radps = 0.0;
  out.status = Status(in.stamp_clock_s, out.sweep_blocked);
  return out;
}

control::MotherStatus MotherRobot::Status(double stamp_s, bool sweep_blocked) {
  control::MotherStatus status;
  status.seq = ++status_seq_;
  status.stamp_s = stamp_s;
  status.state = task_.state;
  status.served_child_id = served_child_id_;
  status.sweep_blocked = sweep_blocked;
  return status;
}

}  // namespace mdock::robot
