// The child's task machine (section 3.3, Figs. 5 and 6) as a pure function
// (params, state, inputs) -> (next state, command). No allocation, no hidden state: all
// memory of the past is in ChildTaskState.
//
//   linking --C1--> approaching --C2--> matching --C3--> directed --on platform, raised--> docked
//      ^               |                   |   \                                       |
//      +-- C4 (lost for a few frames, then moved on c4_move_on_m) --+   backing off    undock
//                      ^                       |  (close, eq. 7 not met)               v
//                      +------- retries + 1 ---+                   undocking --> undocked
// In a team, or too close to anything to turn on the spot:
//   linking --sweep blocked and an obstacle near, or one too near to turn--> clearing --clear-->
//   linking;
// approaching or matching --not granted--> waiting --granted--> approaching (or linking).
// Any phase that outlasts its timeout, and a retry beyond max_retries, ends in failed.
// Failed, docked and undocked always command exactly zero velocity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/calibration.hpp"
#include "mdock/control/child_control_law.hpp"
#include "mdock/control/features.hpp"
#include "mdock/control/park_target.hpp"
#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/geometry/docking_conditions.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/fields.hpp"

namespace mdock::control {

using util::kRadPerDeg;

enum class ChildState {
  kLinking,
  kApproaching,
  kMatching,
  kDirected,
  kBackingOff,
  kRepositioning,  // independent mode: to the pre-dock point on the entry axis, by odometry
  kClearing,       // team: out of the mother's sweep, by the child's own proximity ring
  kWaiting,        // team: captured, not granted: holding at the standoff
  kParking,        // team: deployed and backed out, off the entry axis by odometry
  kDocked,
  kUndocking,
  kUndocked,
  kFailed,
};
const char* ToString(ChildState s);
// Fig. 14's c_state: 1..4 for linking, approaching, matching, directed; 0 otherwise.
int PaperCState(ChildState s);
// Docked, undocked and failed: the child no longer moves.
bool IsTerminal(ChildState s);

enum class FailureCause {
  kNone,
  kNotFound,
  kLost,
  kTimeout,
  kCollision,
  kMisaligned,
  kChildFailed
};
// "none", "not_found", "lost", "timeout", "collision", "misaligned", "child_failed".
const char* ToString(FailureCause c);

enum class DockingMode { kCoordinated, kIndependent };
const char* ToString(DockingMode m);

struct ChildInputs {
  Features features;                 // this frame's detection
  double dt_s = 0.0;                 // time since the last step
  double odometry_distance_m = 0.0;  // signed distance driven since the last step (encoders)
  double odometry_yaw_rad = 0.0;     // turned since the last step, counter-clockwise positive
  bool on_platform = false;          // the mother's platform sensor
  bool platform_raised = false;
  bool platform_lowered = false;
  bool undock_request = false;
  // The team. A child alone is always granted, and its mother's sweep is never blocked.
  bool granted = true;  // the mother serves this child: it may come in
  bool held = false;    // held by the station (in a capsule, or carried on the platform)
  // She serves another child: her entry faces away, so linking's timeout does not run.
  bool mother_busy = false;
  bool sweep_blocked = false;  // her proximity ring sees a robot inside her sweep
  // The child's own proximity ring: the nearest obstacle (clearance from its footprint)
  // and its bearing in K, and the clearance within 50 deg ahead and behind.
  double obstacle_m = 1e9;
  double obstacle_bearing_rad = 0.0;
  double clear_ahead_m = 1e9;
  double clear_behind_m = 1e9;
  // In a team: the clearance within 100 deg of the heading, and of its reverse (the other
  // children may come from the side).
  bool in_team = false;
  double clear_front_half_m = 1e9;
  double clear_rear_half_m = 1e9;
  // The clearance within 50 deg of its left (+90 deg) and of its right: where to park.
  double clear_left_m = 1e9;
  double clear_right_m = 1e9;
  // The clearance 22.5 and 45 deg ahead on its left and on its right, and dead ahead (each
  // the beam nearest): at the station's entrance and between its walls, its gaps to their
  // ends and to the walls ahead of its centre, and to the mother's rear face.
  double clear_22_left_m = 1e9;
  double clear_22_right_m = 1e9;
  double clear_45_left_m = 1e9;
  double clear_45_right_m = 1e9;
  double clear_front_m = 1e9;
  // With the release: where the mother asks it to park (in her frame M), if anywhere.
  ParkTarget park_target;
};

struct ChildTimeouts {
  double linking_s = 60.0;  // longer than one turn of the linking mother (2 pi / 0.15 = 42 s)
  double approaching_s = 90.0;
  double matching_s = 60.0;
  double directed_s = 15.0;  // driving onto the platform and waiting for it to rise
  double backing_off_s = 10.0;
  double repositioning_s = 40.0;
  double undocking_s = 20.0;
  double parking_s = 20.0;
  double clearing_s = 30.0;
  double waiting_s = 600.0;  // for the grant: the others dock meanwhile
  double total_s = 0.0;      // whole task from the first step; 0 = no limit
};

struct ChildTaskParams {
  DockingMode mode = DockingMode::kCoordinated;
  // Table 1: 640 x 480, 61 deg diagonal field of view, tilt 15 deg, h = 23 cm.
  geometry::CameraIntrinsics camera =
      geometry::IntrinsicsFromDiagonalFov(640, 480, 61.0 * kRadPerDeg);
  geometry::CameraMount mount{15.0 * kRadPerDeg, 0.23};
  geometry::EntryTolerances tolerances{5.0, 0.02, 203.0};  // eq. 7: du, dk, seu (W: camera)
  // Remark 2's flist and eq. 7's de, seu. The default is recorded from the model (eqs. 1-6)
  // with Table 1 and an 8.13 cm H_GS (which gives seu = 203 px at de = 22 cm); rebuild it
  // (ModelCalibration, or recorded on the robot) when the camera, mount or benchmark changes.
  Calibration calibration = ModelCalibration(camera, mount, 0.0813, /*matching_distance_m=*/0.5,
                                             /*criterion_distance_m=*/0.22);
  ChildGains gains;

