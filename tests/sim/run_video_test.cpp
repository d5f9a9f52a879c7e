// The video's camera half: the child's detection drawn over its rendered frame, on a real
// docking (the simulator's frames, the child's own detector).
#include "mdock/sim/run_video.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <opencv2/imgproc.hpp>
#include "mdock/config/calibration_file.hpp"
#include "mdock/sim/team_run.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::sim {
namespace {

// Pixels of a and b that differ inside rect.
int Changed(const cv::Mat& a, const cv::Mat& b, const cv::Rect& rect) {
  cv::Mat diff;
  cv::absdiff(a(rect), b(rect), diff);
  cv::Mat grey;
  cv::extractChannel(diff, grey, 0);
  cv::Mat any = grey.clone();
  for (int c = 1; c < 3; ++c) {
    cv::extractChannel(diff, grey, c);
    cv::max(any, grey, any);
  }
  return cv::countNonZero(any);
}

TEST(RunVideoTest, CameraOverlayShowsTheDetectionOrNotFound) {
  const WorldConfig config = LoadWorldConfig(MDOCK_SOURCE_DIR "/config/world.yaml");
  const control::Calibration calibration =
      config::LoadCalibrationFile(config.CalibrationPath()).calibration;
  RunOptions options;
  options.profile = "ideal";
  options.child_start_M = {-1.2, 0.4, 150.0 * util::kRadPerDeg};
  options.max_time_s = 8.0;  // linking (nothing found), then approaching (found)

  int found_frames = 0, not_found_frames = 0;
  RunDocking(config, calibration, options, nullptr, [&](const FrameView& f) {
    ASSERT_NE(f.seen.detection, nullptr) << "the simulated child acts on every frame";
    cv::Mat overlay = f.camera_bgr.clone();
    DrawCameraOverlay(f.seen, overlay);
    ASSERT_EQ(overlay.size(), f.camera_bgr.size());
    // The first text line (the features, or "not found") is drawn at the top left; the
    // second (kh raw and roll-corrected) only with a detection.
    const cv::Rect line1(8, 4, 200, 18), line2(8, 31, 200, 12);
    EXPECT_GT(Changed(overlay, f.camera_bgr, line1), 50) << "t " << f.t_s;
    if (!f.seen.detection->found()) {
      EXPECT_EQ(Changed(overlay, f.camera_bgr, line2), 0) << "t " << f.t_s;
      EXPECT_EQ(Changed(overlay, f.camera_bgr, cv::Rect(0, 50, overlay.cols, overlay.rows - 50)), 0)
          << "nothing drawn below the text when not found, t " << f.t_s;
      ++not_found_frames;
      return;
    }
    EXPECT_GT(Changed(overlay, f.camera_bgr, line2), 50) << "t " << f.t_s;
    // Each lateral border point is drawn in cyan (outside the text), and Ih is ringed.
    ASSERT_NE(f.seen.border_points, nullptr);
    ASSERT_FALSE(f.seen.border_points->empty());
    int cyan = 0, drawn = 0;
    for (const vision::PointPx& p : *f.seen.border_points) {
      const int u = cvRound(p.u), v = cvRound(p.v);
      if (v < 50 || u < 0 || u >= overlay.cols || v >= overlay.rows) continue;
      ++drawn;
      if (overlay.at<cv::Vec3b>(v, u) == cv::Vec3b(255, 255, 0)) ++cyan;
    }
    EXPECT_GE(cyan, drawn * 9 / 10) << cyan << " of " << drawn << ", t " << f.t_s;
    const cv::Rect around_ih(cvRound(f.seen.detection->uh_px) - 24,
                             cvRound(f.seen.detection->vh_px) - 24, 48, 48);
    if ((around_ih & cv::Rect(0, 50, overlay.cols, overlay.rows - 50)) == around_ih) {
      EXPECT_GT(Changed(overlay, f.camera_bgr, around_ih), 40) << "t " << f.t_s;
    }
    ++found_frames;
  });
  EXPECT_GT(found_frames, 10);
  EXPECT_GT(not_found_frames, 10);
}

TEST(RunVideoTest, TeamFramesCarryEachChildsDetectionAndTheOverlayScalesToTheTile) {
  const WorldConfig config = LoadWorldConfig(MDOCK_SOURCE_DIR "/config/world.yaml");
  const control::Calibration calibration =
      config::LoadCalibrationFile(config.CalibrationPath()).calibration;
  TeamOptions options;
  options.children = RandomTeamStarts(config, 2, 3, 0.3, 1.5);
  options.mission.retrieve_mask = 3u;
  options.profile = "ideal";
  options.max_time_s = 10.0;
  int found_frames = 0;
  RunTeam(config, calibration, options, nullptr, [&](const TeamFrameView& f) {
    ASSERT_NE(f.detections, nullptr);
    ASSERT_EQ(f.detections->size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const CameraDetection& seen = (*f.detections)[i];
      if (!f.on_floor[i]) continue;
      ASSERT_NE(seen.detection, nullptr) << "child " << i + 1 << " acts on every frame";
      if (!seen.detection->found()) continue;
      ++found_frames;
      // At half size, as the team video's tiles: each border point at half its coordinates.
      cv::Mat tile;
      cv::resize(f.cameras_bgr[i], tile, {320, 240}, 0, 0, cv::INTER_AREA);
      DrawCameraOverlay(seen, tile, 0.5, 20);
      int cyan = 0, drawn = 0;
      for (const vision::PointPx& p : *seen.border_points) {
        const int u = cvRound(p.u * 0.5), v = cvRound(p.v * 0.5);
        if (v < 60 || u >= tile.cols || v >= tile.rows) continue;  // below the label and text
        ++drawn;
        if (tile.at<cv::Vec3b>(v, u) == cv::Vec3b(255, 255, 0)) ++cyan;
      }
      // Neighbouring points share pixels at half size; most still show in cyan.
      EXPECT_GE(cyan, drawn * 8 / 10) << cyan << " of " << drawn << ", t " << f.t_s;
    }
  });
  EXPECT_GT(found_frames, 10);
}

TEST(RunVideoTest, NoDetectionSaysSo) {
  const cv::Mat camera(480, 640, CV_8UC3, cv::Scalar(90, 100, 110));
  cv::Mat overlay = camera.clone();
  const FrameView f{
      0.0, 0, camera, {}, {}, control::ChildState::kLinking, control::MotherState::kLinking, false};
  DrawCameraOverlay(f.seen, overlay);
  EXPECT_GT(Changed(overlay, camera, cv::Rect(8, 4, 200, 18)), 50);
  EXPECT_EQ(Changed(overlay, camera, cv::Rect(0, 26, 640, 454)), 0);
}

}  // namespace
}  // namespace mdock::sim
