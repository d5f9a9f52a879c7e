#include "mdock/geometry/pose_from_features.hpp"

#include <cmath>
#include <limits>

#include "mdock/util/angles.hpp"

namespace mdock::geometry {

double HorizonRowPx(const CameraIntrinsics& camera, const CameraMount& mount) {
  return camera.v0_px + camera.ky_px * std::tan(mount.tilt_rad);
}

double ForwardDistanceFromRow(const CameraIntrinsics& camera, const CameraMount& mount,
                              double vh_px) {
  const double t = mount.tilt_rad;
  const double h = mount.benchmark_height_m;
  const double r = (vh_px - camera.v0_px) / camera.ky_px;  // cy / cz of eq. 4
  const double below_horizon = std::tan(t) - r;            // = h / ((d + h tan t) cos^2 t)
  if (!(below_horizon > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double c = std::cos(t);
  return h / (below_horizon * c * c) - h * std::tan(t);
}

double LateralFromColumn(const CameraIntrinsics& camera, const CameraMount& mount, double uh_px,
                         double ye_m) {
  const double t = mount.tilt_rad;
  const double cz = (ye_m + mount.benchmark_height_m * std::tan(t)) * std::cos(t);  // eq. 1
  return (uh_px - camera.u0_px) * cz / camera.kx_px;                                // eq. 4
}

double EntryAngleFromSlope(const CameraIntrinsics& camera, const CameraMount& mount, double kh,
                           double xe_m, double ye_m) {
  const double t = mount.tilt_rad;
  const double h = mount.benchmark_height_m;
  const double kx_cos_t = camera.kx_px * std::cos(t);
  double a = camera.ky_px * h + kh * kx_cos_t * xe_m;
  double b = -kh * kx_cos_t * (ye_m + h * std::tan(t));
  if (a < 0.0) {  // alpha in (0, pi): sin(alpha) > 0
    a = -a;
    b = -b;
  }
  if (!(a > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(a, b);
}

PoseEstimate EstimatePose(const CameraIntrinsics& camera, const CameraMount& mount, double uh_px,
                          double vh_px, double kh) {
  PoseEstimate p;
  if (!std::isfinite(uh_px) || !std::isfinite(vh_px) || !std::isfinite(kh)) return p;
  p.ye_m = ForwardDistanceFromRow(camera, mount, vh_px);
  if (!(p.ye_m > 0.0) || !std::isfinite(p.ye_m)) return p;
  p.xe_m = LateralFromColumn(camera, mount, uh_px, p.ye_m);
  p.alpha_rad = EntryAngleFromSlope(camera, mount, kh, p.xe_m, p.ye_m);
  // xe overflows for a degenerate camera (kx near 0), and atan2 rounds to 0 or pi for an
  // edge-on slope: neither is a pose to steer by.
  p.valid = std::isfinite(p.xe_m) && p.alpha_rad > 0.0 && p.alpha_rad < util::kPi &&
            BenchmarkFacesCamera(p.pose());
  return p;
}

double BearingOfIhRad(const CameraIntrinsics& camera, double uh_px) {
  return std::atan((camera.u0_px - uh_px) / camera.kx_px);
}

}  // namespace mdock::geometry
