#include "mdock/control/child_control_law.hpp"

#include <algorithm>
#include <cmath>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::control {

namespace {

// The laws command only from finite inputs: anything else (a NaN from a broken sensor or a
// division, an infinite reading) must stop the child, never steer it.
bool LawInputsFinite(const geometry::CameraIntrinsics& camera, const geometry::CameraMount& mount,
                     const Features& f) {
  return std::isfinite(camera.kx_px) && std::isfinite(camera.ky_px) &&
         std::isfinite(camera.u0_px) && std::isfinite(camera.v0_px) &&
         std::isfinite(mount.tilt_rad) && std::isfinite(mount.benchmark_height_m) &&
         std::isfinite(f.uh_px) && std::isfinite(f.vh_px) && std::isfinite(f.kh) &&
         std::isfinite(f.su_px);
}

bool TolerancesFinite(const geometry::EntryTolerances& tol, double de_m) {
  return std::isfinite(tol.du_px) && std::isfinite(tol.dk) && std::isfinite(tol.seu_px) &&
         std::isfinite(de_m);
}

// A command that came out not finite (an overflow of huge finite inputs) stops the child.
ChildCommand StopUnlessFinite(const ChildCommand& c) {
  return std::isfinite(c.v_mps) && std::isfinite(c.omega_radps) ? c : ChildCommand{};
}

// (W - 1) / 2 in double: W - 1 in int overflows for W = INT_MIN.
double CentreColumnPx(const geometry::CameraIntrinsics& camera) {
  return 0.5 * (static_cast<double>(camera.width_px) - 1.0);
}

}  // namespace

OdometryPose IntegrateOdometry(const OdometryPose& pose, double distance_m, double yaw_rad) {
  const double mid = pose.yaw_rad + 0.5 * yaw_rad;
  return {pose.x_m + distance_m * std::cos(mid), pose.y_m + distance_m * std::sin(mid),
          pose.yaw_rad + yaw_rad};
}

double OffAxisAngleRad(const geometry::PoseEstimate& pose) {
  // In {R}: the child at the origin, E = (xe, ye); the axis leaves E along -V_E.
  const double cx = -pose.xe_m, cy = -pose.ye_m;  // E to the child
  const double ax = -std::cos(pose.alpha_rad), ay = -std::sin(pose.alpha_rad);
  return std::atan2(ax * cy - ay * cx, ax * cx + ay * cy);
}

OdometryPose PreDockWaypoint(const geometry::PoseEstimate& pose, double predock_m) {
  const double ca = std::cos(pose.alpha_rad), sa = std::sin(pose.alpha_rad);
  // P = E - predock V_E in {R} (X_R right, Y_R forward); K has x = Y_R, y = -X_R.
  const double px_r = pose.xe_m - predock_m * ca, py_r = pose.ye_m - predock_m * sa;
  return {py_r, -px_r, std::atan2(-ca, sa)};
}

OdometryPose ParkGoalInK(const ParkTarget& target_M, double docked_x_M_m, double docked_y_M_m,
                         const OdometryPose& undocked) {
  // The child now at X_MK = (docked + undocked); the goal is X_MK^-1 target.
  const double x_m = docked_x_M_m + undocked.x_m, y_m = docked_y_M_m + undocked.y_m;
  const double c = std::cos(undocked.yaw_rad), s = std::sin(undocked.yaw_rad);
  const double dx = target_M.x_m - x_m, dy = target_M.y_m - y_m;
  return {c * dx + s * dy, -s * dx + c * dy, util::WrapToPi(target_M.yaw_rad - undocked.yaw_rad)};
}

double SteerTowardIh(const ChildGains& g, const geometry::CameraIntrinsics& camera, double uh_px) {
  const double omega = g.k_bearing_per_s * geometry::BearingOfIhRad(camera, uh_px);
  // No column to steer by (an infinite one would saturate the turn); std::clamp would pass
  // a NaN through.
  if (!std::isfinite(uh_px) || std::isnan(omega)) return 0.0;
  return std::clamp(omega, -g.max_omega_radps, g.max_omega_radps);
}

