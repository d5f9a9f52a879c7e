// write_robot_fixtures DIR: what the robot tests take from the simulator, as files in DIR
// (fixtures.hpp), for a build without the simulator to test on (tools/embedded.sh passes DIR
// to the aarch64 build as MDOCK_ROBOT_TEST_FIXTURES). DIR is written afresh.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "fixtures.hpp"
#include "mdock/robot/child_replay.hpp"

int main(int argc, char** argv) {
  using namespace mdock::testing;
  namespace files = fixture_files;
  if (argc != 2 || argv[1][0] == '\0' || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: write_robot_fixtures DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/views");
    mdock::robot::ReplayRobot robot;
    robot.config = DefaultRobotConfig();
    robot.calibration = SimulatedCalibration();
    const std::string text = mdock::robot::FormatReplayRobot(robot);
    // What the reader will build must be what was written, field for field.
    mdock::robot::ReplayRobot back;
    const std::string problem = mdock::robot::ParseReplayRobot(text, &back);
    if (!problem.empty() || mdock::robot::FormatReplayRobot(back) != text) {
      std::fprintf(stderr, "write_robot_fixtures: robot.txt does not read back: %s\n",
                   problem.c_str());
      return 1;
    }
    files::WriteFile(files::RobotPath(dir), text);
    files::WriteStation(files::StationPath(dir), SimulatedStation());
    for (const ChildPose& pose : kChildPoses) {
      const Frame frame = ChildView(pose.distance_m, pose.angle_deg, pose.away);
      files::WriteFile(files::ViewPath(dir, pose), std::string(frame.bgr.begin(), frame.bgr.end()));
    }
    RecordDocking(files::DockingDir(dir));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_robot_fixtures: %s\n", e.what());
    return 1;
  }
  return 0;
}
