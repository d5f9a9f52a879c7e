// The child's camera image, drawn from the true poses every control step so that the real
// detector (mdock::vision::Detector) runs on it in the closed loop.
//
// The scene is a set of planar convex polygons: the floor and walls of the room, the
// mother's body, her station's two walls and platform, the benchmark plate with its
// checker, and the clutter boxes. Each is clipped at a near plane in front of the camera
// (so the camera may stand inside the station or even inside a wall), projected with the
// pinhole model of eq. 4 in pixel-index coordinates, and filled with exact area coverage
// (anti-aliased, sub-pixel accurate edges). Occlusion by painter's order between convex
// objects, decided by separating planes (see camera_renderer.cpp). Then the photometry:
// light gain and colour cast on the part colours, Gaussian blur over the benchmark plate,
// Gaussian noise seeded by the frame (its tile is rescaled once when sigma changes).
// Same inputs give bit-identical images; nothing is allocated per frame after the first.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "mdock/geometry/camera.hpp"
#include "mdock/sim/world.hpp"

namespace mdock::sim {

// How the camera turns the scene's colours into bytes, for one frame.
struct Photometry {
  double gain = 1.0;                                // light gain on every colour
  double cast_r = 1.0, cast_g = 1.0, cast_b = 1.0;  // per-channel colour cast
  double blur_sigma_px = 0.0;                       // Gaussian blur (0: none)
  double noise_sigma = 0.0;  // additive Gaussian noise, 8-bit units (0: none)
};

class CameraRenderer {
 public:
  // moving: boxes that move (the other children of a team), each in its own frame B.
  CameraRenderer(const WorldSpec& world, const geometry::CameraIntrinsics& camera,
                 const std::vector<Box>& moving = {});
  ~CameraRenderer();
  CameraRenderer(CameraRenderer&&) noexcept;
  CameraRenderer& operator=(CameraRenderer&&) noexcept;

  // Draws the view of the camera at X_WC (see camera_pose.hpp) with the mother at X_WM
  // into `bgr`, CV_8UC3 BGR of the intrinsics' size; its buffer is reused when it already
  // has that size and type. The noise is a function of frame_seed alone.
  void Render(const Eigen::Isometry3d& X_WC, const Pose2& X_WM, const Photometry& photometry,
              std::uint64_t frame_seed, cv::Mat& bgr);

  const geometry::CameraIntrinsics& intrinsics() const;

  // Where the moving boxes are (X_WB, in their order) and which are drawn, from the next
  // Render on. None is drawn until this is called.
  void SetMovingPoses(const std::vector<Pose2>& X_WB, const std::vector<bool>& shown);

  // The image rectangle of the benchmark plate in the last Render, before occlusion (empty
  // when it faced away or lay off the image). The blur is applied there (with 3 sigma
  // around it) and nowhere else: elsewhere it would only soften edges the detector ignores.
  cv::Rect last_plate_rect() const;

  struct Impl;  // scene, scratch buffers and the noise tile (camera_renderer.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace mdock::sim
