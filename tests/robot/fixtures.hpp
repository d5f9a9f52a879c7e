// What the robot tests take from the simulator: the default world's robot configuration,
// its calibration measured in simulation, the child camera's real frames from a few poses
// (rendered with the ideal profile, from where the calibration puts the child), where the
// simulator lays out the station, and a docking it recorded.
//
// A build with the simulator computes them (fixtures_from_sim.cpp). A build without it (a
// board's cross build, configured with MDOCK_ROBOT_TEST_FIXTURES=DIR) reads them from the
// files the host's write_robot_fixtures wrote in DIR (fixtures_from_files.cpp), and throws,
// failing the test, on any it cannot read: the tests assert the same either way.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/calibration.hpp"
#include "mdock/robot/robot_config.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::testing {

// A packed BGR888 frame, as the simulator's camera renders it.
struct Frame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> bgr;
};

inline vision::ImageView ViewOf(const Frame& frame) {
  return vision::ImageView::Packed(frame.bgr.data(), frame.width_px, frame.height_px,
                                   vision::PixelFormat::kBgr888);
}

inline Frame BlackFrame(int width_px, int height_px) {
  return {width_px, height_px, std::vector<std::uint8_t>(std::size_t(width_px) * height_px * 3)};
}

// The child's camera distance_m from Ih at angle_deg from the entry axis, looking at it;
// facing away when away is set (no benchmark in view).
struct ChildPose {
  double distance_m;
  double angle_deg;
  bool away;
};
// The poses the tests view from: the fixture files hold these frames and no others.
inline constexpr ChildPose kChildPoses[] = {
    {0.45, 0.0, false}, {0.45, 0.0, true},   {0.6, 0.0, false},
    {0.6, 0.0, true},   {0.45, 10.0, false}, {0.9, -15.0, false},
};
// The entry of kChildPoses for this pose; nullptr when it has none.
inline const ChildPose* FindChildPose(double distance_m, double angle_deg, bool away) {
  for (const ChildPose& p : kChildPoses) {
    if (p.distance_m == distance_m && p.angle_deg == angle_deg && p.away == away) return &p;
  }
  return nullptr;
}

// The default world's robot configuration (sim::WorldConfig::Defaults().robot()).
robot::RobotConfig DefaultRobotConfig();
// Its calibration measured in simulation (sim::CalibrateInSimulation).
control::Calibration SimulatedCalibration();
// The child's view from one of kChildPoses; throws std::invalid_argument for another.
Frame ChildView(double distance_m, double angle_deg, bool away = false);

// Where the simulator puts Ih and the walls' outer ends on the mother's x axis.
struct StationLayout {
  double ih_x_m = 0.0;
  double entrance_x_m = 0.0;
};
StationLayout SimulatedStation();

// A docking the simulator recorded with robot/child_replay.hpp's files (robot.txt,
// inputs.txt, outputs.txt, frames/): the child from (-0.55, 0.35, -0.6) in the mother's
// frame, seed 11, 6 s. Recorded into a temporary directory (removed with it) when there is
// a simulator, else the fixtures' own.
class RecordedDocking {
 public:
  RecordedDocking();
  ~RecordedDocking();
  RecordedDocking(const RecordedDocking&) = delete;
  RecordedDocking& operator=(const RecordedDocking&) = delete;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  bool temporary_ = false;
};

// Records that docking into dir (only a build with the simulator has it).
void RecordDocking(const std::string& dir);

// The fixture files in a directory (fixture_files.cpp): what write_robot_fixtures writes
// and a build without the simulator reads.
namespace fixture_files {

std::string RobotPath(const std::string& dir);    // robot.txt: configuration, calibration
std::string StationPath(const std::string& dir);  // station.txt: StationLayout
std::string ViewPath(const std::string& dir, const ChildPose& pose);  // views/*.raw
std::string DockingDir(const std::string& dir);                       // docking/

// Each throws std::runtime_error, one line naming the file, when it cannot.
void WriteFile(const std::string& path, const std::string& bytes);
std::string ReadFile(const std::string& path);
void WriteStation(const std::string& path, const StationLayout& station);
StationLayout ReadStation(const std::string& path);
// A frame's pixels alone; its size is the camera's (robot.txt).
Frame ReadFrame(const std::string& path, int width_px, int height_px);

}  // namespace fixture_files

}  // namespace mdock::testing
