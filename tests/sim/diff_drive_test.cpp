#include "mdock/sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mdock/control/child_control_law.hpp"
#include "mdock/sim/docking_world.hpp"
#include "mdock/sim/world_config.hpp"
#include "mdock/util/angles.hpp"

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

TEST(DiffDrive, EncodersSeeTheWheelsTurnNotTheirTravelOverTheFloor) {
  DriveLimits limits;
  DriveState s;
  s.v_mps = 0.2;
  // The left wheel 2 % small and slipping 1 %: the encoders see a straight line.
  WheelErrors e;
  e.left_ground = WheelGroundFactor(-0.02, 0.01);
  EXPECT_DOUBLE_EQ(e.left_ground, 0.98 * 0.99);
  for (int i = 0; i < 50; ++i) s = StepDrive(limits, s, 0.2, 0.0, e, 0.1);
  EXPECT_NEAR(s.v_encoder_mps, 0.2, 1e-12);
  EXPECT_NEAR(s.omega_encoder_radps, 0.0, 1e-12);
  const double left = 0.2 * e.left_ground, right = 0.2;
  EXPECT_NEAR(s.v_actual_mps, (left + right) / 2.0, 1e-12);
  EXPECT_NEAR(s.omega_actual_radps, (right - left) / limits.wheel_base_m, 1e-12);
  EXPECT_GT(s.X_WB.yaw_rad, 0.0);  // it curves left, which its encoders cannot tell
}

TEST(DiffDrive, GroundFactorsOfOneChangeNothingBitForBit) {
  DriveLimits limits;
  WheelErrors with_speed{0.013, -0.021};
  WheelErrors explicit_ones = with_speed;
  explicit_ones.left_ground = WheelGroundFactor(0.0, 0.0);
  explicit_ones.right_ground = WheelGroundFactor(0.0, 0.0);
  DriveState a, b;
  for (int i = 0; i < 40; ++i) {
    a = StepDrive(limits, a, 0.25, 0.4, with_speed, 1.0 / 60.0);
    b = StepDrive(limits, b, 0.25, 0.4, explicit_ones, 1.0 / 60.0);
  }
  EXPECT_EQ(a.X_WB.x_m, b.X_WB.x_m);
  EXPECT_EQ(a.X_WB.yaw_rad, b.X_WB.yaw_rad);
  EXPECT_EQ(a.v_actual_mps, a.v_encoder_mps);
  EXPECT_EQ(a.omega_actual_radps, a.omega_encoder_radps);
  EXPECT_EQ(TurnOnTheSpotGroundGain(with_speed), 1.0);
  EXPECT_EQ(TurnOnTheSpotEncoderGain(with_speed), 1.0 + (0.013 - 0.021) / 2.0);
}

// The child driven straight for about 1.5 m in the world, its wheel encoders dead-reckoned
// (control::IntegrateOdometry, as the child integrates them) beside the truth.
struct DeadReckoning {
  Pose2 truth, reckoned;
  double encoder_m = 0.0, true_m = 0.0;  // the first and the second half's distances
  double encoder_first_m = 0.0, true_first_m = 0.0;
};

DeadReckoning DriveStraight(const NoiseProfile& profile, std::uint64_t seed,
                            double omega_radps = 0.0) {
  WorldConfig config = WorldConfig::Defaults();
  config.profiles["test"] = profile;
  RunOptions o;
  o.profile = "test";
  o.seed = seed;
  o.child_start_M = {1.0, -1.5, M_PI / 2.0};  // beside the mother, heading along +y
  DockingWorld world(config, o);
  control::OdometryPose odo{o.child_start_M.x_m, o.child_start_M.y_m, o.child_start_M.yaw_rad};
  DeadReckoning r;
  constexpr int kSteps = 120;  // 8 s at 15 frames/s, 0.2 m/s
  for (int i = 0; i < kSteps; ++i) {
    const Pose2 before = world.X_WK();
    control::ChildCommand c;
    c.v_mps = 0.2;
    c.omega_radps = omega_radps;
    EXPECT_FALSE(world.Advance(c, 0.0, control::PlatformCommand::kHold)) << "step " << i;
    const RobotSensors s = world.Sensors();
    odo = control::IntegrateOdometry(odo, s.odometry_distance_m, s.odometry_yaw_rad);
    const double moved_m = std::hypot(world.X_WK().x_m - before.x_m, world.X_WK().y_m - before.y_m);
    r.encoder_m += s.odometry_distance_m;
    r.true_m += moved_m;
    if (i < kSteps / 2) {
      r.encoder_first_m += s.odometry_distance_m;
      r.true_first_m += moved_m;
    }
  }
  r.truth = world.X_WK();
  r.reckoned = {odo.x_m, odo.y_m, odo.yaw_rad};
  return r;
}