double BearingSpeedScale(const ChildGains& g, double bearing_rad) {
  const double scale = 1.0 - std::fabs(bearing_rad) / g.bearing_slowdown_rad;
  return std::isnan(scale) ? 0.0 : std::clamp(scale, 0.0, 1.0);  // no bearing: do not advance
}

double AdvanceSpeed(double k_advance_per_s, double seu_px, double su_px, double de_m,
                    double v_min_mps, double v_max_mps) {
  // su not positive or not finite (seu / su infinite or NaN): no speed to go by.
  if (!(su_px > 0.0)) return 0.0;
  const double v_mps =
      std::clamp(k_advance_per_s * (seu_px / su_px - 1.0) * de_m, v_min_mps, v_max_mps);
  return std::isfinite(v_mps) ? v_mps : 0.0;
}

ChildCommand ApproachCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                             const geometry::CameraMount& mount,
                             const geometry::EntryTolerances& tol, double de_m, const Features& f) {
  ChildCommand c;
  if (!LawInputsFinite(camera, mount, f) || !TolerancesFinite(tol, de_m)) return c;
  c.omega_radps = SteerTowardIh(g, camera, f.uh_px);
  c.v_mps = AdvanceSpeed(g.k_advance_per_s, tol.seu_px, f.su_px, de_m, g.approach_min_speed_mps,
                         g.approach_max_speed_mps) *
            BearingSpeedScale(g, geometry::BearingOfIhRad(camera, f.uh_px));
  c.v_mps = std::min(c.v_mps, GateSpeedLimit(g, camera, mount, tol, f));
  return StopUnlessFinite(c);
}

double SlopeAtCriterionDistance(double kh, double su_px, double seu_px) {
  return kh * seu_px / su_px;
}

bool AlignedForEntry(const geometry::EntryTolerances& tol, const Features& f) {
  return std::fabs(SlopeAtCriterionDistance(f.kh, f.su_px, tol.seu_px)) < tol.dk;
}

double RangeToIhM(const geometry::CameraIntrinsics& camera, const geometry::CameraMount& mount,
                  const Features& f) {
  const geometry::PoseEstimate pose = geometry::EstimatePose(camera, mount, f.uh_px, f.vh_px, f.kh);
  return pose.valid ? std::hypot(pose.xe_m, pose.ye_m) : 0.0;
}

namespace {

// The pose with E's range from su (head-on, ChildGains::su_depth_px_m), its column and slope
// as EstimatePose takes them; not valid when su_depth_px_m is not known.
geometry::PoseEstimate PoseFromSu(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                                  const geometry::CameraMount& mount, const Features& f) {
  geometry::PoseEstimate p;
  if (!(g.su_depth_px_m > 0.0) || !(f.su_px > 0.0)) return p;
  const double depth_m = g.su_depth_px_m / f.su_px;
  p.ye_m =
      (depth_m - mount.benchmark_height_m * std::sin(mount.tilt_rad)) / std::cos(mount.tilt_rad);
  if (!(p.ye_m > 0.0) || !std::isfinite(p.ye_m)) return p;
  p.xe_m = geometry::LateralFromColumn(camera, mount, f.uh_px, p.ye_m);
  p.alpha_rad = geometry::EntryAngleFromSlope(camera, mount, f.kh, p.xe_m, p.ye_m);
  p.valid = std::isfinite(p.xe_m) && p.alpha_rad > 0.0 && p.alpha_rad < util::kPi &&
            geometry::BenchmarkFacesCamera(p.pose());
  return p;
}

}  // namespace

double DistanceToMotherCentreM(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                               const geometry::CameraMount& mount, const Features& f) {
  geometry::PoseEstimate pose = geometry::EstimatePose(camera, mount, f.uh_px, f.vh_px, f.kh);
  if (!pose.valid && std::isfinite(f.uh_px) && std::isfinite(f.vh_px) && std::isfinite(f.kh)) {
    // The row at or beyond the horizon (ye not positive), or farther than su says: far.
    const geometry::PoseEstimate by_su = PoseFromSu(g, camera, mount, f);
    if (by_su.valid && !(pose.ye_m > 0.0 && pose.ye_m < by_su.ye_m)) pose = by_su;
  }
  if (!pose.valid) return 0.0;
  const double d = g.mother_centre_behind_ih_m;
  // The mother's centre in {R}; the child's front corners are +-w along X_R.
  const double mx = pose.xe_m + d * std::cos(pose.alpha_rad);
  const double my = pose.ye_m + d * std::sin(pose.alpha_rad);
  const double w = g.child_front_half_width_m;
  return std::min({std::hypot(mx, my), std::hypot(mx - w, my), std::hypot(mx + w, my)});
}

