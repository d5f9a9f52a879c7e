// mdock-child: the child robot on its own computer (robot-only build): frames from a V4L2
// camera (--camera /dev/video0), a file of raw frames (--frames), or the DDS image topic.
#include "robot_main.hpp"
#include "robot_options.hpp"

int main(int argc, char** argv) {
  mdock::transport::InstallStopSignals();
  CLI::App app{"mdock-child: the child robot over DDS (until SIGINT/SIGTERM)", "mdock-child"};
  mdock::app::RobotOptions robot;
  mdock::app::RawFramesOptions frames;
  std::string device;
  double input_timeout_s = 0.0;
  mdock::app::TeamChildOptions team;
  mdock::app::AddRobotOptions(&app, robot, "On exit, print one JSON object of the child's counts");
  app.add_option("--camera", device,
                 "Read this V4L2 camera (e.g. /dev/video0) in --frame-format, mmap streaming");
  mdock::app::AddRawFramesOptions(&app, frames);
  mdock::app::AddInputTimeoutOption(&app, input_timeout_s);
  mdock::app::AddTeamChildOptions(&app, team);
  return mdock::app::RobotMain(app, argc, argv, [&] {
    mdock::transport::ChildProcessOptions p;
    p.robot = mdock::app::RobotProcessOf(robot, "mdock-child");
    p.input_timeout_s = input_timeout_s;
    p.child_id = team.id;
    p.priority = team.priority;
    p.v4l2_device = device;
    p.frames_path = frames.path;
    p.frame_format = mdock::app::FormatOf(frames);
    return mdock::transport::RunChildProcess(p);
  });
}