  int c1_frames = 2;                    // C1: found in this many successive frames
  int c2_frames = 2;                    // C2 (Remark 2) held this many successive frames
  int c3_frames = 2;                    // C3 (eq. 7) held this many successive frames
  int lost_frames_for_c4 = 5;           // C4: not found in this many successive frames
  double c4_move_on_m = 0.15;           // after C4 in approaching, move on this far before linking
  double c4_move_on_matching_m = 0.05;  // ... in matching or near the station: back, less
  // Near the station: last seen within this of the gate circle (gains.gate_radius_m).
  double near_station_margin_m = 0.35;
  double c4_move_on_speed_mps = 0.08;  // at least this fast, straight ahead
  double c4_move_on_max_s = 3.0;       // ... or for at most this long
  double link_turn_speed_radps = 0.6;  // linking: on the spot toward the last seen side

  // Retries: at the gate and eq. 7 not met for matching_stuck_s -> back off. Independent
  // mode, at the gate with |kh seu / su| >= gains.gate_dk_ratio dk (it cannot pass) for
  // independent_backoff_confirm_s, repositions to the pre-dock point on the entry axis.
  double matching_stuck_s = 10.0;
  double independent_backoff_confirm_s = 1.0;
  double backoff_distance_m = 0.50;
  double backoff_speed_mps = 0.10;
  int max_retries = 3;