bool AtGate(const ChildGains& g, const geometry::CameraIntrinsics& camera,
            const geometry::CameraMount& mount, const Features& f) {
  return DistanceToMotherCentreM(g, camera, mount, f) <= g.gate_radius_m;
}

double GateSpeedLimit(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                      const geometry::CameraMount& mount, const geometry::EntryTolerances& tol,
                      const Features& f) {
  constexpr double kNoLimit = 1e9;
  const double kh_n = SlopeAtCriterionDistance(f.kh, f.su_px, tol.seu_px);
  if (std::fabs(kh_n) < g.gate_dk_ratio * tol.dk) return kNoLimit;
  const double distance_m = DistanceToMotherCentreM(g, camera, mount, f);
  if (distance_m > g.gate_radius_m) return kNoLimit;
  return distance_m > g.gate_radius_m - g.gate_band_m ? 0.0 : -g.matching_min_speed_mps;
}

ChildCommand MatchingCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                             const geometry::CameraMount& mount,
                             const geometry::EntryTolerances& tol, double de_m, const Features& f) {
  ChildCommand c;
  if (!LawInputsFinite(camera, mount, f) || !TolerancesFinite(tol, de_m)) return c;
  c.omega_radps = SteerTowardIh(g, camera, f.uh_px);
  const double centre_u = CentreColumnPx(camera);
  const bool centred = std::fabs(f.uh_px - centre_u) < g.matching_centre_first_px;
  const bool reached = f.su_px >= tol.seu_px;
  if (centred && !reached) {
    c.v_mps = AdvanceSpeed(g.k_advance_per_s, tol.seu_px, f.su_px, de_m, g.matching_min_speed_mps,
                           g.matching_max_speed_mps);
  }
  c.v_mps = std::min(c.v_mps, GateSpeedLimit(g, camera, mount, tol, f));
  return StopUnlessFinite(c);
}

double FovLimitRad(const ChildGains& g, const geometry::CameraIntrinsics& camera, double su_px) {
  const double half_width_px = CentreColumnPx(camera);
  return std::atan(std::max(0.0, half_width_px - 0.5 * su_px - g.fov_margin_px) / camera.kx_px);
}

AxisAim ComputeAxisAim(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                       const geometry::PoseEstimate& pose, const Features& f) {
  AxisAim a;
  a.ih_bearing_rad = geometry::BearingOfIhRad(camera, f.uh_px);
  a.fov_limit_rad = FovLimitRad(g, camera, f.su_px);
  a.valid = pose.valid;
  if (!a.valid) {
    a.aim_azimuth_rad = a.heading_change_rad = a.ih_bearing_rad;
    return a;
  }
  const double ca = std::cos(pose.alpha_rad);
  const double sa = std::sin(pose.alpha_rad);
  // The axis is E + s V_E; the child (the origin) projects onto it at s = -E . V_E.
  a.along_m = -(pose.xe_m * ca + pose.ye_m * sa);
  a.offset_right_m = pose.ye_m * ca - pose.xe_m * sa;
  const double lookahead_m =
      std::max(g.lookahead_fraction * std::fabs(a.along_m), g.lookahead_min_m);
  const double s_aim = std::min(a.along_m + lookahead_m, 0.0);
  a.aim_x_m = pose.xe_m + s_aim * ca;
  a.aim_y_m = pose.ye_m + s_aim * sa;
  a.aim_azimuth_rad = std::atan2(-a.aim_x_m, a.aim_y_m);
  a.heading_change_rad = std::clamp(a.aim_azimuth_rad, a.ih_bearing_rad - a.fov_limit_rad,
                                    a.ih_bearing_rad + a.fov_limit_rad);
  return a;
}

