#include "mdock/sim/run_video.hpp"

#include <cmath>
#include <cstdio>

namespace mdock::sim {

RunVideo::RunVideo(const WorldConfig& config)
    : config_(config), parts_(BuildMotherParts(config.world)) {
  const geometry::CameraIntrinsics intrinsics = config.system.intrinsics();
  style_.camera_half_fov_rad = std::atan((intrinsics.width_px - 1) / 2.0 / intrinsics.kx_px);
}

bool RunVideo::Open(const std::string& path) {
  const geometry::CameraIntrinsics intrinsics = config_.system.intrinsics();
  const cv::Size camera_px(intrinsics.width_px, intrinsics.height_px);
  const cv::Size frame_px = SideBySideFrameSize(camera_px, {style_.width_px, style_.height_px});
  return video_.Open(path, config_.simulation.camera_rate_hz, frame_px);
}

void RunVideo::Observe(const FrameView& f) {
  trail_.push_back({f.X_WK.x_m, f.X_WK.y_m});
  char caption[160];
  std::snprintf(caption, sizeof caption, "t %.1f s | child %s | mother %s | %s", f.t_s,
                control::ToString(f.child), control::ToString(f.mother),
                f.found ? "seen" : "not seen");
  style_.caption = caption;
  DrawTopDown(config_.world, parts_, f.X_WM, f.X_WK, trail_, style_, topdown_);
  video_.Write(f.camera_bgr, topdown_);
}

}  // namespace mdock::sim
