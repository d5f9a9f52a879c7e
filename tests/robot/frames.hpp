// Real frames for the robot tests: the default world's child camera, rendered with the
// ideal profile, from where the calibration puts the child.
#pragma once

#include <opencv2/core.hpp>

#include "mdock/sim/calibration_run.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/world_config.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::testing {

// The child's view with its camera distance_m from Ih at angle_deg from the entry axis,
// looking at it; facing away when away is set (no benchmark in view).
inline cv::Mat RenderChildView(const sim::WorldConfig& world, double distance_m, double angle_deg,
                               bool away = false) {
  sim::Pose2 X_WK = sim::CalibrationPose(world, distance_m, angle_deg);
  if (away) X_WK.yaw_rad += 3.14159265358979;
  sim::CameraRenderer renderer(world.world, world.system.intrinsics());
  cv::Mat image;
  renderer.Render(sim::ChildCameraPose(world.world.child, world.robot().tilt_rad, X_WK),
                  sim::Pose2{}, sim::Photometry{}, 0, image);
  return image;
}

inline vision::ImageView ViewOf(const cv::Mat& bgr) {
  return vision::ImageView::Packed(bgr.data, bgr.cols, bgr.rows, vision::PixelFormat::kBgr888);
}

}  // namespace mdock::testing
