// The child's control laws: small pure functions of the image features (the paper gives
// none). Commands are (v forward, omega counter-clockwise = left positive); the robot
// applies its own saturations and acceleration limits.
//
// Every command is finite: a law given a non-finite feature, camera, mount, tolerance or
// distance commands zero (stop), as it does when its result overflows
// (tests/control/non_finite_inputs_property_test.cpp).
#pragma once

#include "mdock/control/features.hpp"
#include "mdock/control/park_target.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/geometry/docking_conditions.hpp"
#include "mdock/geometry/pose_from_features.hpp"

namespace mdock::control {

struct ChildCommand {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

struct ChildGains {
  // Steering by uh: omega = k_bearing * bearing(uh), saturated.
  double k_bearing_per_s = 2.0;
  double max_omega_radps = 1.0;
  // v is scaled by max(0, 1 - |bearing| / bearing_slowdown_rad): turn before advancing.
  double bearing_slowdown_rad = 0.6;
  // Advancing by su: v = k_advance (seu / su - 1) de, clamped to [min, max].
  double k_advance_per_s = 0.5;
  double approach_min_speed_mps = 0.05;
  double approach_max_speed_mps = 0.25;
  double matching_min_speed_mps = 0.03;
  double matching_max_speed_mps = 0.08;
  // Matching advances and rotates alternately: no advance while |uh - W/2| >= this.
  double matching_centre_first_px = 15.0;
  // The gate: the circle of gate_radius_m about the mother's centre, which lies
  // mother_centre_behind_ih_m behind Ih along the entry direction. Outside it the child is
  // clear of the station walls, even while the mother turns (they sweep a circle about her
  // centre). The child enters it only aligned (|kh seu / su| < dk): in matching it waits at
  // it for the mother (coordinated) or for the task machine to back off (independent). The
  // child locates the centre from its features (geometry::EstimatePose), never from truth.
  double gate_radius_m = 0.62;
  double gate_band_m = 0.04;
  // ... and only this well aligned: |kh seu / su| < gate_dk_ratio dk. Eq. 7's dk = 0.02 is
  // 2.3 deg of entry angle, 1.2 cm off the axis at the gate, more than the 1 cm the child
  // has to either side in the entrance; half of it is 6 mm.
  double gate_dk_ratio = 0.5;
  double mother_centre_behind_ih_m = 0.305;
  // The gate is kept by the camera and by the child's front corners, this far to either
  // side of it (bc / 2).
  double child_front_half_width_m = 0.085;
  // su times the depth of H_GS head-on (px m): seu (de cos theta + h sin theta), from the
  // calibration. Far away the row vh says little of the range (H_GS 12 cm above the camera
  // is 1.8 deg above its horizon at 3.9 m), and a camera pitched up by a mount error of
  // that much images H_GS at or below the horizon it assumes, where the row's inversion
  // fails; the distance to the mother is then taken from su (DistanceToMotherCentreM).
  // 0: not known (such a failed inversion counts as close).
  double su_depth_px_m = 0.0;
  // Independent mode: aim at the entry axis this far ahead of the child's projection on it,
  // max(fraction * distance along the axis to E, min), never beyond E.
  double lookahead_fraction = 0.3;
  double lookahead_min_m = 0.15;
  // Independent mode: keep Ih (and half of H_GS, su / 2) this far inside the image edge.
  double fov_margin_px = 40.0;
  // Independent mode, too far off the entry axis to reach it in view (seen from E, more
  // than reposition_angle_rad from the axis): back off straight, drive blind, by odometry,
  // to the pre-dock point predock_distance_m out on the axis, turn to face E, and find it
  // again.
  double reposition_angle_rad = 0.35;
  double predock_distance_m = 0.8;
  double reposition_range_m = 1.0;     // ... checked within this range of E, and at C2
  double reposition_backoff_m = 0.25;  // first straight back this far, then turn
  double reposition_speed_mps = 0.2;
  double reposition_turn_radps = 0.8;
  double reposition_heading_gain_per_s = 2.0;
};

// A planar pose in the child's frame K at some instant: x forward, y left.
struct OdometryPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// Advances an odometry pose by one step's distance and turn (midpoint heading).
OdometryPose IntegrateOdometry(const OdometryPose& pose, double distance_m, double yaw_rad);

// The angle between the entry axis and the child's position seen from E (0 on the axis).
double OffAxisAngleRad(const geometry::PoseEstimate& pose);

// The pre-dock point on the entry axis predock_m out from E, with the heading there facing
// E, in K (x forward, y left) at the moment of the estimate.
OdometryPose PreDockWaypoint(const geometry::PoseEstimate& pose, double predock_m);

// A park target in M as a goal in K, K being where the child stood when undocking began
// (docked at (docked_x_M_m, docked_y_M_m), facing her +x) moved by undocked since then.
OdometryPose ParkGoalInK(const ParkTarget& target_M, double docked_x_M_m, double docked_y_M_m,
                         const OdometryPose& undocked);

// Steering by uh: omega = k * atan((u0 - uh) / kx), saturated (turn toward Ih); 0 when uh
// is not finite or the turn is NaN.
double SteerTowardIh(const ChildGains& g, const geometry::CameraIntrinsics& camera, double uh_px);

// Turn before advancing: 1 - |bearing| / slowdown, in [0, 1]; 0 (do not advance) for a NaN.
double BearingSpeedScale(const ChildGains& g, double bearing_rad);

// Advancing by su: v = clamp(k (seu / su - 1) de, v_min, v_max); seu / su ~ d / de, so this
// is k (d - de) for a head-on approach. 0 when su is not positive or the speed is not finite.
double AdvanceSpeed(double k_advance_per_s, double seu_px, double su_px, double de_m,
                    double v_min_mps, double v_max_mps);

// Approaching in coordinated mode: aim at Ih, advance by su, within the gate's limit.
ChildCommand ApproachCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                             const geometry::CameraMount& mount,
                             const geometry::EntryTolerances& tol, double de_m, const Features& f);

// Remark 2: kh scaled to the criterion distance, kh seu / su (|kh| and su both grow about as
// 1 / distance, so this measures the entry offset alone).
double SlopeAtCriterionDistance(double kh, double su_px, double seu_px);

// Aligned enough to pass the gate: |kh seu / su| < dk.
bool AlignedForEntry(const geometry::EntryTolerances& tol, const Features& f);

// Matching (section 3.3, "advance and rotate alternately"): centre uh (rotating only while
// |uh - W/2| >= matching_centre_first_px), advance slowly until su >= seu, and stop at the gate
// (AtGate) while not AlignedForEntry, waiting for the mother.
ChildCommand MatchingCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                             const geometry::CameraMount& mount,
                             const geometry::EntryTolerances& tol, double de_m, const Features& f);

