#include "mdock/geometry/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::geometry {
namespace {

TEST(Camera, DiagonalFovOfTable1GivesA679PixelFocalLength) {
  const CameraIntrinsics c = IntrinsicsFromDiagonalFov(640, 480, 61.0 * M_PI / 180.0);
  EXPECT_NEAR(c.kx_px, 400.0 / std::tan(30.5 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(c.kx_px, 679.06, 0.01);
  EXPECT_DOUBLE_EQ(c.kx_px, c.ky_px);
  EXPECT_DOUBLE_EQ(c.u0_px, 319.5);
  EXPECT_DOUBLE_EQ(c.v0_px, 239.5);
}

TEST(Camera, ImageCornerLiesAtHalfTheDiagonalFov) {
  const double fov = 61.0 * M_PI / 180.0;
  const CameraIntrinsics c = IntrinsicsFromDiagonalFov(640, 480, fov);
  // A ray at half the diagonal FOV towards the corner hits (u0 + 320, v0 + 240).
  const double t = std::tan(fov / 2);
  const ImagePointPx p = ProjectToImage(c, t * 0.8, t * 0.6, 1.0);
  EXPECT_NEAR(p.u_px - c.u0_px, 320.0, 1e-9);
  EXPECT_NEAR(p.v_px - c.v0_px, 240.0, 1e-9);
}

TEST(Camera, ProjectionScalesWithDepth) {
  const CameraIntrinsics c = IntrinsicsFromDiagonalFov(640, 480, 1.0);
  const ImagePointPx a = ProjectToImage(c, 0.1, -0.2, 1.0);
  const ImagePointPx b = ProjectToImage(c, 0.2, -0.4, 2.0);
  EXPECT_DOUBLE_EQ(a.u_px, b.u_px);
  EXPECT_DOUBLE_EQ(a.v_px, b.v_px);
  EXPECT_LT(a.v_px, c.v0_px);  // negative cy is above the centre
}

}  // namespace
}  // namespace mdock::geometry