  double directed_speed_mps = 0.10;  // straight onto the platform
  // Directed is blind once the benchmark leaves the view, so the wheels' bias would curve
  // the child into a wall. While matching advances on Ih, the turn per metre the steering
  // needs is averaged over this time constant (0: off) and fed forward when directed.
  double trim_time_constant_s = 2.0;
  // ... and the heading C3 was met at is held by the wheel encoders with this gain.
  double directed_heading_gain_per_s = 2.0;
  // What neither the camera nor the encoders see (how the camera sits on the body, the
  // wheels' slip and radii) the ring does: while it sees the station's walls 45 deg ahead
  // on both sides, each within directed_wall_range_m, the child steers between them
  // instead, omega = trim - gain x (right - left) / 2 of the gaps, low-passed over
  // directed_wall_time_constant_s from zero at C3 (the beams look ahead of its centre, so
  // this turns it before it drifts). A gain of 0 keeps the heading C3 was met at throughout.
  double directed_centring_gain_per_m_s = 20.0;
  double directed_wall_range_m = 0.05;
  double directed_wall_time_constant_s = 0.3;
  // ... and it stops short of the mother's rear face by its ring as well as by odometry:
  // once the face dead ahead is this near (ChildTaskParamsFor: the benchmark's standoff
  // plus margins.directed_stop_margin_m; 0: by odometry alone).
  double directed_front_clearance_m = 0.02;
  // Matching, at the entrance: once the ring sees its walls' ends 22.5 deg ahead on both
  // sides (each within entry_check_range_m), (right - left) / 2, low-passed over
  // entry_time_constant_s, times entry_lateral_gain (a beam's reading is the nearest
  // return in its cone, which reaches 10 deg past it: sin 32.5 deg) is how far off the
  // entry axis its body is, a little ahead. Beyond entry_spare_m (ChildTaskParamsFor: half
  // the entrance less half the child) less entry_margin_m, its front corners would not
  // clear the walls' ends, whatever its camera says: it backs off and retries (a retry),
  // its features from then on shifted to put its body, not its camera, on the axis
  // (BodyAlignedFeatures). A gain of 0: no check.
  double entry_check_range_m = 0.10;
  double entry_margin_m = 0.0015;
  double entry_time_constant_s = 0.3;
  double entry_lateral_gain = 0.54;
  double entry_spare_m = 0.01;
  double camera_forward_m = 0.095;    // its camera ahead of its centre (ChildTaskParamsFor)
  double directed_distance_m = 0.30;  // odometry, then stop and wait for the platform
  double undock_speed_mps = 0.10;     // reverse off the lowered platform
  double undock_distance_m = 0.40;
  // A team child put down by the station, once backed out: this far to its side (the one
  // its ring sees clearer, left on a tie), out of the entry corridor
  // that the next child to be retrieved may need; 0 stays on the axis.
  double park_lateral_m = 0.45;
  // Where its centre stands in the mother's frame M when docked, facing her +x
  // (ChildTaskParamsFor: from the station's layout): the origin of a park target's path.
  double docked_x_M_m = -0.46;
  double docked_y_M_m = 0.0;

  // Collision: commanded |v| >= stall_min_speed_mps for stall_window_s while the odometry
  // moved less than stall_min_ratio of it. stall_window_s = 0 disables the check.
  double stall_window_s = 2.0;
  double stall_min_ratio = 0.2;
  double stall_min_speed_mps = 0.02;

  // Team. Clearing: from linking, when the mother reports her sweep blocked and the
  // child's ring sees an obstacle within clear_range_m (then the child may be what blocks
  // it), it moves away until clear_range_m + clear_hysteresis_m. ChildTaskParamsFor sets
  // clear_range_m so that a child that far from the mother's body is outside her sweep.
  double clear_range_m = 0.36;
  double clear_hysteresis_m = 0.03;
  // ... and, whatever the mother says, when the ring sees anything nearer than this: its
  // corners would swing into it on the spot (ChildTaskParamsFor: from the footprint).
  double turn_clearance_m = 0.06;
  ClearingGains clearing;
  // Waiting: the child's front held standoff_radius_m (.. + standoff_band_m) from the
  // mother's centre (ChildTaskParamsFor: the gate plus robot::SafetyMargins).
  double standoff_radius_m = 0.9;
  double standoff_band_m = 0.05;
  // In a team, approaching and waiting: no advance with anything this near in the front
  // half, no reverse with anything this near in the rear half, and at most
  // team_slow_down_per_s times the gap beyond it (0.25 m/s at 0.22 m beyond).
  double team_keep_clear_m = 0.10;
  double team_slow_down_per_s = 1.2;
  // A waiting child gives way: with another robot this near in its front half it backs
  // away (the one granted may be coming past), in its rear half it moves ahead.
  double team_yield_m = 0.25;
  // Approaching outside the gate (by more than team_blocked_outside_m), held by that
  // bubble for team_blocked_s: a robot stands in its way (a deployed child, one waiting);
  // it goes round it, repositioning to detour_ahead_m on and detour_side_m to its clearer
  // side, then on toward the benchmark. Counts as a retry.
  double team_blocked_s = 4.0;
  double team_blocked_outside_m = 0.15;
  double detour_ahead_m = 0.3;
  double detour_side_m = 0.45;

  ChildTimeouts timeouts;

