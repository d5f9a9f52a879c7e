#include "mdock/geometry/benchmark_projection.hpp"

#include <algorithm>
#include <cmath>

namespace mdock::geometry {

CameraYZ PointOfHgsInCameraYZ(double d_m, const CameraMount& mount) {
  const double t = mount.tilt_rad;
  const double h = mount.benchmark_height_m;
  const double along = d_m + h * std::tan(t);
  return CameraYZ{along * std::sin(t) - h / std::cos(t), along * std::cos(t)};
}

bool BenchmarkFacesCamera(const BenchmarkPose& pose) {
  return pose.xe_m * std::cos(pose.alpha_rad) + pose.ye_m * std::sin(pose.alpha_rad) > 0.0;
}

double PointOfHgsCameraX(double d_m, const BenchmarkPose& pose) {
  return pose.xe_m - (d_m - pose.ye_m) * std::tan(pose.alpha_rad);
}

ImagePointPx ProjectPointOfHgs(const CameraIntrinsics& camera, const CameraMount& mount,
                               const BenchmarkPose& pose, double d_m) {
  const CameraYZ yz = PointOfHgsInCameraYZ(d_m, mount);
  return ProjectToImage(camera, PointOfHgsCameraX(d_m, pose), yz.cy, yz.cz);
}

ImagePointPx ProjectPointAlongHgs(const CameraIntrinsics& camera, const CameraMount& mount,
                                  const BenchmarkPose& pose, double s_m) {
  const double x = pose.xe_m + s_m * std::sin(pose.alpha_rad);
  const double d = pose.ye_m - s_m * std::cos(pose.alpha_rad);
  const CameraYZ yz = PointOfHgsInCameraYZ(d, mount);
  return ProjectToImage(camera, x, yz.cy, yz.cz);
}

double TheoreticalSlope(const CameraIntrinsics& camera, const CameraMount& mount,
                        const BenchmarkPose& pose) {
  const double a = pose.alpha_rad;
  const double t = mount.tilt_rad;
  const double h = mount.benchmark_height_m;
  return -camera.ky_px * h * std::cos(a) /
         (camera.kx_px *
          (pose.xe_m * std::cos(a) + pose.ye_m * std::sin(a) + h * std::tan(t) * std::sin(a)) *
          std::cos(t));
}

PredictedFeatures PredictFeatures(const CameraIntrinsics& camera, const CameraMount& mount,
                                  const BenchmarkPose& pose, double hgs_length_m) {
  PredictedFeatures f;
  // The ends of H_GS lie along (sin alpha, -cos alpha) from E, half the length each way;
  // their forward distances d = ye -+ (L/2) cos alpha.
  const double half_dy = 0.5 * hgs_length_m * std::cos(pose.alpha_rad);
  const double d_a = pose.ye_m + half_dy;
  const double d_b = pose.ye_m - half_dy;
  const double cz_min =
      std::min(PointOfHgsInCameraYZ(d_a, mount).cz, PointOfHgsInCameraYZ(d_b, mount).cz);
  f.in_front = BenchmarkFacesCamera(pose) && cz_min > 0.0;
  if (!f.in_front) return f;
  const ImagePointPx ih = ProjectPointAlongHgs(camera, mount, pose, 0.0);
  const ImagePointPx a = ProjectPointAlongHgs(camera, mount, pose, -0.5 * hgs_length_m);
  const ImagePointPx b = ProjectPointAlongHgs(camera, mount, pose, 0.5 * hgs_length_m);
  f.uh_px = ih.u_px;
  f.vh_px = ih.v_px;
  f.kh = TheoreticalSlope(camera, mount, pose);
  f.su_px = std::fabs(a.u_px - b.u_px);
  auto inside = [&](const ImagePointPx& p) {
    return p.u_px >= -0.5 && p.u_px <= camera.width_px - 0.5 && p.v_px >= -0.5 &&
           p.v_px <= camera.height_px - 0.5;
  };
  f.in_view = inside(ih) && inside(a) && inside(b);
  return f;
}

double NominalVerticalSlope(const CameraIntrinsics& camera, double tilt_rad, double u_px,
                            double v_px) {
  return (u_px - camera.u0_px) / (v_px - camera.v0_px + camera.ky_px / std::tan(tilt_rad));
}

double RollFromVerticalSlope(const CameraIntrinsics& camera, double tilt_rad, double uh_px,
                             double vh_px, double kv) {
  return std::atan(NominalVerticalSlope(camera, tilt_rad, uh_px, vh_px)) - std::atan(kv);
}

double RollCorrectedSlope(double kh, double roll_rad) { return std::tan(std::atan(kh) - roll_rad); }

}  // namespace mdock::geometry
