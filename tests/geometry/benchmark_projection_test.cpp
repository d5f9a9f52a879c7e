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
    EXPECT_NEAR(
        (x - pose.xe_m) * std::cos(pose.alpha_rad) + (d - pose.ye_m) * std::sin(pose.alpha_rad),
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

// A point in the child's ground frame, x to the right, y forward, z up from the camera's
// height, imaged through the nominal camera (tilted up by theta about X_C, no roll):
// Y_C = (0, sin t, -cos t), Z_C = (0, cos t, sin t).
ImagePointPx ImageOfPoint(const CameraIntrinsics& c, double tilt_rad, double x, double y,
                          double z) {
  const double st = std::sin(tilt_rad), ct = std::cos(tilt_rad);
  return ProjectToImage(c, x, y * st - z * ct, y * ct + z * st);
}

// The image turned by roll_rad about the principal point, from +u towards +v.
ImagePointPx Rolled(const CameraIntrinsics& c, const ImagePointPx& p, double roll_rad) {
  const double du = p.u_px - c.u0_px, dv = p.v_px - c.v0_px;
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  return {c.u0_px + cr * du - sr * dv, c.v0_px + sr * du + cr * dv};
}

double SlopeDvDu(const ImagePointPx& a, const ImagePointPx& b) {
  return (b.v_px - a.v_px) / (b.u_px - a.u_px);
}
double SlopeDuDv(const ImagePointPx& a, const ImagePointPx& b) {
  return (b.u_px - a.u_px) / (b.v_px - a.v_px);
}

TEST(BenchmarkProjection, NominalVerticalSlopeIsTheSlopeOfAnImagedVerticalLine) {
  const CameraIntrinsics c = Table1Camera();
  const double tilt = Table1Mount().tilt_rad;
  int checked = 0;
  for (double x : {-0.4, -0.1, 0.0, 0.05, 0.3}) {
    for (double y : {0.3, 0.8, 2.5}) {
      // A vertical line from 5 cm below the camera to 25 cm above it.
      const ImagePointPx low = ImageOfPoint(c, tilt, x, y, -0.05);
      const ImagePointPx high = ImageOfPoint(c, tilt, x, y, 0.25);
      const double measured = SlopeDuDv(low, high);
      for (const ImagePointPx& p : {low, high}) {
        const double nominal = NominalVerticalSlope(c, tilt, p.u_px, p.v_px);
        EXPECT_NEAR(nominal, measured, 1e-9 * (1.0 + std::fabs(measured)))
            << "x=" << x << " y=" << y;
        if (x == 0.0) EXPECT_EQ(nominal, 0.0);
        // The camera looks up, so verticals converge above the image: they lean out on
        // the right (u grows with v) and the other way on the left.
        if (x > 0.0) EXPECT_GT(nominal, 0.0);
        if (x < 0.0) EXPECT_LT(nominal, 0.0);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 30);
  // Through the vanishing point of verticals, (u0, v0 - ky cot theta).
  const double v_vanishing = c.v0_px - c.ky_px / std::tan(tilt);
  EXPECT_NEAR(NominalVerticalSlope(c, tilt, c.u0_px + 100.0, c.v0_px),
              100.0 / (c.v0_px - v_vanishing), 1e-12);
}

// A roll r of the image about the principal point adds r to atan(kh) and -r to atan(kv);
// RollFromVerticalSlope recovers r from kv at Ih and RollCorrectedSlope takes it off kh.
TEST(BenchmarkProjection, RollFromTheVerticalBorderUndoesAnImageRoll) {
  const CameraIntrinsics c = Table1Camera();
  const CameraMount m{15 * kDeg, 0.12};
  const double tilt = m.tilt_rad;
  int checked = 0;
  for (const BenchmarkPose& pose :
       {BenchmarkPose{0.0, 0.5, M_PI / 2}, BenchmarkPose{0.08, 0.4, 80 * kDeg},
        BenchmarkPose{-0.15, 0.9, 105 * kDeg}, BenchmarkPose{0.3, 1.5, 70 * kDeg}}) {
    const ImagePointPx ih = ProjectPointAlongHgs(c, m, pose, 0.0);
    const ImagePointPx a = ProjectPointAlongHgs(c, m, pose, -0.06);
    const ImagePointPx b = ProjectPointAlongHgs(c, m, pose, 0.06);
    // The checker's vertical border through Ih, 3 cm above and below H_GS.
    const ImagePointPx up =
        ImageOfPoint(c, tilt, pose.xe_m, pose.ye_m, m.benchmark_height_m + 0.03);
    const ImagePointPx down =
        ImageOfPoint(c, tilt, pose.xe_m, pose.ye_m, m.benchmark_height_m - 0.03);
    const double kh = SlopeDvDu(a, b);
    const double kv = SlopeDuDv(down, up);
    EXPECT_NEAR(kh, TheoreticalSlope(c, m, pose), 1e-9);
    // Unrolled, the measured vertical is the nominal one: no roll, kh unchanged.
    EXPECT_NEAR(RollFromVerticalSlope(c, tilt, ih.u_px, ih.v_px, kv), 0.0, 1e-9);
    for (double roll_deg : {-1.0, 0.4, 1.0, 2.5}) {
      const double r = roll_deg * kDeg;
      const ImagePointPx ih_r = Rolled(c, ih, r);
      const double kh_r = SlopeDvDu(Rolled(c, a, r), Rolled(c, b, r));
      const double kv_r = SlopeDuDv(Rolled(c, down, r), Rolled(c, up, r));
      EXPECT_NEAR(std::atan(kh_r) - std::atan(kh), r, 1e-12);
      EXPECT_NEAR(std::atan(kv_r) - std::atan(kv), -r, 1e-12);
      EXPECT_NEAR(RollCorrectedSlope(kh_r, r), kh, 1e-12);
      // The roll moved Ih, so the nominal vertical at the rolled Ih is not quite the one at
      // Ih: atan of it differs by about |Ih - principal point| |r| / (ky cot theta - |dv|).
      const double moved_px = std::hypot(ih.u_px - c.u0_px, ih.v_px - c.v0_px) * std::fabs(r);
      const double tolerance = 1.5 * moved_px / (c.ky_px / std::tan(tilt) - c.height_px) + 1e-12;
      const double estimate = RollFromVerticalSlope(c, tilt, ih_r.u_px, ih_r.v_px, kv_r);
      EXPECT_NEAR(estimate, r, tolerance) << "roll " << roll_deg << " deg";
      EXPECT_NEAR(RollCorrectedSlope(kh_r, estimate), kh, 2.0 * tolerance * (1.0 + kh * kh));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 16);
  // At the principal point the nominal vertical is vertical: the roll is -atan(kv) exactly.
  EXPECT_NEAR(RollFromVerticalSlope(c, tilt, c.u0_px, c.v0_px, std::tan(-0.02)), 0.02, 1e-15);
  EXPECT_NEAR(RollCorrectedSlope(std::tan(std::atan(0.1) + 0.02), 0.02), 0.1, 1e-15);
  EXPECT_EQ(RollCorrectedSlope(0.05, 0.0), 0.05);
}

}  // namespace
}  // namespace mdock::geometry