double PositionError(const DeadReckoning& r) {
  return std::hypot(r.truth.x_m - r.reckoned.x_m, r.truth.y_m - r.reckoned.y_m);
}

NoiseProfile WheelsOnly(double radius_error, double slip) {
  NoiseProfile p = IdealProfile();
  p.wheel_radius_error_fraction = radius_error;
  p.wheel_slip_max_fraction = slip;
  return p;
}

TEST(NoiseProfileOdometry, IdealEncodersDeadReckonTheTruth) {
  for (const double omega : {0.0, 0.3}) {
    const DeadReckoning r = DriveStraight(IdealProfile(), 7, omega);
    EXPECT_GT(r.true_m, 1.4);
    // Exact on a straight line; on an arc, what the midpoint rule leaves of each step's.
    EXPECT_LT(PositionError(r), omega == 0.0 ? 1e-9 : 1e-4) << omega;
    EXPECT_NEAR(util::WrapToPi(r.truth.yaw_rad - r.reckoned.yaw_rad), 0.0, 1e-9) << omega;
  }
  // The realistic profile's speed errors are the motor controllers': the encoders see them.
  const DeadReckoning real = DriveStraight(RealisticProfile(), 7);
  EXPECT_LT(PositionError(real), 1e-5);
  EXPECT_GT(std::fabs(real.truth.x_m - 1.0), 1e-3);  // it did not drive straight
}

TEST(NoiseProfileOdometry, WheelRadiusErrorScalesAndCurvesWhatTheEncodersSee) {
  const double e = 0.02;
  const DeadReckoning ideal = DriveStraight(IdealProfile(), 1);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const DeadReckoning r = DriveStraight(WheelsOnly(e, 0.0), seed);
    // The encoders see what ideal wheels do, a straight line...
    EXPECT_NEAR(r.encoder_m, ideal.encoder_m, 1e-12);
    EXPECT_NEAR(r.reckoned.x_m, 1.0, 1e-9);
    // ... the floor moves it by each wheel's true radius, a per-trial constant: the ratio of
    // true to encoder distance is the same in both halves, within 1 +- e, and it curves by
    // (e_r - e_l) / b per metre.
    const double ratio = r.true_m / r.encoder_m;
    EXPECT_GT(std::fabs(ratio - 1.0), 1e-5) << seed;
    EXPECT_LE(std::fabs(ratio - 1.0), e) << seed;
    EXPECT_NEAR(r.true_first_m / r.encoder_first_m, ratio, 1e-3) << seed;
    const double turned = std::fabs(util::WrapToPi(r.truth.yaw_rad - r.reckoned.yaw_rad));
    EXPECT_GT(turned, 1e-4) << seed;
    EXPECT_LE(turned, r.encoder_m * 2.0 * e / 0.15) << seed;
    EXPECT_GT(PositionError(r), 1e-3) << seed;
  }
}

TEST(NoiseProfileOdometry, SlipLosesTravelTheEncodersCountFreshEveryStep) {
  const DeadReckoning r = DriveStraight(WheelsOnly(0.0, 0.05), 3);
  // Each wheel loses U[0, 5 %] every step: 2.5 % on average, never more than 5 %.
  const double lost = 1.0 - r.true_m / r.encoder_m;
  EXPECT_GT(lost, 0.02);
  EXPECT_LT(lost, 0.03);
  EXPECT_GT(PositionError(r), 0.02);
  EXPECT_GT(std::fabs(util::WrapToPi(r.truth.yaw_rad - r.reckoned.yaw_rad)), 1e-4);
}

TEST(NoiseProfileOdometry, TheHarshProfilesWheelsDriftTheSameForTheSameSeed) {
  const DeadReckoning a = DriveStraight(HarshProfile(), 11), b = DriveStraight(HarshProfile(), 11);
  EXPECT_EQ(a.truth.x_m, b.truth.x_m);
  EXPECT_EQ(a.truth.y_m, b.truth.y_m);
  EXPECT_EQ(a.truth.yaw_rad, b.truth.yaw_rad);
  EXPECT_EQ(a.reckoned.x_m, b.reckoned.x_m);
  const DeadReckoning c = DriveStraight(HarshProfile(), 12);
  EXPECT_NE(a.truth.x_m, c.truth.x_m);
  EXPECT_GT(PositionError(a), 1e-3);
}

}  // namespace
}  // namespace mdock::sim
