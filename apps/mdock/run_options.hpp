// The options of one docking run, shared by `mdock simulate` and `mdock world` (start,
// mode, seed, profile, time limit, JSON) and their checks.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/plot_script.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::app {

struct RunCommandOptions {
  std::string config, mode = "coordinated", child = "-1.6,0.6,160", profile = "realistic";
  std::uint64_t seed = 1;
  double max_time_s = 0.0;
  double room_moved_out_m = 0.0;  // sim::WithRoomMovedOut
  bool json = false;
};

// "X,Y,YAW" (m, m, deg) as --child takes it; false with one line in error otherwise.
bool ParsePose(const std::string& text, sim::Pose2& pose, std::string& error,
               const std::string& option = "--child");

// --config, --mode, --child, --seed, --profile, --max-time, --room-moved-out, --json.
void AddRunOptions(CLI::App* cmd, RunCommandOptions& o);

struct PreparedRun {
  sim::WorldConfig world;
  sim::RunOptions options;
};
// Loads the world and checks the profile and the start; prints one line naming the bad
// option and returns nothing if any is wrong.
std::optional<PreparedRun> PrepareRun(const RunCommandOptions& o, const char* command);

// An outputs' error on stderr (returns 1), or their warning (a plot that failed: returns
// 0, the run's own result stands).
int ReportOutputs(const sim::OutputsWritten& written, const char* who);

// The run's summary: one JSON object (with extra's keys) or the text, and the outputs
// under out_dir when given. The exit code: 0 docked, 3 not docked, 1 when the outputs
// could not be written.
int ReportRun(const RunCommandOptions& o, const PreparedRun& run, const sim::RunSummary& summary,
              const sim::RunRecord& record, const std::string& out_dir, const nlohmann::json& extra,
              const char* command);

}  // namespace mdock::app
