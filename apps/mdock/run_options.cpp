#include "run_options.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "mdock/sim/run_outputs.hpp"
#include "mdock/util/angles.hpp"
#include "mode_option.hpp"
#include "option_checks.hpp"
#include "world_option.hpp"

namespace mdock::app {

using util::kPi;

// "X,Y,YAW": metres, metres, degrees, in the mother's frame.
bool ParsePose(const std::string& text, sim::Pose2& pose, std::string& error,
               const std::string& option) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (items.size() != 3) {
    error = option + ": expected X,Y,YAW (m, m, deg), got '" + text + "'";
    return false;
  }
  double v[3];
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(items[i].c_str(), &end);
    if (items[i].empty() || end != items[i].c_str() + items[i].size() || !std::isfinite(v[i])) {
      error =
          option + ": '" + items[i] + "' is not a finite number (expected X,Y,YAW in m, m, deg)";
      return false;
    }
    if (std::fabs(v[i]) > 1e6) {
      error =
          option + ": " + items[i] + " is out of range (|X|, |Y| in m and |YAW| in deg up to 1e6)";
      return false;
    }
  }
  pose = {v[0], v[1], v[2] * kPi / 180.0};
  return true;
}

void AddRunOptions(CLI::App* cmd, RunCommandOptions& o) {
  cmd->add_option("--config", o.config,
                  "World file (default: the built-in config/world.yaml values)");
  AddModeOption(cmd, o.mode);
  cmd->add_option("--child", o.child,
                  "Child start X,Y,YAW in the mother's frame (m, m, deg; +x her forward, +y her "
                  "left, the station entrance faces -x); use --child=-1.2,0.4,150 for negatives")
      ->allow_extra_args(false);
  cmd->add_option("--seed", o.seed, "Seed of every random draw of the run")->check(SeedCheck());
  cmd->add_option(
      "--profile", o.profile,
      "Noise profile from the world file: realistic, harsh or ideal (or any the file defines)");
  cmd->add_option("--max-time", o.max_time_s, "Give up after this many simulated seconds")
      ->check(FiniteInRange(1e-3, 36000.0));
  cmd->add_option("--room-moved-out", o.room_moved_out_m,
                  "Move the room's walls this far out (m) and each clutter box as far away from "
                  "the mother, as the repeatability experiment's range grade does (1.3)")
      ->check(FiniteInRange(0.0, 10.0));
  cmd->add_flag("--json", o.json, "Print one JSON summary object");
}

std::optional<PreparedRun> PrepareRun(const RunCommandOptions& o, const char* command) {
  auto world = LoadWorldOrReport(o.config, command);
  if (!world) return std::nullopt;
  if (!world->profiles.count(o.profile)) {
    std::cerr << "mdock " << command << ": --profile: '" << o.profile << "' is not a profile of "
              << (o.config.empty() ? "the built-in world" : o.config) << " (it has "
              << world->ProfileNames() << ")\n";
    return std::nullopt;
  }
  PreparedRun run{o.room_moved_out_m > 0.0 ? sim::WithRoomMovedOut(*world, o.room_moved_out_m)
                                           : std::move(*world),
                  {}};
  std::string error;
  if (!ParsePose(o.child, run.options.child_start_M, error)) {
    std::cerr << "mdock " << command << ": " << error << "\n";
    return std::nullopt;
  }
  const std::vector<std::string> start_problems =
      sim::CheckStartPose(run.world, run.options.child_start_M);
  if (!start_problems.empty()) {
    std::cerr << "mdock " << command << ": --child " << o.child << ": " << start_problems.front()
              << "\n";
    return std::nullopt;
  }
  run.options.mode = ParseMode(o.mode);
  run.options.seed = o.seed;
  run.options.profile = o.profile;
  run.options.max_time_s = o.max_time_s;
  return run;
}

int ReportOutputs(const sim::OutputsWritten& written, const char* who) {
  if (!written.error.empty()) {
    std::fprintf(stderr, "%s: %s\n", who, written.error.c_str());
    return 1;
  }
  if (!written.warning.empty())
    std::fprintf(stderr, "%s: warning: %s\n", who, written.warning.c_str());
  return 0;
}

int ReportRun(const RunCommandOptions& o, const PreparedRun& run, const sim::RunSummary& summary,
              const sim::RunRecord& record, const std::string& out_dir, const nlohmann::json& extra,
              const char* command) {
  int code = 0;
  if (!out_dir.empty()) {
    const sim::OutputsWritten written =
        sim::WriteRunOutputsAndPlots(out_dir, run.world, run.options, summary, record);
    code = ReportOutputs(written, (std::string("mdock ") + command).c_str());
  }
  if (o.json) {
    nlohmann::json j = sim::SummaryJson(run.world, run.options, summary);
    j.update(extra);
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s", sim::FormatRunSummary(run.options, summary).c_str());
    if (!out_dir.empty()) std::printf("  outputs           %s\n", out_dir.c_str());
  }
  if (code == 0 && !summary.success) code = 3;
  return code;
}

}  // namespace mdock::app
