// The paper's model inverted: the relative pose E(xe, ye), alpha of the benchmark in the
// child's ground frame {R} from the image features (uh, vh, kh) of one frame.
//
// At Ih the forward distance d of eq. 1 is ye and eq. 3 gives cx = xe, so
//   vh (eqs. 1, 4)  ->  ye = h / ((tan t - r) cos^2 t) - h tan t,  r = (vh - v0) / ky
//   uh (eqs. 3, 4)  ->  xe = (uh - u0) cz / kx,                    cz = (ye + h tan t) cos t
//   kh (eq. 6)      ->  cos(a) A = sin(a) B,  A = ky h + kh kx cos(t) xe,
//                                             B = -kh kx cos(t) (ye + h tan t),
// so (cos a, sin a) is parallel to (B, A), taken with sin a > 0 since alpha is in (0, pi).
#pragma once

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/camera.hpp"

namespace mdock::geometry {

struct PoseEstimate {
  bool valid = false;  // false when the inversion is ill-posed (see EstimatePose)
  double xe_m = 0.0;
  double ye_m = 0.0;
  double alpha_rad = 0.0;
  BenchmarkPose pose() const { return BenchmarkPose{xe_m, ye_m, alpha_rad}; }
};

// Eq. 1/4: the image row of the horizon, where points at height h and infinite distance
// appear; Ih is imaged above it (smaller v) at any finite distance.
double HorizonRowPx(const CameraIntrinsics& camera, const CameraMount& mount);

// Eqs. 1, 4 inverted at Ih: the forward distance ye of Ih from its image row vh. Returns
// a non-positive or non-finite value when vh is at or below the horizon.
double ForwardDistanceFromRow(const CameraIntrinsics& camera, const CameraMount& mount,
                              double vh_px);

// Eqs. 3, 4 at Ih (cx = xe): the lateral position xe of Ih from its column uh.
double LateralFromColumn(const CameraIntrinsics& camera, const CameraMount& mount, double uh_px,
                         double ye_m);

// Eq. 6 solved for alpha: atan2(A, B) with (A, B) as above, sign-normalised so A > 0.
// Returns NaN when A = B = 0 or A = 0 (H_GS seen edge-on, alpha would be 0 or pi).
double EntryAngleFromSlope(const CameraIntrinsics& camera, const CameraMount& mount, double kh,
                           double xe_m, double ye_m);

// All three. valid is false when vh is at or below the horizon, ye is not positive, the
// slope gives no alpha in (0, pi), or the result violates eq. 2 (the benchmark seen from
// behind), or any input or xe is not finite; when valid, xe, ye and alpha are finite.
PoseEstimate EstimatePose(const CameraIntrinsics& camera, const CameraMount& mount, double uh_px,
                          double vh_px, double kh);

// The camera bearing of Ih, atan((u0 - uh) / kx): positive when Ih is left of the optical
// axis (the child turns left, omega > 0, to face it).
double BearingOfIhRad(const CameraIntrinsics& camera, double uh_px);

}  // namespace mdock::geometry
