#include "mdock/geometry/benchmark_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::geometry {
namespace {

constexpr double kDeg = M_PI / 180.0;

CameraIntrinsics Table1Camera() { return IntrinsicsFromDiagonalFov(640, 480, 61 * kDeg); }
CameraMount Table1Mount() { return CameraMount{15 * kDeg, 0.23}; }

TEST(BenchmarkProjection, Eq1MatchesRotatingTheCameraUpByTheta) {
  const CameraMount m = Table1Mount();
  // Y_C = (forward sin t, up -cos t), Z_C = (forward cos t, up sin t) in (forward, up).
  for (double d : {0.3, 0.6, 1.5}) {
    const CameraYZ yz = PointOfHgsInCameraYZ(d, m);
    const double h = m.benchmark_height_m, t = m.tilt_rad;
    EXPECT_NEAR(yz.cy, d * std::sin(t) - h * std::cos(t), 1e-12);
    EXPECT_NEAR(yz.cz, d * std::cos(t) + h * std::sin(t), 1e-12);
  }
}

TEST(BenchmarkProjection, Eq2FrontSideOnly) {
  EXPECT_TRUE(BenchmarkFacesCamera({0.0, 1.0, M_PI / 2}));
  EXPECT_FALSE(BenchmarkFacesCamera({0.0, 1.0, -M_PI / 2}));
  EXPECT_TRUE(BenchmarkFacesCamera({0.5, 1.0, 0.3}));
  EXPECT_FALSE(BenchmarkFacesCamera({-2.0, 0.1, 0.3}));
}

TEST(BenchmarkProjection, Eq3PointsOfHgsLieOnTheLineThroughE) {
  const BenchmarkPose pose{0.1, 0.8, 1.2};
  for (double d : {0.7, 0.8, 0.9}) {
    const double x = PointOfHgsCameraX(d, pose);
    // (x - xe, d - ye) is perpendicular to V_E.
    EXPECT_NEAR((x - pose.xe_m) * std::cos(pose.alpha_rad) + (d - pose.ye_m) * std::sin(pose.alpha_rad),
                0.0, 1e-12);
  }
}

// Eq. 6 against the slope through two projected points of H_GS, over many poses.
TEST(BenchmarkProjection, Eq6EqualsTheSlopeOfTwoProjectedPoints) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  int checked = 0;
  for (double ye : {0.4, 0.8, 1.6, 2.6}) {
    for (double xe : {-0.3, 0.0, 0.2}) {
      for (double alpha_deg : {40.0, 70.0, 89.0, 90.0, 91.0, 120.0, 150.0}) {
        const BenchmarkPose pose{xe, ye, alpha_deg * kDeg};
        if (!BenchmarkFacesCamera(pose)) continue;
        const ImagePointPx a = ProjectPointOfHgs(c, m, pose, ye - 0.03);
        const ImagePointPx b = ProjectPointOfHgs(c, m, pose, ye + 0.05);
        if (std::fabs(a.u_px - b.u_px) < 1e-9) continue;
        const double slope = (a.v_px - b.v_px) / (a.u_px - b.u_px);
        EXPECT_NEAR(TheoreticalSlope(c, m, pose), slope, 1e-9 * (1 + std::fabs(slope)))
            << "xe=" << xe << " ye=" << ye << " alpha=" << alpha_deg;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 60);
}

TEST(BenchmarkProjection, Remark1SignOfKhFollowsAlpha) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  EXPECT_NEAR(TheoreticalSlope(c, m, {0.05, 1.0, M_PI / 2}), 0.0, 1e-12);
  for (double xe : {-0.2, 0.0, 0.2}) {
    EXPECT_LT(TheoreticalSlope(c, m, {xe, 1.0, 80 * kDeg}), 0.0);
    EXPECT_GT(TheoreticalSlope(c, m, {xe, 1.0, 100 * kDeg}), 0.0);
  }
}

TEST(BenchmarkProjection, Remark2SlopeGrowsWithOffsetAndShrinksWithDistance) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  const double near_small = std::fabs(TheoreticalSlope(c, m, {0, 0.6, 85 * kDeg}));
  const double near_large = std::fabs(TheoreticalSlope(c, m, {0, 0.6, 70 * kDeg}));
  const double far_large = std::fabs(TheoreticalSlope(c, m, {0, 2.0, 70 * kDeg}));
  EXPECT_GT(near_large, near_small);
  EXPECT_GT(near_large, far_large);
}

TEST(BenchmarkProjection, PredictedFeaturesHeadOn) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  const PredictedFeatures f = PredictFeatures(c, m, {0.0, 1.0, M_PI / 2}, 0.08);
  EXPECT_TRUE(f.in_front);
  EXPECT_TRUE(f.in_view);
  EXPECT_NEAR(f.uh_px, c.u0_px, 1e-9);
  EXPECT_NEAR(f.kh, 0.0, 1e-12);
  // Head-on, both ends are at depth cz of Ih: su = kx L / cz.
  EXPECT_NEAR(f.su_px, c.kx_px * 0.08 / PointOfHgsInCameraYZ(1.0, m).cz, 1e-9);
  // 23 cm up at 1 m is 13 deg, less than the 15 deg tilt: below the optical axis.
  EXPECT_GT(f.vh_px, c.v0_px);
}

TEST(BenchmarkProjection, Table1CriterionDistanceIsOutOfView) {
  // NOTES.md: at de = 22 cm the benchmark is 31 deg above the optical axis.
  const PredictedFeatures f =
      PredictFeatures(Table1Camera(), Table1Mount(), {0.0, 0.22, M_PI / 2}, 0.08);
  EXPECT_TRUE(f.in_front);
  EXPECT_FALSE(f.in_view);
  EXPECT_LT(f.vh_px, 0.0);
}

TEST(BenchmarkProjection, BehindTheCameraIsNotInFront) {
  const PredictedFeatures f =
      PredictFeatures(Table1Camera(), Table1Mount(), {0.0, -1.0, -M_PI / 2}, 0.08);
  EXPECT_FALSE(f.in_front);
}

}  // namespace
}  // namespace mdock::geometry
