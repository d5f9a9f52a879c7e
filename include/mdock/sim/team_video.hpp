// The video of a team mission (`mdock team --video FILE`): every child's camera, stacked,
// beside a top-down view of the room with every robot on the floor and each child's trail.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/sim/collision.hpp"
#include "mdock/sim/team_run.hpp"
#include "mdock/sim/topdown_view.hpp"
#include "mdock/sim/video_recorder.hpp"

namespace mdock::sim {

class TeamVideo {
 public:
  TeamVideo(const WorldConfig& config, int children);
  // False, with error(), when the file cannot be opened (see VideoRecorder::Open).
  bool Open(const std::string& path);
  // The observer RunTeam calls each step.
  void Observe(const TeamFrameView& f);
  void Close() { video_.Close(); }
  const std::string& error() const { return video_.error(); }
  int frames_written() const { return video_.frames_written(); }

 private:
  const WorldConfig& config_;
  MotherParts parts_;
  CollisionModel collision_;  // the children's footprints
  int children_;
  TopDownStyle style_;
  VideoRecorder video_;
  std::vector<std::vector<Point2>> trails_;
  cv::Mat topdown_, cameras_;
};

}  // namespace mdock::sim
