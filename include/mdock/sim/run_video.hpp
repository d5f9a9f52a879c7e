// The video of a run (`mdock simulate --video`): the child's camera beside a top-down view
// with the child's trail and a caption of the time and both task states, one frame per step.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/topdown_view.hpp"
#include "mdock/sim/video_recorder.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::sim {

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
};

}  // namespace mdock::sim
