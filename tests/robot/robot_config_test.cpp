#include "mdock/robot/robot_config.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"

namespace mdock::testing {
namespace {

control::Calibration DefaultCalibration(const robot::RobotConfig& c) {
  return control::ModelCalibration(c.camera, c.mount(), c.team.benchmark_width_m, 0.45,
                                   c.criterion_distance_m);
}

TEST(RobotConfig, TheGateIsTheStationsSweepPlusItsMargin) {
  const robot::RobotConfig c = DefaultRobotConfig();
  // The entrance's outer corners, in the mother's frame: x = -(0.30 + 0.26), y = +-(0.095 + 0.02).
  const double sweep_m = std::hypot(0.56, 0.115);
  EXPECT_NEAR(robot::SweepRadiusM(c), sweep_m, 1e-12);
  EXPECT_NEAR(robot::GateRadiusM(c), sweep_m + 0.08, 1e-12);
  robot::RobotConfig wider = c;
  wider.margins.gate_margin_m = 0.13;
  EXPECT_NEAR(robot::GateRadiusM(wider) - robot::GateRadiusM(c), 0.05, 1e-12);
  // The child waits in its gate band (0.04 m inside the gate) outside what the mother's
  // ring treats as her sweep (the sweep plus sweep_clearance_m).
  const control::ChildTaskParams p =
      robot::ChildTaskParamsFor(c, {}, control::DockingMode::kCoordinated);
  EXPECT_GT(p.gains.gate_radius_m - p.gains.gate_band_m,
            robot::SweepRadiusM(c) + c.margins.sweep_clearance_m);
  // A child that far from her body (clear_range_m) is outside the gate's band.
  EXPECT_NEAR(p.clear_range_m + 0.25, p.gains.gate_radius_m - p.gains.gate_band_m, 1e-12);
  // The simulator lays the station out with the same function: Ih on the plate.
  const StationLayout simulated = SimulatedStation();
  EXPECT_EQ(robot::LayOutStation(c.team).ih_x_m, simulated.ih_x_m);
  EXPECT_EQ(robot::LayOutStation(c.team).entrance_x_m, simulated.entrance_x_m);
}

TEST(RobotConfig, TaskParamsFollowFromTheBodiesMarginsAndCalibration) {
  const robot::RobotConfig c = DefaultRobotConfig();
  const control::Calibration cal = DefaultCalibration(c);
  const control::ChildTaskParams child =
      robot::ChildTaskParamsFor(c, cal, control::DockingMode::kIndependent);
  EXPECT_TRUE(child.Validate().empty());
  EXPECT_EQ(child.mode, control::DockingMode::kIndependent);
  EXPECT_EQ(child.tolerances.seu_px, cal.seu_px);
  EXPECT_DOUBLE_EQ(child.gains.mother_centre_behind_ih_m, 0.305);
  EXPECT_DOUBLE_EQ(child.gains.child_front_half_width_m, 0.085);
  // de less (front to camera 0.005 + standoff 0.005 + the stop margin 0.015).
  EXPECT_NEAR(child.directed_distance_m, 0.22 - 0.025, 1e-12);
  EXPECT_EQ(child.timeouts.total_s, c.max_task_time_s);
  robot::RobotConfig shorter = c;
  shorter.margins.directed_stop_margin_m = 0.035;
  EXPECT_NEAR(robot::ChildTaskParamsFor(shorter, cal, child.mode).directed_distance_m, 0.22 - 0.045,
              1e-12);

  const control::MotherTaskParams mother =
      robot::MotherTaskParamsFor(c, cal, control::DockingMode::kCoordinated);
  EXPECT_TRUE(mother.Validate().empty());
  EXPECT_EQ(mother.seu_px, cal.seu_px);
  // She holds still a little inside the gate: su there is below seu's, and grows as the
  // hold point moves in.
  EXPECT_GT(mother.hold_su_ratio, 0.3);
  EXPECT_LT(mother.hold_su_ratio, 1.0);
  robot::RobotConfig deeper = c;
  deeper.margins.mother_hold_inside_gate_m = 0.10;
  EXPECT_GT(robot::MotherTaskParamsFor(deeper, cal, mother.mode).hold_su_ratio,
            mother.hold_su_ratio);
}

TEST(RobotConfig, ValidateNamesEveryBadField) {
  robot::RobotConfig c;
  EXPECT_TRUE(c.Validate().empty());
  c.input_timeout_s = 0.0;
  c.pipeline_latency_frames = 9;
  c.tilt_rad = std::nan("");
  c.team.child_camera_height_m = 0.5;  // above H_GS
  c.detector.min_group_size = 0;
  const std::vector<std::string> p = c.Validate();
  ASSERT_EQ(p.size(), 5u);
  EXPECT_NE(p[0].find("tilt_rad"), std::string::npos);
  auto has = [&](const char* field) {
    for (const std::string& s : p)
      if (s.find(field) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("input_timeout_s"));
  EXPECT_TRUE(has("pipeline_latency_frames"));
  EXPECT_TRUE(has("hgs_height_m"));
  EXPECT_TRUE(has("detector.min_group_size"));
}

}  // namespace
}  // namespace mdock::testing
