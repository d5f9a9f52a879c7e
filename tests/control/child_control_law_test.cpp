#include "mdock/control/child_control_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mdock/util/angles.hpp"

namespace mdock::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

geometry::CameraIntrinsics Cam() {
  return geometry::IntrinsicsFromDiagonalFov(640, 480, 61 * kDeg);
}
geometry::CameraMount Mount() { return geometry::CameraMount{15 * kDeg, 0.12}; }
constexpr double kLength = 0.12;

Features Seen(const geometry::BenchmarkPose& pose) {
  const geometry::PredictedFeatures p = geometry::PredictFeatures(Cam(), Mount(), pose, kLength);
  return Features{true, p.uh_px, p.vh_px, p.kh, p.su_px};
}

// Features with vh where a head-on benchmark is imaged at the range su implies (Table 1's
// seu = 203 px at de = 0.3 m in these tests: range = de seu / su), so that the gate, which
// reads the range from vh, agrees with su.
Features At(double uh, double kh, double su) {
  const double range_m = 0.3 * 203.0 / su;
  const geometry::PredictedFeatures p =
      geometry::PredictFeatures(Cam(), Mount(), {0.0, range_m, M_PI / 2}, kLength);
  return Features{true, uh, p.vh_px, kh, su};
}

// The child as seen after turning by psi (counter-clockwise) on the spot.
geometry::BenchmarkPose Turned(const geometry::BenchmarkPose& p, double psi) {
  return {p.xe_m * std::cos(psi) + p.ye_m * std::sin(psi),
          -p.xe_m * std::sin(psi) + p.ye_m * std::cos(psi), p.alpha_rad - psi};
}

TEST(ChildControlLaw, TurnsTowardIh) {
  const ChildGains g;
  const geometry::CameraIntrinsics c = Cam();
  EXPECT_GT(SteerTowardIh(g, c, 100), 0.0);  // Ih left of centre: turn left (ccw)
  EXPECT_LT(SteerTowardIh(g, c, 540), 0.0);  // right of centre: turn right
  EXPECT_DOUBLE_EQ(SteerTowardIh(g, c, c.u0_px), 0.0);
  EXPECT_NEAR(SteerTowardIh(g, c, 300), g.k_bearing_per_s * std::atan((c.u0_px - 300) / c.kx_px),
              1e-12);
  EXPECT_DOUBLE_EQ(SteerTowardIh(g, c, -2000), g.max_omega_radps);  // saturated
  EXPECT_DOUBLE_EQ(SteerTowardIh(g, c, 3000), -g.max_omega_radps);
  // A benchmark to the child's left in {R} makes it turn left.
  EXPECT_GT(
      ApproachCommand(g, c, Mount(), {5, 0.02, 203}, 0.3, Seen({-0.3, 1.5, M_PI / 2})).omega_radps,
      0.0);
  EXPECT_LT(
      ApproachCommand(g, c, Mount(), {5, 0.02, 203}, 0.3, Seen({0.3, 1.5, M_PI / 2})).omega_radps,
      0.0);
}

