#include "mdock/sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(DiffDrive, ArcIsExact) {
  // A quarter circle of radius 0.5 m from the origin heading +x ends at (0.5, 0.5) heading +y.
  const Pose2 end = IntegrateArc({0, 0, 0}, 0.5 * kPi / 2.0, kPi / 2.0, 1.0);
  EXPECT_NEAR(end.x_m, 0.5, 1e-12);
  EXPECT_NEAR(end.y_m, 0.5, 1e-12);
  EXPECT_NEAR(end.yaw_rad, kPi / 2.0, 1e-12);
  const Pose2 straight = IntegrateArc({1, 2, kPi / 2.0}, 0.2, 0.0, 2.0);
  EXPECT_NEAR(straight.x_m, 1.0, 1e-12);
  EXPECT_NEAR(straight.y_m, 2.4, 1e-12);
}

TEST(DiffDrive, AccelerationAndSpeedLimits) {
  DriveLimits limits;  // 0.3 m/s, 0.6 m/s^2
  DriveState s;
  s = StepDrive(limits, s, 1.0, 0.0, {}, 0.1);
  EXPECT_NEAR(s.v_mps, 0.06, 1e-12);  // 0.6 m/s^2 * 0.1 s
  for (int i = 0; i < 100; ++i) s = StepDrive(limits, s, 1.0, 0.0, {}, 0.1);
  EXPECT_NEAR(s.v_mps, 0.3, 1e-12);
  double v = 0.0, w = -10.0;
  LimitCommand(limits, 0.0, 0.0, 1.0, v, w);
  EXPECT_NEAR(w, -1.5, 1e-12);  // clamped to the speed limit, reachable within 1 s at 4 rad/s^2
}

TEST(DiffDrive, WheelBiasCurvesAStraightCommand) {
  DriveLimits limits;
  DriveState s;
  s.v_mps = 0.2;
  const WheelErrors right_faster{0.0, 0.02};
  for (int i = 0; i < 50; ++i) s = StepDrive(limits, s, 0.2, 0.0, right_faster, 0.1);
  EXPECT_GT(s.X_WB.yaw_rad, 0.0);  // turns left
  EXPECT_GT(s.X_WB.y_m, 0.0);
  EXPECT_NEAR(s.omega_actual_radps, 0.2 * 0.02 / 0.15, 1e-9);
  EXPECT_NEAR(s.v_actual_mps, 0.2 * 1.01, 1e-9);
}

}  // namespace
}  // namespace mdock::sim
