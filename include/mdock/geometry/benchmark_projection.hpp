// Where H_GS appears in the child's image for a given relative pose (eqs. 1-3, 6).
//
// Frames (section 2): {R} is the child's ground frame, origin at the camera's ground
// projection, Y_R along the heading, X_R to the right. {C} is the camera frame, Z_C the
// optical axis tilted up by theta, X_C = X_R, Y_C pointing down in the image. E(xe, ye)
// is the ground projection of Ih in {R}; V_E = (cos alpha, sin alpha) is the entry
// direction (normal of H_GS); alpha = pi/2 when the entry faces the child head-on.
#pragma once

#include "mdock/geometry/camera.hpp"

namespace mdock::geometry {

struct CameraMount {
  double tilt_rad = 0.0;            // theta, in (0, pi/2)
  double benchmark_height_m = 0.0;  // h, height of H_GS above the camera, > 0
};

struct BenchmarkPose {
  double xe_m = 0.0;  // E in {R}
  double ye_m = 0.0;
  double alpha_rad = 0.0;  // entry angle, in (0, pi)
};

struct CameraYZ {
  double cy = 0.0;
  double cz = 0.0;
};

// Eq. 1: a point of H_GS at forward distance d from the camera, in the Y_C Z_C plane.
CameraYZ PointOfHgsInCameraYZ(double d_m, const CameraMount& mount);

// Eq. 2: H_GS is seen from its front side, O_R E . V_E > 0.
bool BenchmarkFacesCamera(const BenchmarkPose& pose);

// Eq. 3: cx of the point of H_GS at forward distance d.
double PointOfHgsCameraX(double d_m, const BenchmarkPose& pose);

// Eqs. 1, 3, 4: the image of the point of H_GS at forward distance d.
ImagePointPx ProjectPointOfHgs(const CameraIntrinsics& camera, const CameraMount& mount,
                               const BenchmarkPose& pose, double d_m);

// The image of the point of H_GS at signed offset s along it from Ih, towards
// (sin alpha, -cos alpha); unlike eq. 3 this also holds when H_GS is parallel to X_R.
ImagePointPx ProjectPointAlongHgs(const CameraIntrinsics& camera, const CameraMount& mount,
                                  const BenchmarkPose& pose, double s_m);

// Eq. 6: the theoretical imaged slope of H_GS.
double TheoreticalSlope(const CameraIntrinsics& camera, const CameraMount& mount,
                        const BenchmarkPose& pose);

// The imaged slope du/dv of a vertical world line through image point (u, v), for the
// nominal camera (tilted up by theta about X_C, no roll): the line passes through the
// vanishing point of verticals, (u0, v0 - ky cot theta), so du/dv = (u - u0) /
// (v - v0 + ky cot theta). Zero on the centre column.
double NominalVerticalSlope(const CameraIntrinsics& camera, double tilt_rad, double u_px,
                            double v_px);

// The camera's roll from the imaged vertical border of the checker at Ih: the angle from
// the measured slope kv (du/dv) to the nominal one there; positive turns the image from
// X toward Y (it adds to atan(kh)).
double RollFromVerticalSlope(const CameraIntrinsics& camera, double tilt_rad, double uh_px,
                             double vh_px, double kv);

// kh with the camera's roll removed: tan(atan(kh) - roll).
double RollCorrectedSlope(double kh, double roll_rad);

struct PredictedFeatures {
  bool in_front = false;  // eq. 2 holds and both ends of H_GS lie in front of the camera
  bool in_view = false;   // ... and Ih and both ends project inside the image
  double uh_px = 0.0;     // image of Ih
  double vh_px = 0.0;
  double kh = 0.0;     // eq. 6
  double su_px = 0.0;  // |uA - uB| for the ends A, B of H_GS
};

// The features (uh, kh, su) a perfect detector would measure for this pose, with H_GS
// of the given length (the benchmark's width).
PredictedFeatures PredictFeatures(const CameraIntrinsics& camera, const CameraMount& mount,
                                  const BenchmarkPose& pose, double hgs_length_m);

}  // namespace mdock::geometry