ChildCommand IndependentCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                                const geometry::CameraMount& mount,
                                const geometry::EntryTolerances& tol, double de_m,
                                const Features& f, bool matching) {
  ChildCommand c;
  if (!LawInputsFinite(camera, mount, f) || !TolerancesFinite(tol, de_m)) return c;
  if (matching && AtGate(g, camera, mount, f)) {  // at the gate: as coordinated
    return MatchingCommand(g, camera, mount, tol, de_m, f);
  }
  const geometry::PoseEstimate pose = geometry::EstimatePose(camera, mount, f.uh_px, f.vh_px, f.kh);
  const AxisAim aim = ComputeAxisAim(g, camera, pose, f);
  c.omega_radps =
      std::clamp(g.k_bearing_per_s * aim.heading_change_rad, -g.max_omega_radps, g.max_omega_radps);
  const double v_min = matching ? g.matching_min_speed_mps : g.approach_min_speed_mps;
  const double v_max = matching ? g.matching_max_speed_mps : g.approach_max_speed_mps;
  c.v_mps = AdvanceSpeed(g.k_advance_per_s, tol.seu_px, f.su_px, de_m, v_min, v_max) *
            BearingSpeedScale(g, aim.heading_change_rad);
  c.v_mps = std::min(c.v_mps, GateSpeedLimit(g, camera, mount, tol, f));
  return StopUnlessFinite(c);
}

ChildCommand ClearingCommand(const ClearingGains& g, double obstacle_m, double obstacle_bearing_rad,
                             double turn_clearance_m, double clear_ahead_m, double clear_behind_m,
                             int beside_sign) {
  constexpr double kAheadRad = util::kPi / 3.0;  // within 60 deg of the heading
  const double away_rad = util::WrapToPi(obstacle_bearing_rad + util::kPi);
  ChildCommand c;
  // No direction to clear in, or a clearance that is not a number: stand still. (An
  // infinite clearance is a valid "nothing there".)
  if (std::isnan(away_rad) || std::isnan(obstacle_m) || std::isnan(turn_clearance_m) ||
      std::isnan(clear_ahead_m) || std::isnan(clear_behind_m)) {
    return c;
  }
  if (std::fabs(away_rad) <= kAheadRad) {
    c.v_mps = g.speed_mps;
    c.omega_radps = g.turn_gain_per_s * away_rad;
  } else if (std::fabs(away_rad) >= util::kPi - kAheadRad) {
    c.v_mps = -g.speed_mps;  // the rear leads: turn it toward away_rad
    c.omega_radps = g.turn_gain_per_s * util::WrapToPi(away_rad - util::kPi);
  } else {
    c.v_mps = beside_sign > 0 ? g.speed_mps : -g.speed_mps;
  }
  c.omega_radps = obstacle_m < turn_clearance_m
                      ? 0.0
                      : std::clamp(c.omega_radps, -g.max_omega_radps, g.max_omega_radps);
  if ((c.v_mps > 0.0 && clear_ahead_m < g.stop_clearance_m) ||
      (c.v_mps < 0.0 && clear_behind_m < g.stop_clearance_m)) {
    c.v_mps = 0.0;
  }
  return c;
}

ChildCommand WaitingCommand(const ChildGains& g, const geometry::CameraIntrinsics& camera,
                            const geometry::CameraMount& mount, double standoff_radius_m,
                            double standoff_band_m, const Features& f) {
  ChildCommand c;
  if (!LawInputsFinite(camera, mount, f) || !std::isfinite(standoff_radius_m) ||
      !std::isfinite(standoff_band_m)) {
    return c;
  }
  c.omega_radps = SteerTowardIh(g, camera, f.uh_px);
  const double distance_m = DistanceToMotherCentreM(g, camera, mount, f);
  if (distance_m > standoff_radius_m + standoff_band_m) {
    c.v_mps = g.approach_max_speed_mps *
              BearingSpeedScale(g, geometry::BearingOfIhRad(camera, f.uh_px)) *
              std::min(1.0, (distance_m - standoff_radius_m) / 0.5);
    c.v_mps = std::max(c.v_mps, 0.0);
  } else if (distance_m < standoff_radius_m) {
    c.v_mps = -g.matching_max_speed_mps;
  }
  return StopUnlessFinite(c);
}

}  // namespace mdock::control
