#include "mdock/control/child_task.hpp"

#include <algorithm>
#include <cmath>

#include "mdock/util/angles.hpp"
#include "mdock/util/range_check.hpp"
#include "thresholds.hpp"

namespace mdock::control {

const char* ToString(ChildState s) {
  switch (s) {
    case ChildState::kLinking: return "linking";
    case ChildState::kApproaching: return "approaching";
    case ChildState::kMatching: return "matching";
    case ChildState::kDirected: return "directed";
    case ChildState::kBackingOff: return "backing_off";
    case ChildState::kRepositioning: return "repositioning";
    case ChildState::kClearing: return "clearing";
    case ChildState::kWaiting: return "waiting";
    case ChildState::kParking: return "parking";
    case ChildState::kDocked: return "docked";
    case ChildState::kUndocking: return "undocking";
    case ChildState::kUndocked: return "undocked";
    case ChildState::kFailed: return "failed";
  }
  return "unknown";
}

int PaperCState(ChildState s) {
  switch (s) {
    case ChildState::kLinking: return 1;
    case ChildState::kApproaching: return 2;
    case ChildState::kMatching: return 3;
    case ChildState::kDirected: return 4;
    default: return 0;
  }
}

bool IsTerminal(ChildState s) {
  return s == ChildState::kDocked || s == ChildState::kUndocked || s == ChildState::kFailed;
}

const char* ToString(RepositionPhase p) {
  switch (p) {
    case RepositionPhase::kBackOff: return "back_off";
    case RepositionPhase::kTurnToGoal: return "turn_to_goal";
    case RepositionPhase::kDriveToGoal: return "drive_to_goal";
    case RepositionPhase::kFaceBenchmark: return "face_benchmark";
    case RepositionPhase::kTurnToHeading: return "turn_to_heading";
  }
  return "unknown";
}

const char* ToString(FailureCause c) {
  switch (c) {
    case FailureCause::kNone: return "none";
    case FailureCause::kNotFound: return "not_found";
    case FailureCause::kLost: return "lost";
    case FailureCause::kTimeout: return "timeout";
    case FailureCause::kCollision: return "collision";
    case FailureCause::kMisaligned: return "misaligned";
    case FailureCause::kChildFailed: return "child_failed";
  }
  return "unknown";
}

const char* ToString(DockingMode m) {
  return m == DockingMode::kCoordinated ? "coordinated" : "independent";
}

std::vector<std::string> ChildTaskParams::Validate() const {
  std::vector<std::string> e;
  using util::Bound;
  using util::CheckRange;
  if (mode != DockingMode::kCoordinated && mode != DockingMode::kIndependent) {
    e.push_back("mode: must be coordinated or independent, got " +
                std::to_string(static_cast<int>(mode)));
  }
  CheckRange(e, "camera.width_px", camera.width_px, 1, 1 << 16);
  CheckRange(e, "camera.height_px", camera.height_px, 1, 1 << 16);
  CheckRange(e, "camera.kx_px", camera.kx_px, 0.0, 1e6, Bound::kOpen);
  CheckRange(e, "camera.ky_px", camera.ky_px, 0.0, 1e6, Bound::kOpen);
  CheckRange(e, "camera.u0_px", camera.u0_px, -0.5, camera.width_px - 0.5);
  CheckRange(e, "camera.v0_px", camera.v0_px, -0.5, camera.height_px - 0.5);
  CheckRange(e, "mount.tilt_rad", mount.tilt_rad, 0.0, 0.5 * 3.14159265358979323846, Bound::kOpen,
             Bound::kOpen);
  CheckRange(e, "mount.benchmark_height_m", mount.benchmark_height_m, 0.0, 100.0, Bound::kOpen);
  CheckRange(e, "tolerances.du_px", tolerances.du_px, 0.0, 1e4, Bound::kOpen);
  CheckRange(e, "tolerances.dk", tolerances.dk, 0.0, 10.0, Bound::kOpen);
  CheckRange(e, "tolerances.seu_px", tolerances.seu_px, 0.0, 1e6, Bound::kOpen);
  for (const std::string& problem : calibration.Validate()) e.push_back("calibration." + problem);
  if (std::isfinite(tolerances.seu_px) && std::isfinite(calibration.seu_px) &&
      std::fabs(tolerances.seu_px - calibration.seu_px) > 1.0) {
    e.push_back("tolerances.seu_px: must match calibration.seu_px (" +
                std::to_string(calibration.seu_px) + ") within 1 px, got " +
                std::to_string(tolerances.seu_px));
  }

  // What follows from the rest of the configuration.
  CheckRange(e, "gains.gate_radius_m", gains.gate_radius_m, 0.0, 10.0, Bound::kOpen);
  CheckRange(e, "gains.child_front_half_width_m", gains.child_front_half_width_m, 0.0, 5.0);
  CheckRange(e, "gains.mother_centre_behind_ih_m", gains.mother_centre_behind_ih_m, 0.0, 10.0);
  CheckRange(e, "gains.su_depth_px_m", gains.su_depth_px_m, 0.0, 1e6);
  CheckRange(e, "directed_distance_m", directed_distance_m, 0.0, 10.0, Bound::kOpen);
  CheckRange(e, "directed_front_clearance_m", directed_front_clearance_m, 0.0, 1.0);
  CheckRange(e, "camera_forward_m", camera_forward_m, -10.0, 10.0);
  CheckRange(e, "entry_spare_m", entry_spare_m, 0.0, 10.0);
  CheckRange(e, "clear_range_m", clear_range_m, 0.0, 10.0);
  CheckRange(e, "turn_clearance_m", turn_clearance_m, 0.0, 10.0);
  CheckRange(e, "standoff_radius_m", standoff_radius_m, 0.0, 100.0);
  CheckRange(e, "timeouts.total_s", timeouts.total_s, 0.0, 1e6);
  // The tuning.
  for (std::string& p : util::ValidateFields(*this)) e.push_back(std::move(p));
  return e;
}

bool C1BenchmarkCaptured(const ChildTaskParams& p, int found_streak) {
  return found_streak >= p.c1_frames;
}

bool C2WithinCriterionDistance(const ChildTaskParams& p, const Features& f) {
  return FeaturesUsable(f) && WithinCriterionDistance(p.calibration, f.kh, f.su_px);
}

bool C3EntryConditionHolds(const ChildTaskParams& p, const Features& f) {
  return FeaturesUsable(f) &&
         geometry::EntryConditionHolds(f.uh_px, f.kh, f.su_px, p.camera.width_px, p.tolerances);
}

bool C4FeaturesLost(const ChildTaskParams& p, int lost_frames) {
  return lost_frames >= p.lost_frames_for_c4;
}

namespace {

using detail::Elapsed;
using detail::Reached;

void Enter(ChildStep& step, ChildState to, const char* cause) {
  ChildTaskState& n = step.next;
  step.transitioned = true;
  step.transition = Transition{n.state, to, cause};
  n.state = to;
  n.time_in_state_s = 0.0;
  n.distance_in_state_m = 0.0;
  n.odometry = OdometryPose{};
  n.c2_streak = 0;
  n.c3_streak = 0;
  n.moving_on = false;
  n.distance_since_lost_m = 0.0;
  n.time_since_lost_s = 0.0;
  n.close_unaligned_s = 0.0;
  n.misaligned_s = 0.0;
  n.directed_arrived = false;
  n.stall_time_s = 0.0;
  n.stall_expected_m = 0.0;
  n.stall_moved_m = 0.0;
  n.sweep_clear_s = 0.0;
  n.clearing_sign = 0;
  n.blocked_s = 0.0;
  n.detour = false;
  n.wall_offset_m = 0.0;
  n.walls_seen = false;
  n.face_ahead_m = 0.0;
  n.face_seen = false;
  n.entry_offset_m = 0.0;
  n.entry_seen = false;
  n.entry_range_m = 0.0;
  n.entry_angle_rad = 0.0;
  n.entry_aligned = false;
}

void Fail(ChildStep& step, FailureCause cause, const char* text) {
  Enter(step, ChildState::kFailed, text);
  step.next.failure = cause;
}

bool Drives(ChildState s) {
  return s == ChildState::kApproaching || s == ChildState::kMatching ||
         s == ChildState::kDirected || s == ChildState::kBackingOff ||
         s == ChildState::kRepositioning || s == ChildState::kUndocking ||
         s == ChildState::kClearing || s == ChildState::kWaiting || s == ChildState::kParking;
}

// The collision check: one window of commanded motion against the odometry. True when a
// full window moved less than stall_min_ratio of what was commanded.
bool UpdateStall(const ChildTaskParams& p, const ChildTaskState& s, const ChildInputs& in,
                 ChildTaskState& n) {
  const double v_last = std::fabs(s.last_command.v_mps);
  if (p.stall_window_s <= 0.0 || !Drives(s.state) || v_last < p.stall_min_speed_mps) {
    n.stall_time_s = n.stall_expected_m = n.stall_moved_m = 0.0;
    return false;
  }
  n.stall_time_s += in.dt_s;
  n.stall_expected_m += v_last * in.dt_s;
  n.stall_moved_m += std::fabs(in.odometry_distance_m);
  if (!Elapsed(n.stall_time_s, p.stall_window_s)) return false;
  const bool stalled = n.stall_moved_m < p.stall_min_ratio * n.stall_expected_m;
  n.stall_time_s = n.stall_expected_m = n.stall_moved_m = 0.0;
  return stalled;
}

void BackOffOrFail(const ChildTaskParams& p, ChildStep& step, const char* cause) {
  if (step.next.retries >= p.max_retries) {
    Fail(step, FailureCause::kMisaligned, "misaligned: eq. 7 not met after max_retries");
    return;
  }
  ++step.next.retries;
  Enter(step, ChildState::kBackingOff, cause);
}

// Independent mode: too far off the entry axis to reach it with the benchmark in view.
bool FarOffAxis(const ChildTaskParams& p, const Features& f, geometry::PoseEstimate* pose) {
  if (p.mode != DockingMode::kIndependent) return false;
  *pose = geometry::EstimatePose(p.camera, p.mount, f.uh_px, f.vh_px, f.kh);
  return pose->valid && std::fabs(OffAxisAngleRad(*pose)) > p.gains.reposition_angle_rad;
}

// Counts as a retry; beyond max_retries the child fails, misaligned.
void RepositionOrFail(const ChildTaskParams& p, ChildStep& step, const geometry::PoseEstimate& pose,
                      const char* cause) {
  if (step.next.retries >= p.max_retries) {
    Fail(step, FailureCause::kMisaligned, "misaligned: off the entry axis after max_retries");
    return;
  }
  ++step.next.retries;
  Enter(step, ChildState::kRepositioning, cause);
  step.next.reposition_phase = RepositionPhase::kBackOff;
  step.next.reposition_goal = PreDockWaypoint(pose, p.gains.predock_distance_m);
  step.next.odometry = OdometryPose{};
}

double BearingToGoalRad(const ChildTaskState& n) {
  return std::atan2(n.reposition_goal.y_m - n.odometry.y_m, n.reposition_goal.x_m - n.odometry.x_m);
}
double RepositionHeadingErrorRad(const ChildTaskState& n) {
  const bool to_heading = n.reposition_phase == RepositionPhase::kFaceBenchmark ||
                          n.reposition_phase == RepositionPhase::kTurnToHeading;
  const double target = to_heading ? n.reposition_goal.yaw_rad : BearingToGoalRad(n);
  return util::WrapToPi(target - n.odometry.yaw_rad);
}

void StepRepositioning(const ChildTaskParams& p, const ChildInputs& in, bool usable,
                       ChildStep& step) {
  constexpr double kHeadingToleranceRad = 0.03;
  constexpr double kArrivedM = 0.02;
  ChildTaskState& n = step.next;
  if (Elapsed(n.time_in_state_s, p.timeouts.repositioning_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: repositioning");
    return;
  }
  // In a team its ring cuts a leg short rather than drive into another robot.
  const double stop_m = in.in_team ? p.clearing.stop_clearance_m : -1.0;
  if (n.reposition_phase == RepositionPhase::kBackOff &&
      (Reached(-n.distance_in_state_m, p.gains.reposition_backoff_m) ||
       in.clear_behind_m < stop_m)) {
    n.reposition_phase = RepositionPhase::kTurnToGoal;
  } else if (n.reposition_phase == RepositionPhase::kTurnToGoal &&
             std::fabs(RepositionHeadingErrorRad(n)) < kHeadingToleranceRad) {
    n.reposition_phase = RepositionPhase::kDriveToGoal;
  } else if (n.reposition_phase == RepositionPhase::kDriveToGoal) {
    const double dx = n.reposition_goal.x_m - n.odometry.x_m;
    const double dy = n.reposition_goal.y_m - n.odometry.y_m;
    const bool passed =
        dx * std::cos(n.odometry.yaw_rad) + dy * std::sin(n.odometry.yaw_rad) <= 0.0;
    if (std::hypot(dx, dy) < kArrivedM || passed || in.clear_ahead_m < stop_m)
      n.reposition_phase = RepositionPhase::kFaceBenchmark;
  } else if (n.reposition_phase == RepositionPhase::kFaceBenchmark &&
             std::fabs(RepositionHeadingErrorRad(n)) < kHeadingToleranceRad) {
    if (n.detour) {
      Enter(step, usable ? ChildState::kApproaching : ChildState::kLinking,
            usable ? "went round: benchmark in view" : "went round: finding the benchmark");
    } else if (usable) {
      Enter(step, ChildState::kApproaching, "repositioned on the entry axis: benchmark in view");
    } else {
      Enter(step, ChildState::kLinking, "repositioned on the entry axis: finding the benchmark");
    }
  }
}

// Where the benchmark was last seen, the child was this close to the gate circle: near
// the station, where the walls may hide the benchmark and blind moves go back, not on.
bool NearStation(const ChildTaskParams& p, const ChildTaskState& n) {
  return n.last_mother_distance_m < p.gains.gate_radius_m + p.near_station_margin_m;
}

// Approaching and matching without features: hold the last command until C4, then move on
// straight ahead for c4_move_on_m (c4_move_on_matching_m in matching; experiment II) before
// linking. True if it went to linking.
bool HandleLost(const ChildTaskParams& p, const ChildInputs& in, ChildStep& step) {
  ChildTaskState& n = step.next;
  n.c2_streak = n.c3_streak = 0;
  if (n.moving_on) {
    n.distance_since_lost_m += std::fabs(in.odometry_distance_m);
    n.time_since_lost_s += in.dt_s;
  } else if (C4FeaturesLost(p, n.lost_frames)) {
    n.moving_on = true;
    n.distance_since_lost_m = 0.0;
    n.time_since_lost_s = 0.0;
    ++n.c4_events;
  }
  const double move_on_m = n.state == ChildState::kMatching || NearStation(p, n)
                               ? p.c4_move_on_matching_m
                               : p.c4_move_on_m;
  if (n.moving_on && (Reached(n.distance_since_lost_m, move_on_m) ||
                      Elapsed(n.time_since_lost_s, p.c4_move_on_max_s))) {
    Enter(step, ChildState::kLinking, "C4: features lost, moved on");
    return true;
  }
  return false;
}

// In a team, well outside the gate, the bubble has held it still for team_blocked_s:
// a robot stands in its way.
bool HeldByARobotAhead(const ChildTaskParams& p, const ChildInputs& in, ChildTaskState& n) {
  constexpr double kHeldWithinM = 0.05;  // of the bubble's edge
  const bool held = in.in_team && in.clear_front_half_m < p.team_keep_clear_m + kHeldWithinM &&
                    n.last_mother_distance_m - p.gains.gate_radius_m > p.team_blocked_outside_m;
  n.blocked_s = held ? n.blocked_s + in.dt_s : 0.0;
  return held && Elapsed(n.blocked_s, p.team_blocked_s);
}

// Round it, by odometry: back a little, on to its clearer side, then facing the way it
// was (where the benchmark was). A retry.
void GoRound(const ChildTaskParams& p, const ChildInputs& in, ChildStep& step) {
  ++step.next.retries;
  Enter(step, ChildState::kRepositioning, "blocked by a robot ahead: going round it");
  ChildTaskState& n = step.next;
  const double side = in.clear_right_m > in.clear_left_m ? -1.0 : 1.0;
  n.detour = true;
  n.reposition_phase = RepositionPhase::kBackOff;
  n.reposition_goal = {p.detour_ahead_m, side * p.detour_side_m, 0.0};
}

void StepApproaching(const ChildTaskParams& p, const ChildInputs& in, bool usable,
                     ChildStep& step) {
  ChildTaskState& n = step.next;
  if (Elapsed(n.time_in_state_s, p.timeouts.approaching_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: approaching");
    return;
  }
  if (!in.granted) {
    Enter(step, ChildState::kWaiting, "not granted: waiting at the standoff");
    return;
  }
  if (HeldByARobotAhead(p, in, n) && n.retries < p.max_retries) {
    GoRound(p, in, step);
    return;
  }
  if (!usable) {
    HandleLost(p, in, step);
    return;
  }
  n.moving_on = false;
  n.c2_streak = C2WithinCriterionDistance(p, in.features) ? n.c2_streak + 1 : 0;
  geometry::PoseEstimate off_axis_pose;
  if (RangeToIhM(p.camera, p.mount, in.features) < p.gains.reposition_range_m &&
      FarOffAxis(p, in.features, &off_axis_pose)) {
    // Pursuing the axis from this close would take Ih out of view, or the child into a wall.
    RepositionOrFail(p, step, off_axis_pose,
                     "independent: close and far off the entry axis, repositioning");
    return;
  }
  if (n.c2_streak >= p.c2_frames) {
    geometry::PoseEstimate pose;
    if (FarOffAxis(p, in.features, &pose)) {
      RepositionOrFail(p, step, pose, "independent: C2 but far off the entry axis, repositioning");
    } else {
      Enter(step, ChildState::kMatching, "C2: within the criterion distance (Remark 2)");
    }
  }
}

// Aligned as the gate asks (GateSpeedLimit): it advances past the gate only so.
bool AlignedAtGate(const ChildTaskParams& p, const Features& f) {
  return std::fabs(SlopeAtCriterionDistance(f.kh, f.su_px, p.tolerances.seu_px)) <
         p.gains.gate_dk_ratio * p.tolerances.dk;
}

// Matching: the ring's gaps to the entrance 22.5 deg ahead, (right - left) / 2 low-passed
// from 0 once both are seen, and what the camera saw meanwhile (the last usable frame's).
// True when its camera says aligned but that puts the body too far off the axis for its
// front corners to clear the walls' ends (it advances only aligned).
bool EntryOffAxis(const ChildTaskParams& p, const ChildInputs& in, ChildTaskState& n) {
  const double limit_m = p.entry_spare_m - p.entry_margin_m;
  if (!(p.entry_lateral_gain > 0.0 && limit_m > 0.0)) return false;
  if (!(in.clear_22_left_m <= p.entry_check_range_m &&
        in.clear_22_right_m <= p.entry_check_range_m)) {
    n.entry_seen = false;
    n.entry_offset_m = 0.0;
    n.entry_range_m = 0.0;
    return false;
  }
  const double offset_m = (in.clear_22_right_m - in.clear_22_left_m) / 2.0;
  const double weight =
      p.entry_time_constant_s > 0.0 ? std::min(1.0, in.dt_s / p.entry_time_constant_s) : 1.0;
  n.entry_offset_m += weight * (offset_m - n.entry_offset_m);
  n.entry_seen = true;
  const Features& f = in.features;
  if (FeaturesUsable(f)) {
    n.entry_range_m = RangeFromSuM(p, f.su_px);
    n.entry_aligned = AlignedAtGate(p, f);
    n.entry_angle_rad = CameraEntryAngleRad(p, f);
  }
  return n.entry_range_m > 0.0 && n.entry_aligned &&
         std::fabs(p.entry_lateral_gain * n.entry_offset_m) > limit_m;
}

void StepMatching(const ChildTaskParams& p, const ChildInputs& in, bool usable, ChildStep& step) {
  ChildTaskState& n = step.next;
  if (Elapsed(n.time_in_state_s, p.timeouts.matching_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: matching");
    return;
  }
  if (!in.granted) {
    Enter(step, ChildState::kWaiting, "grant withdrawn: waiting at the standoff");
    return;
  }
  if (EntryOffAxis(p, in, n)) {
    // Its camera says aligned, the walls' ends say its body is not (the camera's
    // mounting): learned, so that the next approach aligns the body.
    // The body stands about (range + camera_forward_m) x its camera's entry angle off the
    // axis, plus what the mounting adds: the camera must stand that much further round.
    n.entry_bias_rad +=
        p.entry_lateral_gain * n.entry_offset_m / (n.entry_range_m + p.camera_forward_m) -
        n.entry_angle_rad;
    BackOffOrFail(p, step, "retry: off the axis at the entrance (ring)");
    return;
  }
  if (!usable) {
    HandleLost(p, in, step);
    return;
  }
  n.moving_on = false;
  const Features& f = in.features;
  const bool c3 = C3EntryConditionHolds(p, f);
  n.c3_streak = c3 ? n.c3_streak + 1 : 0;
  if (n.c3_streak >= p.c3_frames) {
    Enter(step, ChildState::kDirected, "C3: entry condition (eq. 7) holds");
    return;
  }
  const bool close = AtGate(p.gains, p.camera, p.mount, f);
  n.close_unaligned_s = close && !c3 ? n.close_unaligned_s + in.dt_s : 0.0;
  // Independent: nobody else will align the entry, and waiting at the gate fixes nothing.
  const bool misaligned = p.mode == DockingMode::kIndependent && close &&
                          std::fabs(SlopeAtCriterionDistance(f.kh, f.su_px, p.tolerances.seu_px)) >=
                              p.gains.gate_dk_ratio * p.tolerances.dk;
  n.misaligned_s = misaligned ? n.misaligned_s + in.dt_s : 0.0;
  if (Elapsed(n.close_unaligned_s, p.matching_stuck_s)) {
    BackOffOrFail(p, step, "retry: at the entrance but eq. 7 not met");
  } else if (misaligned && Elapsed(n.misaligned_s, p.independent_backoff_confirm_s)) {
    const geometry::PoseEstimate pose =
        geometry::EstimatePose(p.camera, p.mount, f.uh_px, f.vh_px, f.kh);
    if (pose.valid) {
      RepositionOrFail(p, step, pose, "retry: misaligned at the gate, repositioning");
    } else {
      BackOffOrFail(p, step, "retry: too misaligned to correct at the entrance");
    }
  }
}

// Advancing on Ih in matching, the steering's average turn per metre is what the wheels'
// bias asks for (the target is still: the mother holds, the child is near): a first-order
// average of omega / v over trim_time_constant_s.
void UpdateCurvatureTrim(const ChildTaskParams& p, const ChildInputs& in, bool usable,
                         const ChildCommand& c, ChildTaskState& n) {
  constexpr double kMinSpeedMps = 0.01;
  if (p.trim_time_constant_s <= 0.0 || n.state != ChildState::kMatching || !usable ||
      c.v_mps < kMinSpeedMps) {
    return;
  }
  const double weight = std::min(1.0, in.dt_s / p.trim_time_constant_s);
  n.curvature_trim_per_m += weight * (c.omega_radps / c.v_mps - n.curvature_trim_per_m);
}

// In a team, outside the gate: the others may cross from the side; keep a bubble.
void KeepClearOfTeam(const ChildTaskParams& p, const ChildInputs& in, ChildCommand& c) {
  if (!in.in_team) return;
  // Slowing down as the gap closes, so that it stops (at its deceleration) before it.
  const double ahead_mps =
      std::max(0.0, (in.clear_front_half_m - p.team_keep_clear_m) * p.team_slow_down_per_s);
  const double behind_mps =
      std::max(0.0, (in.clear_rear_half_m - p.team_keep_clear_m) * p.team_slow_down_per_s);
  c.v_mps = std::clamp(c.v_mps, -behind_mps, ahead_mps);
}

// Repositioning and parking, by odometry: straight back first (repositioning), on the spot
// toward the waypoint, straight to it holding the bearing, on the spot to its heading.
ChildCommand WaypointCommand(const ChildTaskParams& p, const ChildTaskState& n) {
  ChildCommand c;
  if (n.reposition_phase == RepositionPhase::kBackOff) {
    c.v_mps = -p.backoff_speed_mps;
    return c;
  }
  const double turn = p.gains.reposition_turn_radps;
  c.omega_radps =
      std::clamp(p.gains.reposition_heading_gain_per_s * RepositionHeadingErrorRad(n), -turn, turn);
  if (n.reposition_phase == RepositionPhase::kDriveToGoal) c.v_mps = p.gains.reposition_speed_mps;
  return c;
}

// Approaching and matching: the laws on usable features; without them, C4's move-on or
// the last command (never forward near the station), keeping clear of the team.
// Waiting at the gate for the mother to align while she reports her sweep blocked: her
// ring sees a robot in it, and from here that may be this one (its estimate of where she
// is can be off); she will not turn until it backs out.
void BackOutOfBlockedSweep(const ChildTaskParams& p, const ChildInputs& in, const Features& f,
                           ChildCommand& c) {
  if (in.sweep_blocked && c.v_mps <= 0.0 && AtGate(p.gains, p.camera, p.mount, f)) {
    c.v_mps = std::min(c.v_mps, -p.gains.matching_min_speed_mps);
  }
}

ChildCommand ApproachingOrMatchingCommand(const ChildTaskParams& p, const ChildTaskState& prev,
                                          const ChildTaskState& n, const ChildInputs& in,
                                          bool usable) {
  const Features& f = in.features;
  ChildCommand c;
  const bool matching = n.state == ChildState::kMatching;
  if (usable) {
    if (p.mode == DockingMode::kIndependent) {
      return IndependentCommand(p.gains, p.camera, p.mount, p.tolerances,
                                p.calibration.criterion_distance_m, f, matching);
    }
    if (matching) {
      c = MatchingCommand(p.gains, p.camera, p.mount, p.tolerances,
                          p.calibration.criterion_distance_m, f);
      BackOutOfBlockedSweep(p, in, f, c);
      // Outside the gate another robot may still be in the way; inside, the walls are.
      const double outside_m =
          DistanceToMotherCentreM(p.gains, p.camera, p.mount, f) - p.gains.gate_radius_m;
      if (outside_m > p.team_keep_clear_m) KeepClearOfTeam(p, in, c);
      return c;
    }
    c = ApproachCommand(p.gains, p.camera, p.mount, p.tolerances,
                        p.calibration.criterion_distance_m, f);
    BackOutOfBlockedSweep(p, in, f, c);
    // Never forward into another robot (or anything) the ring sees just ahead.
    if (in.clear_ahead_m < p.clearing.stop_clearance_m) c.v_mps = std::min(c.v_mps, 0.0);
    KeepClearOfTeam(p, in, c);
    return c;
  }
  const bool near = NearStation(p, n);
  // Blind, in a team, another robot may be what hides the benchmark: keep clear of it
  // (outside the gate; inside, the walls are near by design).
  const bool keep_clear = n.last_mother_distance_m - p.gains.gate_radius_m > p.team_keep_clear_m;
  if (n.moving_on) {
    if (matching || near) {
      // Near the station the way ahead may be a wall that hid the benchmark: move the
      // short distance back, away from it.
      c.v_mps = -p.c4_move_on_speed_mps;
    } else {
      c.v_mps = std::fmin(std::fmax(prev.last_command.v_mps, p.c4_move_on_speed_mps),
                          std::fmax(p.gains.approach_max_speed_mps, p.c4_move_on_speed_mps));
    }
    if (keep_clear) KeepClearOfTeam(p, in, c);
    return c;
  }
  // A few frames lost: carry on as before (until C4), but near the station never
  // forward: a wall may be what hides the benchmark.
  c = prev.last_command;
  if (near) c.v_mps = std::min(c.v_mps, 0.0);
  if (keep_clear) KeepClearOfTeam(p, in, c);
  return c;
}

// Waiting for the grant: hold at the standoff facing Ih (still when blind), giving way to
// a robot in front or behind, never into what the ring sees.
ChildCommand WaitingStateCommand(const ChildTaskParams& p, const ChildInputs& in, bool usable) {
  const Features& f = in.features;
  ChildCommand c;
  // Lost (the mother turned to another child): stand still, clear of her sweep.
  if (usable) {
    c = WaitingCommand(p.gains, p.camera, p.mount, p.standoff_radius_m, p.standoff_band_m, f);
  }
  if (in.in_team && in.clear_front_half_m < p.team_yield_m &&
      in.clear_front_half_m <= in.clear_rear_half_m) {
    c = {-p.gains.matching_max_speed_mps, 0.0};  // give way
  } else if (in.in_team && in.clear_rear_half_m < p.team_yield_m) {
    c = {p.gains.matching_max_speed_mps, 0.0};
  }
  if ((c.v_mps > 0.0 && in.clear_ahead_m < p.clearing.stop_clearance_m) ||
      (c.v_mps < 0.0 && in.clear_behind_m < p.clearing.stop_clearance_m)) {
    c.v_mps = 0.0;
  }
  KeepClearOfTeam(p, in, c);
  return c;
}

ChildCommand CommandFor(const ChildTaskParams& p, const ChildTaskState& prev,
                        const ChildTaskState& n, const ChildInputs& in, bool usable) {
  ChildCommand c;
  switch (n.state) {
    case ChildState::kLinking:
      c.omega_radps =
          n.last_bearing_rad >= 0.0 ? p.link_turn_speed_radps : -p.link_turn_speed_radps;
      return c;
    case ChildState::kApproaching:
    case ChildState::kMatching: return ApproachingOrMatchingCommand(p, prev, n, in, usable);
    case ChildState::kDirected:
      if (!n.directed_arrived) {
        // Blind once the benchmark leaves the view: between the station's walls by the
        // ring once it sees both, else holding the heading C3 was met at by the wheel
        // encoders; the bias learned in matching fed forward.
        c.v_mps = p.directed_speed_mps;
        const double trim_radps = n.curvature_trim_per_m * c.v_mps;
        c.omega_radps = n.walls_seen && p.directed_centring_gain_per_m_s > 0.0
                            ? trim_radps - p.directed_centring_gain_per_m_s * n.wall_offset_m
                            : trim_radps - p.directed_heading_gain_per_s * n.odometry.yaw_rad;
      }
      return c;
    case ChildState::kBackingOff: c.v_mps = -p.backoff_speed_mps; return c;
    case ChildState::kRepositioning:
    case ChildState::kParking: return WaypointCommand(p, n);
    case ChildState::kUndocking: c.v_mps = -p.undock_speed_mps; return c;
    case ChildState::kClearing:
      return ClearingCommand(p.clearing, in.obstacle_m, in.obstacle_bearing_rad, p.turn_clearance_m,
                             in.clear_ahead_m, in.clear_behind_m, n.clearing_sign);
    case ChildState::kWaiting: return WaitingStateCommand(p, in, usable);
    case ChildState::kDocked:
    case ChildState::kUndocked:
    case ChildState::kFailed: return c;
  }
  return c;
}

// The streaks of frames with and without usable features, and where the benchmark was last
// seen. True when this frame's are usable.
bool RememberFeatures(const ChildTaskParams& p, const Features& f, ChildTaskState& n) {
  if (!FeaturesUsable(f)) {
    n.found_streak = 0;
    ++n.lost_frames;
    return false;
  }
  ++n.found_streak;
  n.lost_frames = 0;
  n.ever_found = true;
  n.last_bearing_rad = geometry::BearingOfIhRad(p.camera, f.uh_px);
  n.last_mother_distance_m = DistanceToMotherCentreM(p.gains, p.camera, p.mount, f);
  return true;
}

// Linking: first out of the mother's sweep when she says it is blocked and something is
// near; then C1, or the benchmark never found (or lost) within the linking timeout.
void StepLinking(const ChildTaskParams& p, const ChildInputs& in, ChildStep& step) {
  const ChildTaskState& n = step.next;
  if (in.held) {
    Enter(step, ChildState::kDocked, "held by the station: docked");
  } else if (in.obstacle_m < p.turn_clearance_m) {
    Enter(step, ChildState::kClearing, "too near an obstacle to turn on the spot: clearing");
  } else if (in.sweep_blocked && in.obstacle_m < p.clear_range_m) {
    Enter(step, ChildState::kClearing, "sweep blocked and an obstacle near: clearing");
  } else if (C1BenchmarkCaptured(p, n.found_streak)) {
    Enter(step, ChildState::kApproaching, "C1: benchmark captured");
  } else if (Elapsed(n.time_in_state_s, p.timeouts.linking_s)) {
    Fail(step, n.ever_found ? FailureCause::kLost : FailureCause::kNotFound,
         n.ever_found ? "timeout: linking, benchmark lost"
                      : "timeout: linking, benchmark not found");
  }
}

// Clearing the mother's sweep: done when the ring sees nothing within clear_range_m plus
// the hysteresis, or when she has reported her sweep clear for a second.
void StepClearing(const ChildTaskParams& p, const ChildInputs& in, ChildStep& step) {
  constexpr double kClearConfirmS = 1.0;
  ChildTaskState& n = step.next;
  n.sweep_clear_s = in.sweep_blocked ? 0.0 : n.sweep_clear_s + in.dt_s;
  // Beside the obstacle it goes the roomier way, and keeps going so until that is blocked.
  const double ahead_m = in.clear_ahead_m;
  const double behind_m = in.clear_behind_m;
  if (n.clearing_sign == 0) n.clearing_sign = ahead_m >= behind_m ? 1 : -1;
  if ((n.clearing_sign > 0 ? ahead_m : behind_m) < p.clearing.stop_clearance_m &&
      (n.clearing_sign > 0 ? behind_m : ahead_m) >= p.clearing.stop_clearance_m) {
    n.clearing_sign = -n.clearing_sign;
  }
  if (Reached(in.obstacle_m, p.clear_range_m + p.clear_hysteresis_m)) {
    Enter(step, ChildState::kLinking, "clear: nothing near");
  } else if (Elapsed(n.sweep_clear_s, kClearConfirmS) &&
             Reached(in.obstacle_m, p.turn_clearance_m + p.clear_hysteresis_m)) {
    Enter(step, ChildState::kLinking, "clear: the mother's sweep is free");
  } else if (Elapsed(n.time_in_state_s, p.timeouts.clearing_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: clearing the mother's sweep");
  }
}

// Waiting for the grant at the standoff; C4 does not apply (the mother may face another
// child for minutes).
void StepWaiting(const ChildTaskParams& p, const ChildInputs& in, bool usable, ChildStep& step) {
  if (in.granted) {
    if (usable) {
      Enter(step, ChildState::kApproaching, "granted: approaching");
    } else {
      Enter(step, ChildState::kLinking, "granted: finding the benchmark");
    }
  } else if (Elapsed(step.next.time_in_state_s, p.timeouts.waiting_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: waiting for the grant");
  }
}

// Directed: the ring's gaps to the station's walls ahead, (right - left) / 2 low-passed,
// from the first step that sees both walls; the filter starts at that step's reading.
// And the mother's rear face dead ahead, where the odometry puts it (so that the filter
// does not lag as the child drives at it).
void UpdateStationAhead(const ChildTaskParams& p, const ChildInputs& in, ChildTaskState& n) {
  const double weight = p.directed_wall_time_constant_s > 0.0
                            ? std::min(1.0, in.dt_s / p.directed_wall_time_constant_s)
                            : 1.0;
  if (in.clear_45_left_m <= p.directed_wall_range_m &&
      in.clear_45_right_m <= p.directed_wall_range_m) {
    // Low-passed from zero: C3 has just put the child on the entry axis by vision, and the
    // first readings, at the station's mouth, are one beam at a wall's end (a first reading
    // taken whole turned a child 6 mm off the axis at 0.25 rad/s into the right wall).
    const double offset_m = (in.clear_45_right_m - in.clear_45_left_m) / 2.0;
    n.wall_offset_m += weight * (offset_m - n.wall_offset_m);
    n.walls_seen = true;
  } else {
    n.walls_seen = false;
  }
  if (in.clear_front_m < 1e8) {
    const double face_m = in.clear_front_m + n.distance_in_state_m;
    n.face_ahead_m = n.face_seen ? n.face_ahead_m + weight * (face_m - n.face_ahead_m) : face_m;
    n.face_seen = true;
  }
}

// Directed: blind onto the platform by odometry, then docked once it is raised.
void StepDirected(const ChildTaskParams& p, const ChildInputs& in, bool stalled, ChildStep& step) {
  ChildTaskState& n = step.next;
  UpdateStationAhead(p, in, n);
  if (Reached(n.distance_in_state_m, p.directed_distance_m)) n.directed_arrived = true;
  if (p.directed_front_clearance_m > 0.0 && n.face_seen &&
      n.face_ahead_m - n.distance_in_state_m <= p.directed_front_clearance_m) {
    n.directed_arrived = true;  // its ring sees the mother's rear face near enough
  }
  if (stalled) {
    if (!in.on_platform) {
      Fail(step, FailureCause::kCollision, "collision: blocked before reaching the platform");
      return;
    }
    n.directed_arrived = true;  // stopped against the station's back, on the platform
  }
  if (n.directed_arrived && in.on_platform && in.platform_raised) {
    Enter(step, ChildState::kDocked, "docked: on the platform, platform raised");
  } else if (Elapsed(n.time_in_state_s, p.timeouts.directed_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: directed");
  }
}

// A team child off the platform: to its side by park_lateral_m (a quarter turn, then
// straight on), the side its ring sees clearer.
void EnterParking(const ChildTaskParams& p, const ChildInputs& in, ChildStep& step) {
  ChildTaskState& n = step.next;
  const OdometryPose undocked = n.odometry;  // since undocking began: K had M's axes then
  if (n.park_target.given) {
    Enter(step, ChildState::kParking, "reversed off the platform: parking at its target pose");
    n.reposition_phase = RepositionPhase::kTurnToGoal;
    n.reposition_goal = ParkGoalInK(n.park_target, p.docked_x_M_m, p.docked_y_M_m, undocked);
    n.parking_limit_s =
        p.timeouts.parking_s +
        std::hypot(n.reposition_goal.x_m, n.reposition_goal.y_m) / p.gains.reposition_speed_mps +
        2.0 * util::kPi / p.gains.reposition_turn_radps;
    return;
  }
  Enter(step, ChildState::kParking, "reversed off the platform: parking off the entry axis");
  const double side = in.clear_right_m > in.clear_left_m ? -1.0 : 1.0;
  n.reposition_phase = RepositionPhase::kTurnToGoal;
  n.reposition_goal = {0.0, side * p.park_lateral_m, side * util::kPi / 2.0};
  n.parking_limit_s = p.timeouts.parking_s;
}

// Parking ends undocked: at its place, or short of it when its ring sees something in the
// way (it does not turn on the spot nearer than turn_clearance_m to anything).
void StepParking(const ChildTaskParams& p, const ChildInputs& in, ChildStep& step) {
  constexpr double kHeadingToleranceRad = 0.03;
  constexpr double kArrivedM = 0.02;
  ChildTaskState& n = step.next;
  if (Elapsed(n.time_in_state_s, n.parking_limit_s)) {
    Enter(step, ChildState::kUndocked, "parking timed out: stopped where it is");
  } else if (n.reposition_phase == RepositionPhase::kTurnToHeading) {
    if (in.obstacle_m < p.turn_clearance_m) {
      Enter(step, ChildState::kUndocked,
            "undocked: at its target, too near an obstacle to turn to its heading");
    } else if (std::fabs(RepositionHeadingErrorRad(n)) < kHeadingToleranceRad) {
      Enter(step, ChildState::kUndocked, "undocked: parked at its target pose");
    }
  } else if (n.reposition_phase == RepositionPhase::kTurnToGoal) {
    if (in.obstacle_m < p.turn_clearance_m) {
      Enter(step, ChildState::kUndocked,
            "undocked: too near an obstacle to turn, parked on the axis");
    } else if (std::fabs(RepositionHeadingErrorRad(n)) < kHeadingToleranceRad) {
      n.reposition_phase = RepositionPhase::kDriveToGoal;
    }
  } else {
    const double dx = n.reposition_goal.x_m - n.odometry.x_m;
    const double dy = n.reposition_goal.y_m - n.odometry.y_m;
    const bool passed =
        dx * std::cos(n.odometry.yaw_rad) + dy * std::sin(n.odometry.yaw_rad) <= 0.0;
    if ((std::hypot(dx, dy) < kArrivedM || passed) && n.park_target.given) {
      n.reposition_phase = RepositionPhase::kTurnToHeading;
    } else if (std::hypot(dx, dy) < kArrivedM || passed) {
      Enter(step, ChildState::kUndocked, "undocked: parked clear of the entry corridor");
    } else if (in.clear_ahead_m < p.team_keep_clear_m) {
      Enter(step, ChildState::kUndocked, "undocked: parked short, something ahead");
    }
  }
}

// Backing off before a retry, and undocking: reversing a set distance; docked: waiting
// for an undock request with the platform down.
void StepBackingOffOrUndocking(const ChildTaskParams& p, const ChildInputs& in, ChildStep& step) {
  const ChildTaskState& n = step.next;
  switch (n.state) {
    case ChildState::kBackingOff:
      if (Reached(-n.distance_in_state_m, p.backoff_distance_m)) {
        Enter(step, ChildState::kApproaching, "backed off: retrying");
      } else if (Elapsed(n.time_in_state_s, p.timeouts.backing_off_s)) {
        Fail(step, FailureCause::kTimeout, "timeout: backing off");
      }
      break;
    case ChildState::kDocked:
      if (in.undock_request && in.platform_lowered) {
        Enter(step, ChildState::kUndocking, "undock requested, platform lowered");
        step.next.park_target = in.park_target;
      }
      break;
    case ChildState::kUndocking:
      if (Reached(-n.distance_in_state_m, p.undock_distance_m) && in.in_team &&
          p.park_lateral_m > 0.0) {
        EnterParking(p, in, step);
      } else if (Reached(-n.distance_in_state_m, p.undock_distance_m)) {
        Enter(step, ChildState::kUndocked, "undocked: reversed off the platform");
      } else if (Elapsed(n.time_in_state_s, p.timeouts.undocking_s)) {
        Fail(step, FailureCause::kTimeout, "timeout: undocking");
      }
      break;
    default: break;
  }
}

}  // namespace

ChildStep StepChild(const ChildTaskParams& p, const ChildTaskState& s, const ChildInputs& raw) {
  // A non-finite step time or odometry is no reading (0): it would otherwise stay in the
  // state (timers, odometry, the learned trim) and steer every later step by a NaN.
  ChildInputs in = raw;
  if (!std::isfinite(in.dt_s)) in.dt_s = 0.0;
  if (!std::isfinite(in.odometry_distance_m)) in.odometry_distance_m = 0.0;
  if (!std::isfinite(in.odometry_yaw_rad)) in.odometry_yaw_rad = 0.0;
  ChildStep step;
  step.next = s;
  ChildTaskState& n = step.next;
  n.total_time_s += in.dt_s;
  // Linking while the mother serves another child: she faces away, so not finding the
  // benchmark says nothing yet.
  const bool paused = s.state == ChildState::kLinking && !in.granted && in.mother_busy;
  if (!paused) n.time_in_state_s += in.dt_s;
  n.distance_in_state_m += in.odometry_distance_m;
  n.odometry = IntegrateOdometry(n.odometry, in.odometry_distance_m, in.odometry_yaw_rad);

  const bool usable = RememberFeatures(p, in.features, n);
  const bool stalled = UpdateStall(p, s, in, n);

  if (!IsTerminal(s.state) && p.timeouts.total_s > 0.0 &&
      Elapsed(n.total_time_s, p.timeouts.total_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: total");
  } else if (stalled && s.state != ChildState::kDirected) {
    Fail(step, FailureCause::kCollision, "collision: no progress while driving");
  } else {
    switch (s.state) {
      case ChildState::kLinking: StepLinking(p, in, step); break;
      case ChildState::kClearing: StepClearing(p, in, step); break;
      case ChildState::kWaiting: StepWaiting(p, in, usable, step); break;
      case ChildState::kApproaching: StepApproaching(p, in, usable, step); break;
      case ChildState::kMatching: StepMatching(p, in, usable, step); break;
      case ChildState::kDirected: StepDirected(p, in, stalled, step); break;
      case ChildState::kRepositioning: StepRepositioning(p, in, usable, step); break;
      case ChildState::kParking: StepParking(p, in, step); break;
      case ChildState::kBackingOff:
      case ChildState::kDocked:
      case ChildState::kUndocking: StepBackingOffOrUndocking(p, in, step); break;
      case ChildState::kUndocked:
      case ChildState::kFailed: break;
    }
  }
  step.command = CommandFor(p, s, n, in, usable);
  // Whatever else overflowed on the way: a command that is not finite stops the child.
  if (!std::isfinite(step.command.v_mps) || !std::isfinite(step.command.omega_radps)) {
    step.command = ChildCommand{};
  }
  n.last_command = step.command;
  UpdateCurvatureTrim(p, in, usable, step.command, n);
  return step;
}

double CameraEntryAngleRad(const ChildTaskParams& p, const Features& f) {
  const double ye_m = RangeFromSuM(p, f.su_px);
  if (!FeaturesUsable(f) || !(ye_m > 0.0)) return 0.0;
  const double xe_m = geometry::LateralFromColumn(p.camera, p.mount, f.uh_px, ye_m);
  const double alpha_rad = geometry::EntryAngleFromSlope(p.camera, p.mount, f.kh, xe_m, ye_m);
  return std::isfinite(alpha_rad) ? alpha_rad - util::kPi / 2.0 : 0.0;
}

double RangeFromSuM(const ChildTaskParams& p, double su_px) {
  if (!(su_px > 0.0)) return 0.0;
  const double tilt = p.mount.tilt_rad, h = p.mount.benchmark_height_m;
  const double de = p.calibration.criterion_distance_m;
  const double depth_m = (de * std::cos(tilt) + h * std::sin(tilt)) * p.tolerances.seu_px / su_px;
  return std::max(0.0, (depth_m - h * std::sin(tilt)) / std::cos(tilt));
}

Features BodyAlignedFeatures(const ChildTaskParams& p, double entry_bias_rad, const Features& f) {
  if (entry_bias_rad == 0.0 || !FeaturesUsable(f)) return f;
  const double ye_m = RangeFromSuM(p, f.su_px);
  if (!(ye_m > 0.0)) return f;
  constexpr double kAnyLengthM = 0.1;  // kh does not depend on H_GS's length
  const double head_on_alpha = util::kPi / 2.0;
  const double head_on =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, ye_m, head_on_alpha}, kAnyLengthM).kh;
  const double off_axis =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, ye_m, head_on_alpha - entry_bias_rad},
                                kAnyLengthM)
          .kh;
  Features out = f;
  out.kh = f.kh - (off_axis - head_on);
  return out;
}

}  // namespace mdock::control
