// The options of one docking run, shared by `mdock simulate` and `mdock world` (start,
// mode, seed, profile, time limit, JSON), their checks, and the run's text summary.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::app {

struct RunCommandOptions {
  std::string config, mode = "coordinated", child = "-1.6,0.6,160", profile = "realistic";
  std::uint64_t seed = 1;
  double max_time_s = 0.0;
  bool json = false;
};

// --config, --mode, --child, --seed, --profile, --max-time, --json.
void AddRunOptions(CLI::App* cmd, RunCommandOptions& o);
// --mode alone (the robots' processes).
void AddModeOption(CLI::App* cmd, std::string& mode);

control::DockingMode ParseMode(const std::string& mode);

struct PreparedRun {
  sim::WorldConfig world;
  sim::RunOptions options;
};
// Loads the world and checks the profile and the start; prints one line naming the bad
// option and returns nothing if any is wrong.
std::optional<PreparedRun> PrepareRun(const RunCommandOptions& o, const char* command);

// The options of the robots' processes (`mdock child`, `mdock mother`).
struct RobotCommandOptions {
  std::string config, calibration, mode = "coordinated", ns;
  bool json = false;
};
// --config, --calibration, --mode, --namespace, --json (json_help: what it prints).
void AddRobotOptions(CLI::App* cmd, RobotCommandOptions& o, const char* json_help);

struct TaskParams {
  control::ChildTaskParams child;
  control::MotherTaskParams mother;
};
struct PreparedRobot {
  sim::WorldConfig world;
  control::DockingMode mode;
  TaskParams params;  // the child's whole-task timeout is simulation.max_time_s
};
// Loads the world and the calibration; prints one line and returns nothing if either is bad.
std::optional<PreparedRobot> PrepareRobot(const RobotCommandOptions& o, const char* command);

// The human-readable summary `mdock simulate` prints (and `mdock world` without --json).
void PrintRunSummary(const RunCommandOptions& o, const sim::RunOptions& options,
                     const sim::RunSummary& summary);

}  // namespace mdock::app
