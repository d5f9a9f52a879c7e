#include "mdock/transport/robot_process.hpp"

#include <cstdio>
#include <stdexcept>

#include "mdock/camera/raw_frame_file.hpp"
#include "mdock/camera/v4l2_camera.hpp"
#include "mdock/transport/child_node.hpp"
#include "mdock/transport/mother_node.hpp"
#include "mdock/transport/node_reports.hpp"
#include "mdock/transport/node_runtime.hpp"

namespace mdock::transport {

namespace {

struct Loaded {
  robot::RobotConfig robot;
  control::Calibration calibration;
  int capsules = 3;
};

// The files, the calibration and the domain; one line on stderr and nothing when bad.
std::optional<Loaded> Load(const RobotProcessOptions& o) {
  const char* name = o.name.c_str();
  config::RobotFiles files;
  try {
    files = config::LoadRobotFiles(o.config, o.calibration);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return std::nullopt;
  }
  if (!files.calibration && o.fallback_calibration)
    files.calibration = o.fallback_calibration(files.team);
  if (!files.calibration) {
    std::fprintf(stderr,
                 "%s: no calibration: give --calibration FILE, or --config with a "
                 "simulation.calibration_file\n",
                 name);
    return std::nullopt;
  }
  const std::string domain = CheckDomain();
  if (!domain.empty()) {
    std::fprintf(stderr, "%s: %s\n", name, domain.c_str());
    return std::nullopt;
  }
  return Loaded{files.robot, *files.calibration, files.team.world.station.capsules};
}

std::unique_ptr<camera::FrameSource> OpenCamera(const ChildProcessOptions& o,
                                                const robot::RobotConfig& r) {
  try {
    if (!o.frames_path.empty()) {
      return std::make_unique<camera::RawFrameFile>(
          o.frames_path,
          camera::RawFrameFormat{r.camera.width_px, r.camera.height_px, o.frame_format},
          r.camera_rate_hz);
    }
    if (!o.v4l2_device.empty()) {
      return std::make_unique<camera::V4l2Camera>(
          o.v4l2_device, camera::V4l2Format{r.camera.width_px, r.camera.height_px, o.frame_format,
                                            r.camera_rate_hz});
    }
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string(o.frames_path.empty() ? "--camera " : "--frames ") +
                                e.what());
  }
  if (!o.open_camera) return nullptr;
  std::string error;
  std::unique_ptr<camera::FrameSource> camera = o.open_camera(r, &error);
  if (!camera) throw std::invalid_argument(error);
  return camera;
}

}  // namespace

int RunChildProcess(const ChildProcessOptions& o) {
  const char* name = o.robot.name.c_str();
  std::optional<Loaded> loaded = Load(o.robot);
  if (!loaded) return 2;
  if (o.input_timeout_s > 0) loaded->robot.input_timeout_s = o.input_timeout_s;
  loaded->robot.child_id = o.child_id;
  loaded->robot.child_priority = o.priority;
  std::unique_ptr<camera::FrameSource> camera;
  try {
    camera = OpenCamera(o, loaded->robot);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 2;
  }
  ChildNodeOptions node{o.robot.ns, o.robot.name, camera.get()};
  ChildNodeReport report;
  int code = 0;
  try {
    code = RunChildNode(loaded->robot, loaded->calibration, o.robot.mode, node, &report);
  } catch (const std::invalid_argument& e) {  // the robot refused its configuration
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 2;
  }
  if (o.robot.json) std::printf("%s\n", ChildReportJson(report).dump().c_str());
  return code;
}

int RunMotherProcess(const MotherProcessOptions& o) {
  const char* name = o.robot.name.c_str();
  std::optional<Loaded> loaded = Load(o.robot);
  if (!loaded) return 2;
  if (o.feature_timeout_s > 0) loaded->robot.mother.feature_timeout_s = o.feature_timeout_s;
  MotherNodeReport report;
  int code = 0;
  try {
    code = RunMotherNode(loaded->robot, loaded->calibration, o.robot.mode,
                         {o.robot.ns, o.robot.name, loaded->capsules}, &report);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 2;
  }
  if (o.robot.json) std::printf("%s\n", MotherReportJson(report).dump().c_str());
  return code;
}

}  // namespace mdock::transport
