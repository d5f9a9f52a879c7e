// The renderer's 3D camera against the paper's equations: projecting Ih and the ends of
// H_GS through ChildCameraPose must give what geometry::PredictFeatures gives for
// TrueBenchmarkPose and NominalMount.
#include "mdock/sim/camera_pose.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mdock::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTilt = 15.0 * kPi / 180.0;

// The child placed so that its camera's ground point is at `ground_W` with heading `yaw`.
Pose2 ChildWithCameraAt(const WorldSpec& world, Point2 ground_W, double yaw_rad) {
  return {ground_W.x_m - world.child.camera_forward_m * std::cos(yaw_rad),
          ground_W.y_m - world.child.camera_forward_m * std::sin(yaw_rad), yaw_rad};
}

TEST(CameraPose, NominalCameraAxes) {
  const WorldSpec world;
  const Pose2 X_WK{1.0, 2.0, 0.3};
  const Eigen::Isometry3d X_WC = ChildCameraPose(world.child, kTilt, X_WK);
  const Eigen::Vector3d heading(std::cos(0.3), std::sin(0.3), 0.0);
  const Eigen::Vector3d right(std::sin(0.3), -std::cos(0.3), 0.0);
  EXPECT_NEAR((X_WC.translation() - (Eigen::Vector3d(1.0, 2.0, world.child.camera_height_m) +
                                     world.child.camera_forward_m * heading))
                  .norm(),
              0.0, 1e-12);
  const Eigen::Vector3d z_c = X_WC.linear().col(2);
  EXPECT_NEAR(z_c.dot(heading), std::cos(kTilt), 1e-12);
  EXPECT_NEAR(z_c.z(), std::sin(kTilt), 1e-12);
  EXPECT_NEAR((X_WC.linear().col(0) - right).norm(), 0.0, 1e-12);
  EXPECT_LT(X_WC.linear().col(1).z(), 0.0);  // Y_C points down-ish
  EXPECT_NEAR(X_WC.linear().determinant(), 1.0, 1e-12);
}

TEST(CameraPose, MountErrorMovesAndTurnsTheCamera) {
  const WorldSpec world;
  CameraMountError e;
  e.yaw_rad = 0.02, e.pitch_rad = -0.01, e.roll_rad = 0.03;
  e.lateral_m = 0.003, e.forward_m = -0.002, e.vertical_m = 0.001;
  const Eigen::Isometry3d nominal = ChildCameraPose(world.child, kTilt, {});
  const Eigen::Isometry3d real = ChildCameraPose(world.child, kTilt, {}, e);
  const Eigen::Vector3d d = real.translation() - nominal.translation();
  EXPECT_NEAR(d.x(), -0.002, 1e-12);
  EXPECT_NEAR(d.y(), 0.003, 1e-12);
  EXPECT_NEAR(d.z(), 0.001, 1e-12);
  const Eigen::Vector3d z_c = real.linear().col(2);
  EXPECT_NEAR(std::asin(z_c.z()), kTilt - 0.01, 1e-12);
  EXPECT_NEAR(std::atan2(z_c.y(), z_c.x()), 0.02, 1e-12);
  EXPECT_NEAR(real.linear().determinant(), 1.0, 1e-12);
}

TEST(CameraPose, HeadOnOnTheEntryAxis) {
  const WorldSpec world;
  const MotherParts parts = BuildMotherParts(world);
  for (double mother_yaw : {0.0, 1.0, -2.5}) {
    const Pose2 X_WM{0.0, 0.0, mother_yaw};
    for (double distance : {0.3, 1.0, 2.5}) {
      // Camera ground point `distance` in front of Ih on the entry axis (-x of M), facing +x of M.
      const Point2 g = Transform(X_WM, Point2{parts.ih_x_m - distance, parts.ih_y_m});
      const Pose2 X_WK = ChildWithCameraAt(world, g, mother_yaw);
      const geometry::BenchmarkPose pose = TrueBenchmarkPose(world, parts, X_WK, X_WM);
      EXPECT_NEAR(pose.alpha_rad, kPi / 2, 1e-12);
      EXPECT_NEAR(pose.xe_m, 0.0, 1e-12);
      EXPECT_NEAR(pose.ye_m, distance, 1e-12);
    }
  }
  const geometry::CameraMount mount = NominalMount(world, kTilt);
  EXPECT_NEAR(mount.benchmark_height_m, 0.12, 1e-12);
  EXPECT_EQ(mount.tilt_rad, kTilt);
}