  // The tuning, as the YAML's control.child has it (the gains flattened into it): names
  // and ranges. The camera, mount, tolerances, calibration, gate, directed distance and
  // total timeout follow from the rest of the configuration (robot::ChildTaskParamsFor).
  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    constexpr Bound kOpen = Bound::kOpen;
    ChildGains& g = gains;
    a.Field("k_bearing_per_s", g.k_bearing_per_s, In(0.0, 100.0, kOpen));
    a.Field("max_omega_radps", g.max_omega_radps, In(0.0, 100.0, kOpen));
    a.Field("bearing_slowdown_rad", g.bearing_slowdown_rad, In(0.0, 3.2, kOpen));
    a.Field("k_advance_per_s", g.k_advance_per_s, In(0.0, 100.0, kOpen));
    a.Field("approach_min_speed_mps", g.approach_min_speed_mps, In(0.0, g.approach_max_speed_mps));
    a.Field("approach_max_speed_mps", g.approach_max_speed_mps, In(0.0, 10.0, kOpen));
    a.Field("matching_min_speed_mps", g.matching_min_speed_mps, In(0.0, g.matching_max_speed_mps));
    a.Field("matching_max_speed_mps", g.matching_max_speed_mps, In(0.0, 10.0, kOpen));
    a.Field("matching_centre_first_px", g.matching_centre_first_px, In(0.0, 1e4, kOpen));
    a.Field("gate_band_m", g.gate_band_m, In(0.0, g.gate_radius_m));
    a.Field("gate_dk_ratio", g.gate_dk_ratio, In(0.0, 1.0, kOpen));
    a.Field("lookahead_fraction", g.lookahead_fraction, In(0.0, 1.0));
    a.Field("lookahead_min_m", g.lookahead_min_m, In(0.0, 100.0));
    a.Field("fov_margin_px", g.fov_margin_px, In(0.0, 1e4));
    a.Field("reposition_angle_rad", g.reposition_angle_rad, In(0.0, 3.2, kOpen));
    a.Field("predock_distance_m", g.predock_distance_m, In(0.0, 10.0, kOpen));
    a.Field("reposition_range_m", g.reposition_range_m, In(0.0, 10.0));
    a.Field("reposition_backoff_m", g.reposition_backoff_m, In(0.0, 10.0));
    a.Field("reposition_speed_mps", g.reposition_speed_mps, In(0.0, 10.0, kOpen));
    a.Field("reposition_turn_radps", g.reposition_turn_radps, In(0.0, 20.0, kOpen));
    a.Field("reposition_heading_gain_per_s", g.reposition_heading_gain_per_s,
            In(0.0, 100.0, kOpen));
    a.Field("c4_move_on_speed_mps", c4_move_on_speed_mps, In(0.0, 10.0));
    a.Field("c4_move_on_max_s", c4_move_on_max_s, In(0.0, 600.0));
    a.Field("near_station_margin_m", near_station_margin_m, In(0.0, 10.0));
    a.Field("independent_backoff_confirm_s", independent_backoff_confirm_s, In(0.0, 3600.0));
    a.Field("backoff_speed_mps", backoff_speed_mps, In(0.0, 10.0, kOpen));
    a.Field("undock_speed_mps", undock_speed_mps, In(0.0, 10.0, kOpen));
    a.Field("stall_window_s", stall_window_s, In(0.0, 600.0));
    a.Field("stall_min_ratio", stall_min_ratio, In(0.0, 1.0));
    a.Field("stall_min_speed_mps", stall_min_speed_mps, In(0.0, 10.0, kOpen));
    a.Field("c1_frames", c1_frames, In(1, 1000));
    a.Field("c2_frames", c2_frames, In(1, 1000));
    a.Field("c3_frames", c3_frames, In(1, 1000));
    a.Field("lost_frames_for_c4", lost_frames_for_c4, In(1, 1000));
    a.Field("c4_move_on_m", c4_move_on_m, In(0.0, 10.0));
    a.Field("c4_move_on_matching_m", c4_move_on_matching_m, In(0.0, 10.0));
    a.Field("link_turn_speed_radps", link_turn_speed_radps, In(0.0, 100.0, kOpen));
    a.Field("matching_stuck_s", matching_stuck_s, In(0.0, 3600.0, kOpen));
    a.Field("backoff_distance_m", backoff_distance_m, In(0.0, 10.0, kOpen));
    a.Field("max_retries", max_retries, In(0, 1000));
    a.Field("directed_speed_mps", directed_speed_mps, In(0.0, 10.0, kOpen));
    a.Field("directed_heading_gain_per_s", directed_heading_gain_per_s, In(0.0, 100.0));
    a.Field("trim_time_constant_s", trim_time_constant_s, In(0.0, 600.0));
    a.Field("directed_centring_gain_per_m_s", directed_centring_gain_per_m_s, In(0.0, 1000.0));
    a.Field("directed_wall_range_m", directed_wall_range_m, In(0.0, 1.0, kOpen));
    a.Field("directed_wall_time_constant_s", directed_wall_time_constant_s, In(0.0, 10.0));
    a.Field("entry_check_range_m", entry_check_range_m, In(0.0, 1.0, kOpen));
    a.Field("entry_margin_m", entry_margin_m, In(0.0, 1.0));
    a.Field("entry_time_constant_s", entry_time_constant_s, In(0.0, 10.0));
    a.Field("entry_lateral_gain", entry_lateral_gain, In(0.0, 10.0));
    a.Field("undock_distance_m", undock_distance_m, In(0.0, 10.0, kOpen));
    a.Field("park_lateral_m", park_lateral_m, In(0.0, 5.0));
    a.Field("clear_hysteresis_m", clear_hysteresis_m, In(0.0, 1.0));
    a.Field("clear_speed_mps", clearing.speed_mps, In(0.0, 10.0, kOpen));
    a.Field("clear_turn_gain_per_s", clearing.turn_gain_per_s, In(0.0, 100.0));
    a.Field("clear_max_omega_radps", clearing.max_omega_radps, In(0.0, 100.0));
    a.Field("stop_clearance_m", clearing.stop_clearance_m, In(0.0, 1.0));
    a.Field("standoff_band_m", standoff_band_m, In(0.0, 1.0, kOpen));
    a.Field("team_keep_clear_m", team_keep_clear_m, In(0.0, 1.0));
    a.Field("team_slow_down_per_s", team_slow_down_per_s, In(0.0, 100.0, kOpen));
    a.Field("team_yield_m", team_yield_m, In(0.0, 2.0));
    a.Field("team_blocked_s", team_blocked_s, In(0.0, 600.0, kOpen));
    a.Field("team_blocked_outside_m", team_blocked_outside_m, In(0.0, 10.0));
    a.Field("detour_ahead_m", detour_ahead_m, In(0.0, 5.0));
    a.Field("detour_side_m", detour_side_m, In(0.0, 5.0));
    a.Section("timeouts", [this](auto& t) {
      const util::Range positive = In(0.0, 1e5, kOpen);
      t.Field("linking_s", timeouts.linking_s, positive);
      t.Field("approaching_s", timeouts.approaching_s, positive);
      t.Field("matching_s", timeouts.matching_s, positive);
      t.Field("directed_s", timeouts.directed_s, positive);
      t.Field("backing_off_s", timeouts.backing_off_s, positive);
      t.Field("repositioning_s", timeouts.repositioning_s, positive);
      t.Field("undocking_s", timeouts.undocking_s, positive);
      t.Field("parking_s", timeouts.parking_s, positive);
      t.Field("clearing_s", timeouts.clearing_s, positive);
      t.Field("waiting_s", timeouts.waiting_s, positive);
    });
  }

