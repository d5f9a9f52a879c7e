// mdock team: a mission of the marsupial team in the simulated world (sim::RunTeam): N
// children, her capsules, retrieve and deploy through one entrance.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mdock/sim/team_outputs.hpp"
#include "mdock/sim/team_run.hpp"
#include "mdock/sim/team_video.hpp"
#include "mode_option.hpp"
#include "option_checks.hpp"
#include "out_dir.hpp"
#include "run_options.hpp"
#include "team_options.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

int Team(const TeamCommandOptions& o) {
  auto prepared = PrepareTeam(o, "team");
  if (!prepared) return 2;
  const sim::WorldConfig& world = prepared->world;
  const sim::TeamOptions& team = prepared->team;
  const auto calibration = LoadCalibrationOrReport(world, o.config, o.calibration, "team");
  if (!calibration) return 2;
  if (!PrepareOutDir(o.out, "mdock team")) return 2;
  sim::TeamVideo video(world, static_cast<int>(team.children.size()));
  if (!o.video.empty() && !video.Open(o.video)) {
    std::cerr << "mdock team: " << video.error() << "\n";
    return 2;
  }
  sim::TeamRecord record;
  sim::TeamSummary summary;
  try {
    summary = sim::RunTeam(
        world, *calibration, team, o.out.empty() ? nullptr : &record,
        o.video.empty() ? sim::TeamFrameObserver()
                        : [&](const sim::TeamFrameView& f) { video.Observe(f); });
  } catch (const std::exception& e) {
    std::cerr << "mdock team: " << e.what() << "\n";
    return 1;
  }
  video.Close();
  int code = summary.success ? 0 : 3;
  if (!o.out.empty()) {
    if (ReportOutputs(sim::WriteTeamOutputsAndPlots(o.out, team, summary, record), "mdock team") !=
        0) {
      code = 1;
    }
  }
  if (o.json) {
    std::printf("%s\n", sim::TeamSummaryJson(team, summary).dump().c_str());
  } else {
    std::printf("%s", sim::FormatTeamSummary(team, summary).c_str());
    if (!o.out.empty()) std::printf("  outputs           %s\n", o.out.c_str());
    if (!o.video.empty()) {
      std::printf("  video             %s (%d frames)\n", o.video.c_str(), video.frames_written());
    }
  }
  return code;
}

}  // namespace

void AddTeamCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "team", "Run a mission of the marsupial team: N children, capsules, retrieve and deploy");
  auto o = std::make_shared<TeamCommandOptions>();
  cmd->add_option("--config", o->config,
                  "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--calibration", o->calibration,
                  "Calibration file (default: the world file's simulation.calibration_file)");
  AddModeOption(cmd, o->mode);
  cmd->add_option("--children", o->children, "Children in the team, ids 1..N")
      ->check(CLI::Range(1, control::kMaxTeamChildren));
  cmd->add_option("--child", o->child,
                  "ID:X,Y,YAW: child ID's start in the mother's frame (m, m, deg), as simulate's "
                  "--child; repeat per child; the others are drawn from --seed")
      ->allow_extra_args(false);
  cmd->add_option("--retrieve", o->retrieve,
                  "Children to dock and stow: IDS (1,3) or all (default: all, unless --deploy)");
  cmd->add_option("--deploy", o->deploy,
                  "Children to put down: IDS or all; they start in the capsules, in id order");
  cmd->add_option("--policy", o->policy, "Whom the mother grants next: fifo, nearest or priority");
  cmd->add_flag("--sequential", o->sequential,
                "The one-after-another baseline: each child starts when the one before is stowed");
  cmd->add_option("--seed", o->seed, "Seed of every random draw, the drawn starts included")
      ->check(SeedCheck());
  cmd->add_option(
      "--profile", o->profile,
      "Noise profile from the world file: realistic, harsh or ideal (or any the file defines)");
  cmd->add_option("--max-time", o->max_time_s,
                  "Give up after this many simulated seconds (default: max_time_s per child)")
      ->check(FiniteInRange(1e-3, 36000.0));
  cmd->add_option("--out", o->out,
                  "Write trajectory/states/events CSV, summary.json, the top-down plot and the "
                  "Gantt chart here");
  cmd->add_option("--video", o->video,
                  "Write every child's camera beside a top-down view of the team (.mp4 or .avi)");
  cmd->add_flag("--json", o->json, "Print one JSON summary object");
  cmd->callback([o, &exit_code] { exit_code = Team(*o); });
}

}  // namespace mdock::app
