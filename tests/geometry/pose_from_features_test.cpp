#include "mdock/geometry/pose_from_features.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::geometry {
namespace {

constexpr double kDeg = M_PI / 180.0;

CameraIntrinsics Table1Camera() { return IntrinsicsFromDiagonalFov(640, 480, 61 * kDeg); }
CameraMount Table1Mount() { return CameraMount{15 * kDeg, 0.23}; }

// PredictFeatures (eqs. 1-6) then EstimatePose recovers the pose, over many poses and two
// mounts, whether or not the benchmark lies inside the image.
TEST(PoseFromFeatures, RoundTripThroughPredictFeatures) {
  const CameraIntrinsics c = Table1Camera();
  int checked = 0;
  for (const CameraMount m : {Table1Mount(), CameraMount{25 * kDeg, 0.12}}) {
    for (double ye : {0.2, 0.35, 0.6, 1.0, 1.8, 3.0}) {
      for (double xe : {-0.8, -0.3, -0.05, 0.0, 0.1, 0.4, 0.9}) {
        for (double alpha_deg : {20.0, 45.0, 70.0, 85.0, 89.5, 90.0, 91.0, 110.0, 135.0, 160.0}) {
          const BenchmarkPose truth{xe, ye, alpha_deg * kDeg};
          const PredictedFeatures f = PredictFeatures(c, m, truth, 0.12);
          if (!f.in_front) continue;
          const PoseEstimate e = EstimatePose(c, m, f.uh_px, f.vh_px, f.kh);
          ASSERT_TRUE(e.valid) << "xe=" << xe << " ye=" << ye << " alpha=" << alpha_deg;
          EXPECT_NEAR(e.xe_m, xe, 1e-9);
          EXPECT_NEAR(e.ye_m, ye, 1e-9);
          EXPECT_NEAR(e.alpha_rad, truth.alpha_rad, 1e-9);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 700);
}

TEST(PoseFromFeatures, Eq1InvertedByRow) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  for (double d : {0.25, 0.5, 2.0, 10.0}) {
    const ImagePointPx p = ProjectPointOfHgs(c, m, {0.0, d, M_PI / 2}, d);
    EXPECT_NEAR(ForwardDistanceFromRow(c, m, p.v_px), d, 1e-9 * d);
  }
}

TEST(PoseFromFeatures, RowAtOrBelowTheHorizonIsInvalid) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  const double horizon = HorizonRowPx(c, m);
  EXPECT_NEAR(horizon, c.v0_px + c.ky_px * std::tan(m.tilt_rad), 1e-12);
  EXPECT_FALSE(std::isfinite(ForwardDistanceFromRow(c, m, horizon)));
  EXPECT_FALSE(EstimatePose(c, m, 320, horizon, 0.0).valid);
  EXPECT_FALSE(EstimatePose(c, m, 320, horizon + 10, 0.0).valid);
  EXPECT_TRUE(EstimatePose(c, m, 320, horizon - 10, 0.0).valid);
  // Far away, Ih approaches the horizon from above.
  EXPECT_GT(ForwardDistanceFromRow(c, m, horizon - 0.5), 50.0);
}

TEST(PoseFromFeatures, NonFiniteInputsAreInvalid) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  EXPECT_FALSE(EstimatePose(c, m, NAN, 100, 0.0).valid);
  EXPECT_FALSE(EstimatePose(c, m, 320, INFINITY, 0.0).valid);
  EXPECT_FALSE(EstimatePose(c, m, 320, 100, NAN).valid);
}

TEST(PoseFromFeatures, HeadOnIsNinetyDegreesAndSignFollowsRemark1) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  EXPECT_NEAR(EntryAngleFromSlope(c, m, 0.0, 0.1, 1.0), M_PI / 2, 1e-12);
  EXPECT_LT(EntryAngleFromSlope(c, m, -0.05, 0.0, 1.0), M_PI / 2);  // kh < 0 <=> alpha < pi/2
  EXPECT_GT(EntryAngleFromSlope(c, m, 0.05, 0.0, 1.0), M_PI / 2);
}

TEST(PoseFromFeatures, EdgeOnSlopeHasNoAngle) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m = Table1Mount();
  // A = ky h + kh kx cos(t) xe = 0.
  const double xe = 0.5;
  const double kh = -c.ky_px * m.benchmark_height_m / (c.kx_px * std::cos(m.tilt_rad) * xe);
  EXPECT_TRUE(std::isnan(EntryAngleFromSlope(c, m, kh, xe, 1.0)));
}

TEST(PoseFromFeatures, BearingIsPositiveToTheLeft) {
  const CameraIntrinsics c = Table1Camera();
  EXPECT_DOUBLE_EQ(BearingOfIhRad(c, c.u0_px), 0.0);
  EXPECT_GT(BearingOfIhRad(c, 100.0), 0.0);
  EXPECT_LT(BearingOfIhRad(c, 500.0), 0.0);
  EXPECT_NEAR(BearingOfIhRad(c, c.u0_px - c.kx_px), M_PI / 4, 1e-12);
  // A point to the left in {R} (xe < 0) is imaged left of the centre: positive bearing.
  const PredictedFeatures f = PredictFeatures(c, Table1Mount(), {-0.2, 1.0, M_PI / 2}, 0.1);
  EXPECT_GT(BearingOfIhRad(c, f.uh_px), 0.0);
}

}  // namespace
}  // namespace mdock::geometry
