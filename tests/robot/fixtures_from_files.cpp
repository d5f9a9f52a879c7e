// The robot tests' fixtures read from the files the host's write_robot_fixtures wrote (a
// build without the simulator, configured with MDOCK_ROBOT_TEST_FIXTURES=DIR).
#include <filesystem>
#include <stdexcept>
#include <string>

#include "fixtures.hpp"
#include "mdock/robot/child_replay.hpp"

namespace mdock::testing {

namespace {

const std::string kDir = MDOCK_ROBOT_TEST_FIXTURES;

robot::ReplayRobot ReadRobot() {
  const std::string path = fixture_files::RobotPath(kDir);
  robot::ReplayRobot robot;
  const std::string problem = robot::ParseReplayRobot(fixture_files::ReadFile(path), &robot);
  if (!problem.empty()) throw std::runtime_error("robot test fixtures: " + path + ": " + problem);
  return robot;
}

}  // namespace

robot::RobotConfig DefaultRobotConfig() { return ReadRobot().config; }

control::Calibration SimulatedCalibration() { return ReadRobot().calibration; }

Frame ChildView(double distance_m, double angle_deg, bool away) {
  const ChildPose* pose = FindChildPose(distance_m, angle_deg, away);
  if (pose == nullptr) {
    throw std::invalid_argument("ChildView: add the pose to kChildPoses (fixtures.hpp)");
  }
  const geometry::CameraIntrinsics camera = ReadRobot().config.camera;
  return fixture_files::ReadFrame(fixture_files::ViewPath(kDir, *pose), camera.width_px,
                                  camera.height_px);
}

StationLayout SimulatedStation() {
  return fixture_files::ReadStation(fixture_files::StationPath(kDir));
}

RecordedDocking::RecordedDocking() : dir_(fixture_files::DockingDir(kDir)) {
  // Its files are read as the test goes; this one first, so that a missing docking fails
  // with the path.
  fixture_files::ReadFile(fixture_files::RobotPath(dir_));
}

RecordedDocking::~RecordedDocking() = default;

}  // namespace mdock::testing
