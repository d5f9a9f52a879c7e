#include "mdock/robot/robot_config.hpp"

#include <algorithm>
#include <cmath>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/range_check.hpp"

namespace mdock::robot {

std::vector<std::string> RobotConfig::Validate() const {
  using util::Bound;
  using util::CheckRange;
  std::vector<std::string> e;
  CheckRange(e, "tilt_rad", tilt_rad, 0.0, util::kPi / 2.0, Bound::kOpen, Bound::kOpen);
  CheckRange(e, "tolerance_u_px", tolerance_u_px, 0.0, 1e4, Bound::kOpen);
  CheckRange(e, "tolerance_k", tolerance_k, 0.0, 100.0, Bound::kOpen);
  CheckRange(e, "criterion_distance_m", criterion_distance_m, 0.0, 100.0, Bound::kOpen);
  CheckRange(e, "camera_rate_hz", camera_rate_hz, 1.0, 200.0);
  CheckRange(e, "max_task_time_s", max_task_time_s, 0.0, 1e6);
  CheckRange(e, "input_timeout_s", input_timeout_s, 0.0, 60.0, Bound::kOpen);
  CheckRange(e, "pipeline_latency_frames", pipeline_latency_frames, 0, 8);
  for (std::string& p : util::ValidateFields(margins, "margins")) e.push_back(std::move(p));
  for (std::string& p : MarginProblems(margins, child, "margins.")) e.push_back(std::move(p));
  if (!(BenchmarkHeightAboveCameraM(team) > 0.0)) {
    e.push_back("team.hgs_height_m: H_GS must be above the camera (h > 0)");
  }
  for (const std::string& p : detector.Validate()) e.push_back("detector." + p);
  util::CheckRange(e, "child_id", child_id, 0, 255);
  util::CheckRange(e, "child_priority", child_priority, -1000000, 1000000);
  return e;
}

std::vector<std::string> MarginProblems(const SafetyMargins& margins,
                                        const control::ChildTaskParams& child,
                                        const std::string& prefix) {
  std::vector<std::string> e;
  const double needed_m = child.gains.gate_band_m + margins.sweep_clearance_m;
  if (margins.gate_margin_m <= needed_m) {
    e.push_back(prefix +
                "gate_margin_m: must exceed the child's gate_band_m plus sweep_clearance_m (" +
                std::to_string(needed_m) + " m), got " + std::to_string(margins.gate_margin_m) +
                ": a child waiting at the gate would stand where the mother's ring stops her turn");
  }
  return e;
}

double SweepRadiusM(const RobotConfig& config) {
  const TeamGeometry& t = config.team;
  const StationLayout station = LayOutStation(t);
  return std::hypot(station.entrance_x_m,
                    t.station_entrance_width_m / 2.0 + t.station_wall_thickness_m);
}

double GateRadiusM(const RobotConfig& config) {
  return SweepRadiusM(config) + config.margins.gate_margin_m;
}

control::ChildTaskParams ChildTaskParamsFor(const RobotConfig& config,
                                            const control::Calibration& calibration,
                                            control::DockingMode mode) {
  control::ChildTaskParams p = config.child;
  const TeamGeometry& t = config.team;
  p.mode = mode;
  p.camera = config.camera;
  p.mount = config.mount();
  p.tolerances = {config.tolerance_u_px, config.tolerance_k, calibration.seu_px};
  p.calibration = calibration;
  // Directed: from the camera at de from Ih, drive until the camera is this far from it:
  // the child's front then stops short of the plate with the whole child on the platform.
  const double front_to_camera_m = t.child_length_m / 2.0 - t.child_camera_forward_m;
  const double stop_distance_m =
      front_to_camera_m + t.benchmark_standoff_m + config.margins.directed_stop_margin_m;
  p.directed_distance_m = calibration.criterion_distance_m - stop_distance_m;
  // ... or until its ring sees the body's rear face this near: the front as far from the
  // plate.
  p.directed_front_clearance_m = t.benchmark_standoff_m + config.margins.directed_stop_margin_m;
  p.camera_forward_m = t.child_camera_forward_m;
  p.entry_spare_m = (t.station_entrance_width_m - t.child_width_m) / 2.0;
  const StationLayout station = LayOutStation(t);
  p.gains.mother_centre_behind_ih_m = -station.ih_x_m;
  p.gains.child_front_half_width_m = t.child_width_m / 2.0;
  p.gains.su_depth_px_m =
      calibration.seu_px * (calibration.criterion_distance_m * std::cos(p.mount.tilt_rad) +
                            p.mount.benchmark_height_m * std::sin(p.mount.tilt_rad));
  p.gains.gate_radius_m = GateRadiusM(config);
  // Clearing: a child this far from the mother's body is outside the gate's band (the
  // nearest that body gets to its centre is its half width or half length).
  p.clear_range_m = GateRadiusM(config) - p.gains.gate_band_m -
                    std::min(t.mother_body_length_m, t.mother_body_width_m) / 2.0;
  // The corners reach hypot(L/2, W/2) from the centre when it turns, the sides only W/2.
  p.turn_clearance_m = std::hypot(t.child_length_m / 2.0, t.child_width_m / 2.0) -
                       std::min(t.child_length_m, t.child_width_m) / 2.0 + 0.015;
  p.standoff_radius_m = GateRadiusM(config) + config.margins.standoff_beyond_gate_m;
  // Docked: its front short of the body's rear face by the standoff and the stop margin.
  p.docked_x_M_m = station.rear_x_m - t.benchmark_standoff_m -
                   config.margins.directed_stop_margin_m - t.child_length_m / 2.0;
  p.docked_y_M_m = 0.0;
  p.timeouts.total_s = config.max_task_time_s;
  return p;
}

control::MotherTaskParams MotherTaskParamsFor(const RobotConfig& config,
                                              const control::Calibration& calibration,
                                              control::DockingMode mode) {
  control::MotherTaskParams p = config.mother;
  const StationLayout station = LayOutStation(config.team);
  const geometry::CameraMount mount = config.mount();
  // su of a head-on view at a range from Ih, by the model (eqs. 1-4).
  auto su_at = [&](double range_m) {
    return geometry::PredictFeatures(config.camera, mount, {0.0, range_m, util::kPi / 2.0},
                                     config.team.benchmark_width_m)
        .su_px;
  };
  const double gate_range_m = GateRadiusM(config) + station.ih_x_m;
  p.hold_su_ratio = su_at(gate_range_m - config.margins.mother_hold_inside_gate_m) /
                    su_at(calibration.criterion_distance_m);
  p.mode = mode;
  p.seu_px = calibration.seu_px;
  return p;
}

}  // namespace mdock::robot
