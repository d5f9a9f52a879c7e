#include "mdock/geometry/camera.hpp"

#include <cmath>

namespace mdock::geometry {

CameraIntrinsics IntrinsicsFromDiagonalFov(int width_px, int height_px, double fov_diagonal_rad) {
  CameraIntrinsics c;
  const double half_diagonal_px = 0.5 * std::hypot(width_px, height_px);
  c.kx_px = c.ky_px = half_diagonal_px / std::tan(0.5 * fov_diagonal_rad);
  // In double: W - 1 in int overflows for W = INT_MIN.
  c.u0_px = 0.5 * (static_cast<double>(width_px) - 1.0);
  c.v0_px = 0.5 * (static_cast<double>(height_px) - 1.0);
  c.width_px = width_px;
  c.height_px = height_px;
  return c;
}

ImagePointPx ProjectToImage(const CameraIntrinsics& camera, double cx, double cy, double cz) {
  return ImagePointPx{camera.kx_px * cx / cz + camera.u0_px, camera.ky_px * cy / cz + camera.v0_px};
}

}  // namespace mdock::geometry