  // One line per bad field ("k_bearing_per_s: must be in ...", "camera.kx_px: ..."), the
  // tuning named as in the YAML; empty when usable.
  std::vector<std::string> Validate() const;
};

// Independent mode's repositioning to the pre-dock point, by odometry.
enum class RepositionPhase : std::uint8_t {
  kBackOff,        // straight back first: turning near a wall sweeps into it
  kTurnToGoal,     // on the spot toward the waypoint
  kDriveToGoal,    // straight to it, heading held
  kFaceBenchmark,  // on the spot to face E
  kTurnToHeading,  // parking at a target pose: on the spot to its heading
};
const char* ToString(RepositionPhase p);

struct ChildTaskState {
  ChildState state = ChildState::kLinking;
  double time_in_state_s = 0.0;
  double distance_in_state_m = 0.0;  // signed odometry since entering the state
  double total_time_s = 0.0;
  int found_streak = 0;  // successive frames with usable features
  int lost_frames = 0;   // successive frames without
  bool ever_found = false;
  double last_bearing_rad = 0.0;        // bearing of Ih when last seen (> 0: left)
  double last_mother_distance_m = 1e9;  // DistanceToMotherCentreM when last seen
  int c2_streak = 0;
  int c3_streak = 0;
  bool moving_on = false;              // C4 has fired; moving on before linking
  double distance_since_lost_m = 0.0;  // |odometry| since C4 fired
  double time_since_lost_s = 0.0;
  double close_unaligned_s = 0.0;  // matching: close but eq. 7 not met, continuously
  double misaligned_s = 0.0;       // independent matching: close with |kh| too large
  bool directed_arrived = false;   // directed: drove directed_distance_m (or stalled on it)
  double stall_time_s = 0.0;       // collision check window
  double stall_expected_m = 0.0;
  double stall_moved_m = 0.0;
  double sweep_clear_s = 0.0;  // clearing: the mother has reported her sweep free this long
  int clearing_sign = 0;       // clearing with the obstacle beside: +1 ahead, -1 back; 0 not chosen
  double blocked_s = 0.0;      // approaching: held by the team's bubble this long
  bool detour = false;         // repositioning round a robot in the way (not onto the axis)
  int retries = 0;
  int c4_events = 0;
  FailureCause failure = FailureCause::kNone;
  ChildCommand last_command;          // what was commanded in the previous step
  double curvature_trim_per_m = 0.0;  // learned in matching: omega / v that keeps Ih centred
  // Directed: (right - left) / 2 of the ring's gaps to the walls ahead, low-passed, and
  // whether both walls are seen; the mother's rear face in this state's odometry (its
  // clearance dead ahead plus the distance driven), low-passed, once seen.
  double wall_offset_m = 0.0;
  bool walls_seen = false;
  double face_ahead_m = 0.0;
  bool face_seen = false;
  // Matching: (right - left) / 2 of the ring's gaps to the entrance 22.5 deg ahead,
  // low-passed from 0 once both are seen, and, from the last usable frame since, the range
  // to Ih (RangeFromSuM), the camera's entry angle (CameraEntryAngleRad) and whether it
  // was aligned to pass the gate.
  double entry_offset_m = 0.0;
  bool entry_seen = false;
  double entry_range_m = 0.0;
  double entry_angle_rad = 0.0;
  bool entry_aligned = false;
  // Learned at the entrance, kept over retries: the entry angle its camera must see for
  // its body, not the camera, to be on the axis (the camera's mounting), > 0 with the
  // camera to the right; BodyAlignedFeatures.
  double entry_bias_rad = 0.0;
  // Repositioning: its phase, and the waypoint in K at the moment the state was entered.
  RepositionPhase reposition_phase = RepositionPhase::kBackOff;
  OdometryPose reposition_goal;
  OdometryPose odometry;         // integrated wheel odometry since entering the state, in K then
  ParkTarget park_target;        // latched when undocking began
  double parking_limit_s = 0.0;  // parking's timeout (longer for a far target)
};