// The range from the camera's ground point to E, by the inverse model
// (geometry::EstimatePose); 0 when the inversion is not valid.
double RangeToIhM(const geometry::CameraIntrinsics& camera, const geometry::CameraMount& mount,
                  const Features& f);

// The distance to the mother's centre, E + V_E * mother_centre_behind_ih_m, from the nearest
// of the camera's ground point and the child's two front corners, from the features by the
// inverse model (geometry::EstimatePose). Where that inversion is not valid because the row
// puts H_GS at or beyond the horizon (or farther than su does), E's range comes from su
// instead (ChildGains::su_depth_px_m); 0 when neither is valid (treated as close).
double DistanceToMotherCentreM(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                               const geometry::CameraMount& mount, const Features& f);

// At or inside the gate: DistanceToMotherCentreM <= gate_radius_m.
bool AtGate(const ChildGains& g, const geometry::CameraIntrinsics& camera,
            const geometry::CameraMount& mount, const Features& f);

// The gate as a limit on the forward speed, for every law that advances: none when aligned
// (|kh seu / su| < gate_dk_ratio dk) or outside the gate circle; 0 (wait) within gate_band_m inside
// it; reversing at matching_min_speed_mps deeper inside (out of the walls' sweep).
double GateSpeedLimit(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                      const geometry::CameraMount& mount, const geometry::EntryTolerances& tol,
                      const Features& f);

