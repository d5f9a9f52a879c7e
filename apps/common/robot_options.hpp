// The robots' processes' options, shared by `mdock child` / `mdock mother` in the full tool
// and by the robot-only `mdock-child` / `mdock-mother`: the same options, the same checks,
// the same one-line errors. Exit codes, as every mdock command: 0 ok, 1 a run-time failure,
// 2 bad input.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "mdock/transport/robot_process.hpp"
#include "mdock/vision/image_view.hpp"
#include "mode_option.hpp"
#include "option_checks.hpp"

namespace mdock::app {

struct RobotOptions {
  std::string config, calibration, mode = "coordinated", ns;
  bool json = false;
};

// --config, --calibration, --mode, --namespace, --json (json_help: what it prints).
inline void AddRobotOptions(CLI::App* cmd, RobotOptions& o, const char* json_help) {
  cmd->add_option("--config", o.config,
                  "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--calibration", o.calibration,
                  "Calibration file (default: the world file's simulation.calibration_file)");
  AddModeOption(cmd, o.mode);
  cmd->add_option("--namespace", o.ns,
                  "Prefix of every topic (as a ROS 2 namespace), e.g. robots/a");
  cmd->add_flag("--json", o.json, json_help);
}

// A file of raw frames as the child's camera: --frames FILE --frame-format F (the size and
// the rate are the configuration's camera's).
struct RawFramesOptions {
  std::string path, format = "yuyv";
};
inline void AddRawFramesOptions(CLI::App* cmd, RawFramesOptions& o) {
  cmd->add_option("--frames", o.path,
                  "Take frames from this file of raw frames, one after another, of the "
                  "configuration's camera size "
                  "(as ffmpeg -f rawvideo writes), played at its frame rate");
  cmd->add_option("--frame-format", o.format,
                  "Pixel format of --frames (or of a V4L2 camera): yuyv, rgb565, rgb888, bgr888")
      ->check(CLI::IsMember({"yuyv", "rgb565", "rgb888", "bgr888"}));
}
// The process's options from the parsed ones.
inline transport::RobotProcessOptions RobotProcessOf(const RobotOptions& o, const char* name) {
  transport::RobotProcessOptions p;
  p.name = name;
  p.config = o.config;
  p.calibration = o.calibration;
  p.ns = o.ns;
  p.mode = ParseMode(o.mode);
  p.json = o.json;
  return p;
}

// --id and --priority: a child of a team, on its own namespace (child_<id>/...).
struct TeamChildOptions {
  int id = 0;
  int priority = 0;
};
inline void AddTeamChildOptions(CLI::App* cmd, TeamChildOptions& o) {
  cmd->add_option("--id", o.id,
                  "This child's id in a team (1..8): its topics are child_<id>/..., it asks the "
                  "mother to dock and waits for her grant (default: 0, a child alone)")
      ->check(CLI::Range(0, 8));
  cmd->add_option("--priority", o.priority,
                  "Its dock requests' priority under the mother's `priority` policy (higher first)")
      ->check(CLI::Range(-1000000, 1000000));
}

// --input-timeout and --feature-timeout: the robots' watchdogs.
inline void AddInputTimeoutOption(CLI::App* cmd, double& seconds) {
  cmd->add_option("--input-timeout", seconds,
                  "With no frame for this many seconds, command zero velocity (default: 0.2)")
      ->check(FiniteInRange(0.01, 10.0));
}
inline void AddFeatureTimeoutOption(CLI::App* cmd, double& seconds) {
  cmd->add_option("--feature-timeout", seconds,
                  "Stop turning when no features have arrived for this many seconds (default: the "
                  "world file's "
                  "control.mother.feature_timeout_s)")
      ->check(FiniteInRange(0.01, 10.0));
}

inline vision::PixelFormat FormatOf(const RawFramesOptions& o) {
  vision::PixelFormat f = vision::PixelFormat::kYuyv;
  vision::PixelFormatFromString(o.format.c_str(), &f);
  return f;
}

}  // namespace mdock::app