struct Transition {
  ChildState from = ChildState::kLinking;
  ChildState to = ChildState::kLinking;
  const char* cause = "";  // static string, e.g. "C1: benchmark captured"
};

struct ChildStep {
  ChildTaskState next;
  ChildCommand command;
  bool transitioned = false;
  Transition transition;
};

// Conditions of Fig. 5, as named functions.
// C1: the benchmark captured, found in c1_frames successive frames.
bool C1BenchmarkCaptured(const ChildTaskParams& p, int found_streak);
// C2 (Remark 2): within the criterion distance by flist.
bool C2WithinCriterionDistance(const ChildTaskParams& p, const Features& f);
// C3 (Remark 3, eq. 7): kh in (-dk, dk), uh in (W/2 - du, W/2 + du), su >= seu.
bool C3EntryConditionHolds(const ChildTaskParams& p, const Features& f);
// C4: features lost for lost_frames_for_c4 successive frames.
bool C4FeaturesLost(const ChildTaskParams& p, int lost_frames);

// One step of the task machine.
ChildStep StepChild(const ChildTaskParams& p, const ChildTaskState& s, const ChildInputs& in);

// The entry angle the camera sees (alpha - pi / 2, > 0 with the camera left of the axis),
// at the range su gives (geometry::EntryAngleFromSlope); 0 when not usable.
double CameraEntryAngleRad(const ChildTaskParams& p, const Features& f);

// The forward distance ye of Ih from su: su is inversely as the depth of Ih along the
// optical axis (which the camera's pitch hardly changes, unlike vh), seu its value at de
// head-on. 0 when su is not positive.
double RangeFromSuM(const ChildTaskParams& p, double su_px);

// The features with kh shifted by what the camera sees when it stands entry_bias_rad to
// the right of the axis (around Ih, at the range su gives), pointing at Ih: aligning them
// (kh -> 0) puts it there. The features themselves when the bias is 0 or they are not
// usable.
Features BodyAlignedFeatures(const ChildTaskParams& p, double entry_bias_rad, const Features& f);

}  // namespace mdock::control