// Independent mode: where the child aims to reach the entry axis.
struct AxisAim {
  bool valid = false;           // the pose estimate was valid
  double offset_right_m = 0.0;  // child's signed distance from the entry axis, > 0 when it is
                                // right of the axis looking along V_E: ye cos a - xe sin a
  double along_m = 0.0;         // child's position along the axis from E (< 0 before the entry)
  double aim_x_m = 0.0;         // aim point on the axis, in {R}
  double aim_y_m = 0.0;
  double aim_azimuth_rad = 0.0;     // of the aim point from Y_R, counter-clockwise (left) positive
  double ih_bearing_rad = 0.0;      // camera bearing of Ih
  double fov_limit_rad = 0.0;       // largest |bearing of Ih| allowed after the turn
  double heading_change_rad = 0.0;  // the aim azimuth clamped to keep Ih in view
};

// The largest |bearing| at which Ih and half of H_GS stay fov_margin_px inside the image:
// atan((W/2 - su/2 - margin) / kx), at least 0.
double FovLimitRad(const ChildGains& g, const geometry::CameraIntrinsics& camera, double su_px);

// Pure pursuit toward the entry axis from the estimated pose (EstimatePose): the aim point is
// on the axis at along_m + max(fraction |along_m|, lookahead_min), but not past E; the heading
// change toward it is clamped to [b - limit, b + limit], b the bearing of Ih, so Ih stays in
// view after the turn.
AxisAim ComputeAxisAim(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                       const geometry::PoseEstimate& pose, const Features& f);

// Independent mode, approaching or matching: omega = k_bearing * heading change of the aim
// (SteerTowardIh when the pose is not valid), v by su as ApproachCommand; in matching at the
// gate it is MatchingCommand (past the gate the offset can no longer be corrected).
ChildCommand IndependentCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                                const geometry::CameraMount& mount,
                                const geometry::EntryTolerances& tol, double de_m,
                                const Features& f, bool matching);

// Clearing the mother's sweep (team safety): move away from the nearest obstacle the
// child's own ring sees at obstacle_bearing_rad (in K). Ahead: reverse; behind: forward;
// beside: straight on, since turning on the spot swings the corners into it. Steering
// turns the direction of travel away from it, but only once the obstacle is no nearer than
// turn_clearance_m (the corners swing out when turning); never into less than
// stop_clearance_m ahead or behind. Zero when the bearing is not finite or a distance is
// NaN (an infinite clearance means nothing there).
struct ClearingGains {
  double speed_mps = 0.08;
  double turn_gain_per_s = 1.0;
  double max_omega_radps = 0.6;
  double stop_clearance_m = 0.05;
};
// beside_sign (+1 ahead, -1 back) is the way it goes with the obstacle beside, kept once
// chosen so that it does not dither.
ChildCommand ClearingCommand(const ClearingGains& g, double obstacle_m, double obstacle_bearing_rad,
                             double turn_clearance_m, double clear_ahead_m, double clear_behind_m,
                             int beside_sign);

// Waiting for the mother's grant (team): face Ih and hold the child's front at
// standoff_radius_m from her centre (by DistanceToMotherCentreM), out of her sweep and of the
// entry corridor: forward while farther than standoff + band, back while nearer than
// standoff, still between.
ChildCommand WaitingCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                            const geometry::CameraMount& mount, double standoff_radius_m,
                            double standoff_band_m, const Features& f);

}  // namespace mdock::control
