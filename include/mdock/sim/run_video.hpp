// The video of a run (`mdock simulate --video`): the child's camera, with what its detector
// found drawn over it, beside a top-down view with the child's trail, its camera's field of
// view and a caption of the time and both task states, one frame per step.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/topdown_view.hpp"
#include "mdock/sim/video_recorder.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::sim {

// Draws a frame's detection over bgr, its camera image scaled by image_to_px (1: the
// camera's size): the lateral border points (cyan) and the vertical ones (yellow), the
// fitted H_GS through the lateral ones with slope kh (magenta), Ih (a white ring), and the
// features as text at the top left, top_px down: uh, vh, su, NG, the raw kh and the
// roll-corrected kh the child acts on. When the benchmark was not found, "not found" and
// the detector's reason; with no detection (the frame not acted on), "no detection".
void DrawCameraOverlay(const CameraDetection& seen, cv::Mat& bgr, double image_to_px = 1.0,
                       int top_px = 0);

class RunVideo {
 public:
  explicit RunVideo(const WorldConfig& config);
  // False, with error(), when the file cannot be opened (see VideoRecorder::Open).
  bool Open(const std::string& path);
  // The observer RunDocking calls each step.
  void Observe(const FrameView& f);
  void Close() { video_.Close(); }
  const std::string& error() const { return video_.error(); }
  int frames_written() const { return video_.frames_written(); }

 private:
  const WorldConfig& config_;
  MotherParts parts_;
  TopDownStyle style_;
  VideoRecorder video_;
  std::vector<Point2> trail_;
  cv::Mat topdown_;
  cv::Mat camera_;  // the frame's camera image with the overlay
};

}  // namespace mdock::sim