TEST(ChildControlLaw, AdvanceSlowsAsSuGrowsAndIsClamped) {
  EXPECT_DOUBLE_EQ(AdvanceSpeed(0.5, 200, 100, 0.3, 0.05, 0.25), 0.15);  // 0.5 * 1 * 0.3
  EXPECT_DOUBLE_EQ(AdvanceSpeed(0.5, 200, 10, 0.3, 0.05, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(AdvanceSpeed(0.5, 200, 199, 0.3, 0.05, 0.25), 0.05);
  EXPECT_DOUBLE_EQ(AdvanceSpeed(0.5, 200, 400, 0.3, 0.0, 0.25), 0.0);
  double last = 1e9;
  for (double su = 20; su < 250; su += 5) {
    const double v = AdvanceSpeed(0.5, 200, su, 0.3, 0.0, 0.25);
    EXPECT_LE(v, last);
    last = v;
  }
}

TEST(ChildControlLaw, TurnsBeforeAdvancing) {
  const ChildGains g;
  EXPECT_DOUBLE_EQ(BearingSpeedScale(g, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(BearingSpeedScale(g, -g.bearing_slowdown_rad), 0.0);
  EXPECT_DOUBLE_EQ(BearingSpeedScale(g, 2.0), 0.0);
  const geometry::CameraIntrinsics c = Cam();
  EXPECT_GT(ApproachCommand(g, c, Mount(), {5, 0.02, 203}, 0.3, At(319.5, 0, 60)).v_mps,
            ApproachCommand(g, c, Mount(), {5, 0.02, 203}, 0.3, At(60, 0, 60)).v_mps);
}

TEST(ChildControlLaw, MatchingAdvancesRotatesAndWaits) {
  ChildGains g;
  g.gate_radius_m = 0.4;  // head-on: su >= 152 px
  g.mother_centre_behind_ih_m = 0.0;
  const geometry::CameraIntrinsics c = Cam();
  const geometry::EntryTolerances tol{5, 0.02, 203};
  // Centred, aligned, not yet at seu: advance slowly.
  const ChildCommand go = MatchingCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.0, 150));
  EXPECT_GE(go.v_mps, g.matching_min_speed_mps);
  EXPECT_LE(go.v_mps, g.matching_max_speed_mps);
  // Off-centre: rotate only.
  const ChildCommand turn = MatchingCommand(g, c, Mount(), tol, 0.3, At(280, 0.0, 150));
  EXPECT_EQ(turn.v_mps, 0.0);
  EXPECT_GT(turn.omega_radps, 0.0);
  // Past the gate (0.4 m from Ih) with |kh seu / su| outside the tolerance: wait for the mother.
  // |kh seu / su| against half of dk (gains.gate_dk_ratio).
  EXPECT_EQ(MatchingCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.0080, 160)).v_mps, 0.0);  // 0.0102
  EXPECT_GT(MatchingCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.0077, 160)).v_mps, 0.0);  // 0.0098
  // Deeper inside (0.32 m, beyond the 4 cm band), misaligned: reverse out of the gate.
  EXPECT_EQ(MatchingCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.05, 190)).v_mps,
            -g.matching_min_speed_mps);
  // The same limit holds for the approach law.
  EXPECT_EQ(ApproachCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.05, 190)).v_mps,
            -g.matching_min_speed_mps);
  EXPECT_EQ(ApproachCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.016, 160)).v_mps, 0.0);
  // ... but far from seu it still advances.
  EXPECT_GT(MatchingCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.05, 120)).v_mps, 0.0);
  // At seu: stop.
  EXPECT_EQ(MatchingCommand(g, c, Mount(), tol, 0.3, At(319.5, 0.0, 203)).v_mps, 0.0);
}

// Far away the row says little of the range (H_GS 12 cm above the camera is 1.8 deg above
// its horizon at 3.9 m): a camera pitched up 2 deg more than its mount says (the harsh
// profile's mount error) images H_GS below the horizon it assumes, and the row's inversion
// fails. The distance to the mother then comes from su, and the child keeps approaching;
// without su's scale such a failed inversion counts as close, and the gate's limit drove
// the child backwards, away from the mother, into the clutter behind it.
TEST(ChildControlLaw, AFarBenchmarkImagedBelowTheHorizonIsFarBySu) {
  ChildGains g;  // gate 0.62 m, the mother's centre 0.305 m behind Ih
  const geometry::CameraIntrinsics c = Cam();
  const double de_m = 0.3;
  // seu as the calibration measures it for this benchmark: head-on at de.
  const geometry::EntryTolerances tol{
      5, 0.02, geometry::PredictFeatures(c, Mount(), {0.0, de_m, M_PI / 2}, kLength).su_px};
  const geometry::PredictedFeatures seen = geometry::PredictFeatures(
      c, geometry::CameraMount{17 * kDeg, 0.12}, {0.0, 3.9, M_PI / 2}, kLength);
  // Misaligned at the criterion distance's scale (|kh seu / su| > dk / 2): the gate applies.
  const Features f{true, seen.uh_px, seen.vh_px, 0.004, seen.su_px};
  ASSERT_GT(std::fabs(SlopeAtCriterionDistance(f.kh, f.su_px, tol.seu_px)), tol.dk);
  ASSERT_FALSE(geometry::EstimatePose(c, Mount(), f.uh_px, f.vh_px, f.kh).valid);

  ASSERT_EQ(g.su_depth_px_m, 0.0);  // not known: close
  EXPECT_EQ(DistanceToMotherCentreM(g, c, Mount(), f), 0.0);
  EXPECT_EQ(ApproachCommand(g, c, Mount(), tol, de_m, f).v_mps, -g.matching_min_speed_mps);

  g.su_depth_px_m = tol.seu_px * (de_m * std::cos(15 * kDeg) + 0.12 * std::sin(15 * kDeg));
  EXPECT_NEAR(DistanceToMotherCentreM(g, c, Mount(), f), 3.9 + 0.305, 0.1);
  EXPECT_FALSE(AtGate(g, c, Mount(), f));
  EXPECT_EQ(ApproachCommand(g, c, Mount(), tol, de_m, f).v_mps, g.approach_max_speed_mps);
  // Near the mother the row still rules: inside the gate, misaligned, it reverses (the
  // tolerances and the gate of MatchingAdvancesRotatesAndWaits).
  g.gate_radius_m = 0.4;
  g.mother_centre_behind_ih_m = 0.0;
  EXPECT_EQ(ApproachCommand(g, c, Mount(), {5, 0.02, 203}, de_m, At(319.5, 0.05, 190)).v_mps,
            -g.matching_min_speed_mps);
}

