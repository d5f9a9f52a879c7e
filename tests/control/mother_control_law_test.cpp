#include "mdock/control/mother_control_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/camera.hpp"

namespace mdock::control {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The sign of the mother's turn against kh: the mother turning counter-clockwise (omega > 0)
// turns V_E counter-clockwise in {R}, so alpha grows; kh < 0 means alpha < pi/2 (Remark 1),
// so she turns counter-clockwise, and the turn brings alpha to pi/2.
TEST(MotherControlLaw, TurnSignFromKhBringsAlphaToNinetyDegrees) {
  const MotherGains g;
  const geometry::CameraIntrinsics c = geometry::IntrinsicsFromDiagonalFov(640, 480, 61 * kDeg);
  const geometry::CameraMount m{15 * kDeg, 0.12};
  for (double alpha_deg : {60.0, 80.0, 88.0, 92.0, 100.0, 120.0}) {
    geometry::BenchmarkPose pose{0.0, 0.8, alpha_deg * kDeg};
    double err = std::fabs(pose.alpha_rad - M_PI / 2);
    for (int i = 0; i < 200; ++i) {
      const geometry::PredictedFeatures f = geometry::PredictFeatures(c, m, pose, 0.12);
      const double omega = AlignOmega(g, f.kh, f.su_px, 250);
      if (i == 0) {
        EXPECT_EQ(omega > 0.0, alpha_deg < 90.0) << alpha_deg;
      }
      pose.alpha_rad += omega * 0.05;  // V_E turns with the mother
      const double e = std::fabs(pose.alpha_rad - M_PI / 2);
      EXPECT_LE(e, err + 1e-12);  // never away from alignment
      err = e;
    }
    EXPECT_LT(err, 2.0 * kDeg) << alpha_deg;
  }
}

TEST(MotherControlLaw, DeadBandMinimumAndSaturation) {
  const MotherGains g;
  EXPECT_EQ(AlignOmega(g, 0.0, 200, 200), 0.0);
  EXPECT_EQ(AlignOmega(g, 0.5 * g.dead_band, 200, 200), 0.0);
  EXPECT_EQ(AlignOmega(g, -0.5 * g.dead_band, 200, 200), 0.0);
  EXPECT_DOUBLE_EQ(AlignOmega(g, -1.01 * g.dead_band, 200, 200), g.min_omega_radps);
  EXPECT_DOUBLE_EQ(AlignOmega(g, -0.1, 200, 200), g.k_align_radps * 0.1);
  EXPECT_DOUBLE_EQ(AlignOmega(g, 0.1, 200, 200), -g.k_align_radps * 0.1);
  EXPECT_DOUBLE_EQ(AlignOmega(g, -5.0, 200, 200), g.max_omega_radps);
  EXPECT_DOUBLE_EQ(AlignOmega(g, 5.0, 200, 200), -g.max_omega_radps);
  EXPECT_EQ(AlignOmega(g, NAN, 200, 200), 0.0);
  // Slower near alignment.
  EXPECT_LT(std::fabs(AlignOmega(g, 0.03, 200, 200)), std::fabs(AlignOmega(g, 0.1, 200, 200)));
}

TEST(MotherControlLaw, SlopeNormalisedToTheCriterionDistance) {
  const MotherGains g;
  EXPECT_DOUBLE_EQ(NormalisedSlope(g, 0.02, 100, 200), 0.04);  // half the su: twice as far
  EXPECT_DOUBLE_EQ(NormalisedSlope(g, 0.02, 400, 200), 0.01);
  EXPECT_DOUBLE_EQ(NormalisedSlope(g, 0.02, 10, 200), 0.02 * g.max_su_scale);  // capped
  EXPECT_DOUBLE_EQ(NormalisedSlope(g, 0.02, 0, 200), 0.02 * g.max_su_scale);
  // The same entry offset gives about the same normalised slope at any distance.
  const geometry::CameraIntrinsics c = geometry::IntrinsicsFromDiagonalFov(640, 480, 61 * kDeg);
  const geometry::CameraMount m{15 * kDeg, 0.12};
  const auto near = geometry::PredictFeatures(c, m, {0, 0.5, 80 * kDeg}, 0.12);
  const auto far = geometry::PredictFeatures(c, m, {0, 1.2, 80 * kDeg}, 0.12);
  EXPECT_GT(std::fabs(near.kh), 1.8 * std::fabs(far.kh));
  EXPECT_NEAR(
      NormalisedSlope(g, near.kh, near.su_px, 160) / NormalisedSlope(g, far.kh, far.su_px, 160),
      1.0, 0.05);
}

}  // namespace
}  // namespace mdock::control
