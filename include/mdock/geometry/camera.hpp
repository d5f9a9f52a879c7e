// The child's camera: pinhole intrinsics (eq. 4) and how they follow from the field of view.
#pragma once

namespace mdock::geometry {

struct CameraIntrinsics {
  double kx_px = 0.0;  // scale factors of the u and v axes (focal length in pixels)
  double ky_px = 0.0;
  double u0_px = 0.0;  // principal point
  double v0_px = 0.0;
  int width_px = 0;   // W
  int height_px = 0;  // H
};

// Fig. 8: the field of view theta_f spans the image diagonal, so the focal length is
// (sqrt(W^2 + H^2) / 2) / tan(theta_f / 2); square pixels, principal point at the
// centre in pixel-index coordinates ((W - 1) / 2, (H - 1) / 2).
CameraIntrinsics IntrinsicsFromDiagonalFov(int width_px, int height_px, double fov_diagonal_rad);

struct ImagePointPx {
  double u_px = 0.0;
  double v_px = 0.0;
};

// Eq. 4: (u, v) = (kx cx / cz + u0, ky cy / cz + v0) for a point (cx, cy, cz) in {C}.
ImagePointPx ProjectToImage(const CameraIntrinsics& camera, double cx, double cy, double cz);

}  // namespace mdock::geometry