TEST(ChildControlLaw, AxisAimTurnsTowardTheEntryAxis) {
  const ChildGains g;
  const geometry::CameraIntrinsics c = Cam();
  // The entry parallel to the heading (alpha = pi/2), the axis 0.3 m to the right: the
  // aim point lies right of Ih, so the child turns right of Ih.
  for (double side : {1.0, -1.0}) {
    const geometry::BenchmarkPose truth{side * 0.3, 1.2, M_PI / 2};
    const Features f = Seen(truth);
    const geometry::PoseEstimate e = geometry::EstimatePose(c, Mount(), f.uh_px, f.vh_px, f.kh);
    const AxisAim a = ComputeAxisAim(g, c, e, f);
    ASSERT_TRUE(a.valid);
    EXPECT_NEAR(a.offset_right_m, -side * 0.3, 1e-9);
    EXPECT_NEAR(a.along_m, -1.2, 1e-9);
    EXPECT_NEAR(a.aim_x_m, side * 0.3, 1e-9);                  // on the axis
    EXPECT_NEAR(a.aim_y_m, 1.2 * g.lookahead_fraction, 1e-9);  // lookahead past the child
    EXPECT_LT(side * a.heading_change_rad, side * a.ih_bearing_rad);
    EXPECT_LT(side * IndependentCommand(g, c, Mount(), {5, 0.02, 203}, 0.3, f, false).omega_radps,
              side * SteerTowardIh(g, c, f.uh_px));
  }
  // On the axis, facing the entry: aim at Ih.
  const Features f = Seen({0.0, 1.0, M_PI / 2});
  const AxisAim a =
      ComputeAxisAim(g, c, geometry::EstimatePose(c, Mount(), f.uh_px, f.vh_px, f.kh), f);
  EXPECT_NEAR(a.heading_change_rad, 0.0, 1e-9);
  EXPECT_NEAR(a.offset_right_m, 0.0, 1e-9);
  // The entry turned away: child at the origin, E straight ahead, V_E pointing to the
  // upper left (alpha = 120 deg), so the axis passes to the child's right and it turns right.
  const Features g120 = Seen({0.0, 1.0, 120 * kDeg});
  const AxisAim a120 = ComputeAxisAim(
      g, c, geometry::EstimatePose(c, Mount(), g120.uh_px, g120.vh_px, g120.kh), g120);
  EXPECT_NEAR(a120.offset_right_m, -0.5, 1e-9);  // left of the axis looking along V_E
  EXPECT_LT(a120.heading_change_rad, 0.0);
}

