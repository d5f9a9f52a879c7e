// mdock child: the child robot as its own process over DDS (transport::RunChildProcess), with
// OpenCV's VideoCapture as a camera besides the robot-only build's V4L2 and raw frames.
#include "commands.hpp"
#include "mdock/io/video_capture_source.hpp"
#include "robot_options.hpp"
#include "world_option.hpp"

namespace mdock::app {

void AddChildCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "child", "Run the child robot as its own process over DDS (until SIGINT/SIGTERM)");
  struct Options {
    RobotOptions robot;
    std::string camera;
    RawFramesOptions frames;
    double input_timeout_s = 0.0;
    TeamChildOptions team;
  };
  auto o = std::make_shared<Options>();
  AddRobotOptions(cmd, o->robot, "On exit, print one JSON object of the child's counts");
  cmd->add_option(
      "--camera", o->camera,
      "Take frames from this V4L2 device (0, /dev/video0) or video file (OpenCV's VideoCapture) "
      "instead of the image topic");
  AddRawFramesOptions(cmd, o->frames);
  AddInputTimeoutOption(cmd, o->input_timeout_s);
  AddTeamChildOptions(cmd, o->team);
  cmd->callback([o, &exit_code] {
    transport::ChildProcessOptions p;
    p.robot = RobotProcessOf(o->robot, "mdock child");
    p.robot.fallback_calibration = SimulatedCalibration;
    p.input_timeout_s = o->input_timeout_s;
    p.child_id = o->team.id;
    p.priority = o->team.priority;
    p.frames_path = o->frames.path;
    p.frame_format = FormatOf(o->frames);
    if (!o->camera.empty()) {
      p.open_camera = [spec = o->camera](const robot::RobotConfig& robot, std::string* error) {
        return std::unique_ptr<camera::FrameSource>(
            io::VideoCaptureSource::Open(spec, robot.camera_rate_hz, error));
      };
    }
    exit_code = transport::RunChildProcess(p);
  });
}

}  // namespace mdock::app
