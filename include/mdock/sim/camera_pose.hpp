// Where the child's camera is, and the paper's benchmark pose (E, alpha) it should see.
//
// The renderer draws through the full 3D camera pose X_WC (with the mounting errors of
// CameraMountError); the paper's equations (geometry/benchmark_projection.hpp) work with
// the nominal camera of section 2. The two meet here: projecting a point of the world
// through ChildCameraPose (no error) with geometry::ProjectToImage gives exactly what
// geometry::PredictFeatures gives for TrueBenchmarkPose and NominalMount.
#pragma once

#include <Eigen/Geometry>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/sim/world.hpp"

namespace mdock::sim {

// How the real mounting of the camera deviates from the nominal one, in the child's frame.
struct CameraMountError {
  double yaw_rad = 0.0;     // optical axis turned to the left (counter-clockwise seen from above)
  double pitch_rad = 0.0;   // optical axis tilted further up (adds to theta)
  double roll_rad = 0.0;    // about the optical axis, right-handed (X_C turns towards Y_C)
  double lateral_m = 0.0;   // along +y of K (to the child's left)
  double forward_m = 0.0;   // along +x of K (the heading)
  double vertical_m = 0.0;  // up
};

// A planar pose as a 3D isometry: a turn about z and a translation in the floor plane.
Eigen::Isometry3d ToIsometry3(const Pose2& X_AB);

// X_WC, the camera {C} in the world, for the child at X_WK: nominally camera_forward_m
// ahead of the child's centre and camera_height_m above the floor, Z_C along the heading
// tilted up by tilt_rad, X_C to the child's right, Y_C down in the image.
Eigen::Isometry3d ChildCameraPose(const ChildSpec& child, double tilt_rad, const Pose2& X_WK,
                                  const CameraMountError& error = {});

// The paper's h and theta for the nominal camera: h = H_GS height - camera height.
geometry::CameraMount NominalMount(const WorldSpec& world, double tilt_rad);

// The paper's E(xe, ye) and alpha for the nominal camera of the child at X_WK and the
// mother at X_WM: {R} has its origin at the camera's ground point, Y_R the heading, X_R to
// the right; E is the ground point of Ih in {R}; alpha is the angle from X_R towards Y_R
// of the entry direction V_E = +x of M (pi/2 when the child faces the entrance head-on),
// wrapped into (-pi, pi].
geometry::BenchmarkPose TrueBenchmarkPose(const WorldSpec& world, const MotherParts& parts,
                                          const Pose2& X_WK, const Pose2& X_WM);

// Ih, the centre of H_GS, in W.
Eigen::Vector3d IhInWorld(const MotherParts& parts, const Pose2& X_WM);

// Eq. 4 for a point in W seen by the camera at X_WC; false when it is not in front of the
// camera (z_C <= 0), and then `image` is left unchanged.
bool ProjectWorldPoint(const geometry::CameraIntrinsics& camera, const Eigen::Isometry3d& X_WC,
                       const Eigen::Vector3d& p_W, geometry::ImagePointPx* image);

}  // namespace mdock::sim
