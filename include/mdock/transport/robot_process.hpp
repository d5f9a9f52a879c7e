// The robots' processes from their parsed options to their exit code: load the world file
// and the calibration (config::LoadRobotFiles), check ROS_DOMAIN_ID, open the camera, run
// the node until a signal, print the --json counts. `mdock child` / `mdock mother` and the
// robot-only `mdock-child` / `mdock-mother` call the same two functions; they differ only
// in the cameras they can open and in a fallback calibration (the full tool measures one in
// its simulator when it is given no files). Exit codes: 0 ok, 1 a run-time failure, 2 bad
// input (one line on stderr naming the option, file or field).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "mdock/camera/frame_source.hpp"
#include "mdock/config/team_config.hpp"
#include "mdock/control/calibration.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::transport {

struct RobotProcessOptions {
  std::string name;  // "mdock child", "mdock-mother": how its lines on stderr begin
  std::string config, calibration, ns;
  control::DockingMode mode = control::DockingMode::kCoordinated;
  bool json = false;
  // With neither a calibration file nor a world file: a calibration from elsewhere (the full
  // tool's simulator), or none (an error).
  std::function<std::optional<control::Calibration>(const config::TeamConfig&)>
      fallback_calibration;
};

// A camera of the caller's, opened once the configuration (its size and rate) is known;
// null and *error set when it cannot be.
using CameraOpener = std::function<std::unique_ptr<camera::FrameSource>(const robot::RobotConfig&,
                                                                        std::string* error)>;

struct ChildProcessOptions {
  RobotProcessOptions robot;
  double input_timeout_s = 0.0;  // 0: the configuration's
  int child_id = 0;              // a team's child (1..8), on child_<id>/...; 0 alone
  int priority = 0;              // its dock requests' priority
  std::string v4l2_device;       // a V4L2 camera read directly
  std::string frames_path;       // or a file of raw frames
  vision::PixelFormat frame_format = vision::PixelFormat::kYuyv;
  CameraOpener open_camera;  // or a camera of the caller's (when set and the above are empty)
};
int RunChildProcess(const ChildProcessOptions& options);

struct MotherProcessOptions {
  RobotProcessOptions robot;
  double feature_timeout_s = 0.0;  // 0: the configuration's control.mother.feature_timeout_s
};
int RunMotherProcess(const MotherProcessOptions& options);

}  // namespace mdock::transport
