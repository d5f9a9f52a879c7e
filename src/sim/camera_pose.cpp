#include "mdock/sim/camera_pose.hpp"

#include <cmath>

namespace mdock::sim {

Eigen::Isometry3d ToIsometry3(const Pose2& X_AB) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(X_AB.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(X_AB.x_m, X_AB.y_m, 0.0);
  return X;
}

Eigen::Isometry3d ChildCameraPose(const ChildSpec& child, double tilt_rad, const Pose2& X_WK,
                                  const CameraMountError& error) {
  // Built in K: the heading (+x of K) turned by the yaw error, raised by theta plus the
  // pitch error, then rolled about the optical axis.
  const double yaw = error.yaw_rad;
  const double elevation = tilt_rad + error.pitch_rad;
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0.0);
  const Eigen::Vector3d z_c =
      std::cos(elevation) * heading + std::sin(elevation) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x_c0 = right;
  const Eigen::Vector3d y_c0 = z_c.cross(x_c0);  // down in the image
  const double c = std::cos(error.roll_rad), s = std::sin(error.roll_rad);
  Eigen::Matrix3d R_KC;
  R_KC.col(0) = c * x_c0 + s * y_c0;
  R_KC.col(1) = -s * x_c0 + c * y_c0;
  R_KC.col(2) = z_c;

  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();
  X_KC.linear() = R_KC;
  X_KC.translation() = Eigen::Vector3d(child.camera_forward_m + error.forward_m, error.lateral_m,
                                       child.camera_height_m + error.vertical_m);
  return ToIsometry3(X_WK) * X_KC;
}

geometry::CameraMount NominalMount(const WorldSpec& world, double tilt_rad) {
  geometry::CameraMount mount;
  mount.tilt_rad = tilt_rad;
  mount.benchmark_height_m = robot::BenchmarkHeightAboveCameraM(config::TeamGeometryOf(world));
  return mount;
}

Eigen::Vector3d IhInWorld(const MotherParts& parts, const Pose2& X_WM) {
  return ToIsometry3(X_WM) * Eigen::Vector3d(parts.ih_x_m, parts.ih_y_m, parts.ih_z_m);
}

geometry::BenchmarkPose TrueBenchmarkPose(const WorldSpec& world, const MotherParts& parts,
                                          const Pose2& X_WK, const Pose2& X_WM) {
  const Pose2 X_WR0 = Compose(X_WK, CameraGroundInChild(world.child));  // {R}'s origin, +x heading
  const Point2 e_W = Transform(X_WM, Point2{parts.ih_x_m, parts.ih_y_m});
  const double heading_x = std::cos(X_WR0.yaw_rad), heading_y = std::sin(X_WR0.yaw_rad);
  // X_R = heading turned by -90 degrees.
  const double right_x = heading_y, right_y = -heading_x;
  const double dx = e_W.x_m - X_WR0.x_m, dy = e_W.y_m - X_WR0.y_m;
  geometry::BenchmarkPose pose;
  pose.xe_m = dx * right_x + dy * right_y;
  pose.ye_m = dx * heading_x + dy * heading_y;
  const double entry_x = std::cos(X_WM.yaw_rad), entry_y = std::sin(X_WM.yaw_rad);  // +x of M
  pose.alpha_rad =
      std::atan2(entry_x * heading_x + entry_y * heading_y, entry_x * right_x + entry_y * right_y);
  return pose;
}

bool ProjectWorldPoint(const geometry::CameraIntrinsics& camera, const Eigen::Isometry3d& X_WC,
                       const Eigen::Vector3d& p_W, geometry::ImagePointPx* image) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  if (!(p_C.z() > 0.0)) return false;
  *image = geometry::ProjectToImage(camera, p_C.x(), p_C.y(), p_C.z());
  return true;
}

}  // namespace mdock::sim