// For off-axis and turned children: the 3D projection agrees with eqs. 1-4 and 6, and the
// signs are eq. 6's (kh < 0 for alpha < pi/2).
TEST(CameraPose, ProjectionAgreesWithThePaper) {
  const WorldSpec world;
  const MotherParts parts = BuildMotherParts(world);
  const auto camera = geometry::IntrinsicsFromDiagonalFov(640, 480, 61.0 * kPi / 180.0);
  const geometry::CameraMount mount = NominalMount(world, kTilt);
  const double half = world.benchmark.width_m / 2.0;
  int checked = 0, negative = 0, positive = 0;
  for (double mother_yaw : {0.0, 0.7, -2.0}) {
    const Pose2 X_WM{0.0, 0.0, mother_yaw};
    const Eigen::Isometry3d X_WM3 = ToIsometry3(X_WM);
    for (double distance : {0.4, 1.2, 2.6}) {
      for (double bearing_deg : {-50.0, -20.0, 0.0, 25.0, 55.0}) {
        for (double yaw_offset_deg : {-12.0, 0.0, 9.0}) {
          // Camera at `bearing` from the entry axis, turned from Ih by `yaw_offset`.
          const double b = bearing_deg * kPi / 180.0;
          const Point2 g = Transform(X_WM, Point2{parts.ih_x_m - distance * std::cos(b),
                                                  parts.ih_y_m + distance * std::sin(b)});
          const Eigen::Vector3d ih = IhInWorld(parts, X_WM);
          const double to_ih = std::atan2(ih.y() - g.y_m, ih.x() - g.x_m);
          const Pose2 X_WK = ChildWithCameraAt(world, g, to_ih + yaw_offset_deg * kPi / 180.0);
          const geometry::BenchmarkPose pose = TrueBenchmarkPose(world, parts, X_WK, X_WM);
          const geometry::PredictedFeatures f =
              geometry::PredictFeatures(camera, mount, pose, world.benchmark.width_m);
          ASSERT_TRUE(f.in_front);
          const Eigen::Isometry3d X_WC = ChildCameraPose(world.child, kTilt, X_WK);
          geometry::ImagePointPx p_ih, p_a, p_b;
          // H_GS's ends: the viewer's left end is +y of M.
          ASSERT_TRUE(ProjectWorldPoint(camera, X_WC, ih, &p_ih));
          ASSERT_TRUE(ProjectWorldPoint(
              camera, X_WC, X_WM3 * Eigen::Vector3d(parts.ih_x_m, half, parts.ih_z_m), &p_a));
          ASSERT_TRUE(ProjectWorldPoint(
              camera, X_WC, X_WM3 * Eigen::Vector3d(parts.ih_x_m, -half, parts.ih_z_m), &p_b));
          EXPECT_NEAR(p_ih.u_px, f.uh_px, 1e-9);
          EXPECT_NEAR(p_ih.v_px, f.vh_px, 1e-9);
          const double slope = (p_b.v_px - p_a.v_px) / (p_b.u_px - p_a.u_px);
          EXPECT_NEAR(slope, f.kh, 1e-9);
          EXPECT_NEAR(std::fabs(p_b.u_px - p_a.u_px), f.su_px, 1e-9);
          EXPECT_LT(p_a.u_px, p_b.u_px);  // the +y end is on the image's left
          // Eq. 6's sign: kh < 0 exactly when alpha < pi/2.
          if (pose.alpha_rad < kPi / 2 - 1e-6) {
            EXPECT_LT(f.kh, 0.0);
            ++negative;
          }
          if (pose.alpha_rad > kPi / 2 + 1e-6) {
            EXPECT_GT(f.kh, 0.0);
            ++positive;
          }
          // A heading offset to the left (positive) puts Ih right of centre.
          if (yaw_offset_deg > 0) {
            EXPECT_GT(f.uh_px, camera.u0_px);
          } else if (yaw_offset_deg < 0) {
            EXPECT_LT(f.uh_px, camera.u0_px);
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 3 * 3 * 5 * 3);
  EXPECT_GT(negative, 20);
  EXPECT_GT(positive, 20);
}

// alpha by hand: a child facing Ih from the +y side of the entry axis (M at the origin,
// unturned) sees the entry direction turned towards its left, alpha = pi/2 + bearing.
TEST(CameraPose, AlphaByHand) {
  const WorldSpec world;
  const MotherParts parts = BuildMotherParts(world);
  const Pose2 X_WM{0.0, 0.0, 0.0};
  // Camera ground point 1 m from Ih at 30 deg towards +y of M, looking at Ih.
  const double b = 30.0 * kPi / 180.0;
  const Point2 g{parts.ih_x_m - std::cos(b), std::sin(b)};
  const Pose2 X_WK = ChildWithCameraAt(world, g, -b);
  const geometry::BenchmarkPose pose = TrueBenchmarkPose(world, parts, X_WK, X_WM);
  // Heading (cos b, -sin b), right (-sin b, -cos b); V_E = (1, 0): cos alpha = -sin b,
  // sin alpha = cos b, so alpha = pi/2 + b.
  EXPECT_NEAR(pose.alpha_rad, kPi / 2 + b, 1e-12);
  EXPECT_NEAR(pose.xe_m, 0.0, 1e-12);
  EXPECT_NEAR(pose.ye_m, 1.0, 1e-12);
}

}  // namespace
}  // namespace mdock::sim