TEST(ChildControlLaw, AxisAimIsClampedToKeepIhInView) {
  const ChildGains g;
  const geometry::CameraIntrinsics c = Cam();
  int clamped = 0;
  for (double xe : {-1.0, -0.5, -0.2, -0.05, 0.0, 0.05, 0.2, 0.5, 1.0}) {
    for (double ye : {0.35, 0.5, 0.8, 1.5}) {
      for (double alpha_deg : {40.0, 50.0, 70.0, 90.0, 110.0, 130.0, 140.0}) {
        const geometry::BenchmarkPose truth{xe, ye, alpha_deg * kDeg};
        const geometry::PredictedFeatures p = geometry::PredictFeatures(c, Mount(), truth, kLength);
        if (!p.in_view) continue;
        const Features f{true, p.uh_px, p.vh_px, p.kh, p.su_px};
        const AxisAim a =
            ComputeAxisAim(g, c, geometry::EstimatePose(c, Mount(), f.uh_px, f.vh_px, f.kh), f);
        ASSERT_TRUE(a.valid);
        EXPECT_LE(std::fabs(a.heading_change_rad - a.ih_bearing_rad), a.fov_limit_rad + 1e-12);
        if (std::fabs(a.heading_change_rad - a.aim_azimuth_rad) > 1e-12) {
          ++clamped;
          EXPECT_NEAR(std::fabs(a.heading_change_rad - a.ih_bearing_rad), a.fov_limit_rad, 1e-12);
        }
        // After turning by the clamped heading change, the benchmark is still fully in view.
        const geometry::PredictedFeatures after =
            geometry::PredictFeatures(c, Mount(), Turned(truth, a.heading_change_rad), kLength);
        EXPECT_TRUE(after.in_view) << xe << " " << ye << " " << alpha_deg;
      }
    }
  }
  EXPECT_GT(clamped, 10);
  // The limit: atan((W/2 - su/2 - margin) / kx), never negative.
  EXPECT_NEAR(FovLimitRad(g, c, 100), std::atan((319.5 - 50 - g.fov_margin_px) / c.kx_px), 1e-12);
  EXPECT_DOUBLE_EQ(FovLimitRad(g, c, 600), 0.0);
}

TEST(ChildControlLaw, IndependentFallsBackToIhWithoutAPose) {
  const ChildGains g;
  const geometry::CameraIntrinsics c = Cam();
  const Features f = At(250, 0.0, 100);
  Features bad = f;
  bad.vh_px = 479;  // below the horizon: no pose
  ASSERT_FALSE(geometry::EstimatePose(c, Mount(), bad.uh_px, bad.vh_px, bad.kh).valid);
  EXPECT_NEAR(IndependentCommand(g, c, Mount(), {5, 0.02, 203}, 0.3, bad, false).omega_radps,
              SteerTowardIh(g, c, 250), 1e-12);
  // At seu in matching: centre Ih only, no advance.
  const ChildCommand at_seu =
      IndependentCommand(g, c, Mount(), {5, 0.02, 203}, 0.3, At(250, 0.1, 210), true);
  EXPECT_EQ(at_seu.v_mps, 0.0);
  EXPECT_NEAR(at_seu.omega_radps, SteerTowardIh(g, c, 250), 1e-12);
}

TEST(ChildControlLaw, SlopeScaledToTheCriterionDistance) {
  EXPECT_DOUBLE_EQ(SlopeAtCriterionDistance(0.01, 100, 200), 0.02);
  EXPECT_TRUE(AlignedForEntry({5, 0.02, 200}, At(319.5, -0.0099, 100)));
  EXPECT_FALSE(AlignedForEntry({5, 0.02, 200}, At(319.5, -0.0101, 100)));
  EXPECT_TRUE(AlignedForEntry({5, 0.02, 200}, At(319.5, 0.0199, 200)));
}

TEST(ChildControlLaw, UsableFeatures) {
  EXPECT_TRUE(FeaturesUsable(At(1, 2, 3)));
  EXPECT_FALSE(FeaturesUsable(Features{}));
  EXPECT_FALSE(FeaturesUsable(At(NAN, 0, 3)));
  EXPECT_FALSE(FeaturesUsable(At(1, INFINITY, 3)));
  EXPECT_FALSE(FeaturesUsable(At(1, 0, 0)));
}

TEST(ChildControlLaw, AParkTargetInMIsAGoalInKFromWhereUndockingLeftIt) {
  // Backed 0.4 m straight out of a dock at x = -0.46: K's origin at (-0.86, 0), M's axes.
  OdometryPose g = ParkGoalInK({true, -0.86, 1.0, util::kPi / 2.0}, -0.46, 0.0, {-0.4, 0.0, 0.0});
  EXPECT_NEAR(g.x_m, 0.0, 1e-12);
  EXPECT_NEAR(g.y_m, 1.0, 1e-12);
  EXPECT_NEAR(g.yaw_rad, util::kPi / 2.0, 1e-12);
  // Turned a quarter to the left meanwhile: M's +y is K's +x.
  g = ParkGoalInK({true, -0.86, 1.0, util::kPi / 2.0}, -0.46, 0.0, {-0.4, 0.0, util::kPi / 2.0});
  EXPECT_NEAR(g.x_m, 1.0, 1e-12);
  EXPECT_NEAR(g.y_m, 0.0, 1e-12);
  EXPECT_NEAR(g.yaw_rad, 0.0, 1e-12);
}

}  // namespace
}  // namespace mdock::control
