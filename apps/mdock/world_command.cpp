// mdock world: the simulated world as its own process over DDS (world_node::RunWorldNode),
// judged as `mdock simulate` judges a run; with --children N the team's world
// (world_node::RunTeamWorldNode), judged as `mdock team` judges a mission.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mdock/sim/team_outputs.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/world_node/team_world_node.hpp"
#include "mdock/world_node/world_node.hpp"
#include "option_checks.hpp"
#include "out_dir.hpp"
#include "run_options.hpp"
#include "team_options.hpp"

namespace mdock::app {

namespace {

struct WorldOptions {
  RunCommandOptions run;
  world_node::WorldNodeOptions node;
  bool undock = false;
  std::string out;
  std::vector<std::string> child;  // X,Y,YAW alone; ID:X,Y,YAW per child of a team
  int children = 0;                // 0: one child alone
  std::string retrieve, deploy, policy = "fifo";
};

bool MakeOutDir(const std::string& out) { return PrepareOutDir(out, "mdock world"); }

// `--children N`: the team's world, with `mdock child --id i` per child and `mdock mother`.
int RunTeamWorld(const WorldOptions& o) {
  if (o.undock) {
    std::cerr << "mdock world: --undock is for one child; a team's children are put down with "
                 "--deploy\n";
    return 2;
  }
  TeamCommandOptions t;
  t.config = o.run.config;
  t.mode = o.run.mode;
  t.profile = o.run.profile;
  t.seed = o.run.seed;
  t.max_time_s = o.run.max_time_s;
  t.children = o.children;
  t.child = o.child;
  t.retrieve = o.retrieve;
  t.deploy = o.deploy;
  t.policy = o.policy;
  auto prepared = PrepareTeam(t, "world");
  if (!prepared || !MakeOutDir(o.out)) return 2;
  const std::string domain = transport::CheckDomain();
  if (!domain.empty()) {
    std::cerr << "mdock world: " << domain << "\n";
    return 2;
  }
  world_node::WorldNodeOptions node = o.node;
  node.record = !o.out.empty() && !node.serve;
  // Serving, each mission's summary as it ends (a JSON line with --json).
  const bool json = o.run.json;
  const auto on_mission = [json](const sim::TeamOptions& team,
                                 const world_node::TeamWorldNodeResult& r) {
    if (json) {
      nlohmann::json j = sim::TeamSummaryJson(team, r.summary);
      j["mission_id"] = r.transport.docking_id;
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("mission %u\n%s", r.transport.docking_id,
                  sim::FormatTeamSummary(team, r.summary).c_str());
    }
    std::fflush(stdout);
  };
  const world_node::TeamWorldNodeResult result =
      world_node::RunTeamWorldNode(prepared->world, prepared->team, node, on_mission);
  using world_node::WorldNodeEnd;
  if (node.serve)
    return result.end == WorldNodeEnd::kInterrupted ||
                   result.end == WorldNodeEnd::kInterruptedWaiting
               ? 0
               : 1;
  if (result.end == WorldNodeEnd::kRobotsRefused) return 2;
  if (result.end != WorldNodeEnd::kJudged && result.end != WorldNodeEnd::kInterrupted) return 1;
  int code = result.summary.success ? 0 : 3;
  if (!o.out.empty()) {
    if (ReportOutputs(
            sim::WriteTeamOutputsAndPlots(o.out, prepared->team, result.summary, result.record),
            "mdock world") != 0) {
      code = 1;
    }
  }
  const world_node::TransportCounts& tc = result.transport;
  if (o.run.json) {
    nlohmann::json j = sim::TeamSummaryJson(prepared->team, result.summary);
    j["realtime_factor"] = tc.wall_s > 0 ? result.simulated_s / tc.wall_s : 0.0;
    j["transport"] = world_node::TransportJson(tc);
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s", sim::FormatTeamSummary(prepared->team, result.summary).c_str());
    if (!o.out.empty()) std::printf("  outputs           %s\n", o.out.c_str());
    std::printf("  transport         %llu images (%.1f MB/s), %llu late steps\n",
                static_cast<unsigned long long>(tc.images_published),
                tc.wall_s > 0 ? static_cast<double>(tc.image_bytes) / tc.wall_s / 1e6 : 0.0,
                static_cast<unsigned long long>(tc.late_steps));
  }
  std::fflush(stdout);
  return result.end == WorldNodeEnd::kInterrupted ? 1 : code;
}

int RunWorld(WorldOptions o) {
  if (o.children > 0 && o.run.room_moved_out_m > 0.0) {
    std::cerr << "mdock world: --room-moved-out is a single child's (the repeatability "
                 "experiment's range grade), not a team's\n";
    return 2;
  }
  if (o.children > 0) return RunTeamWorld(o);
  if (o.node.serve) {
    std::cerr << "mdock world: --serve is a team's (give --children N); a child alone docks "
                 "when the world starts it\n";
    return 2;
  }
  if (!o.retrieve.empty() || !o.deploy.empty()) {
    std::cerr << "mdock world: --retrieve and --deploy are a team's: give --children N\n";
    return 2;
  }
  if (o.child.size() > 1) {
    std::cerr << "mdock world: --child given " << o.child.size()
              << " times for one child (a team's: --children N --child=ID:X,Y,YAW)\n";
    return 2;
  }
  if (!o.child.empty()) o.run.child = o.child.front();
  auto run = PrepareRun(o.run, "world");
  if (!run || !MakeOutDir(o.out)) return 2;
  const std::string domain = transport::CheckDomain();
  if (!domain.empty()) {
    std::cerr << "mdock world: " << domain << "\n";
    return 2;
  }
  run->options.undock = o.undock;
  world_node::WorldNodeOptions node = o.node;
  node.record = !o.out.empty();
  const world_node::WorldNodeResult result =
      world_node::RunWorldNode(run->world, run->options, node);
  using world_node::WorldNodeEnd;
  if (result.end == WorldNodeEnd::kRobotsRefused) return 2;
  if (result.end != WorldNodeEnd::kJudged && result.end != WorldNodeEnd::kInterrupted) return 1;
  const world_node::TransportCounts& t = result.transport;
  const nlohmann::json extra = {
      {"realtime_factor", t.wall_s > 0 ? result.simulated_s / t.wall_s : 0.0},
      {"transport", world_node::TransportJson(t)}};
  const int code = ReportRun(o.run, *run, result.summary, result.record, o.out, extra, "world");
  if (!o.run.json) {
    std::printf("  transport         %llu images (%.1f MB/s), %llu late steps\n",
                static_cast<unsigned long long>(t.images_published),
                t.wall_s > 0 ? static_cast<double>(t.image_bytes) / t.wall_s / 1e6 : 0.0,
                static_cast<unsigned long long>(t.late_steps));
  }
  std::fflush(stdout);
  return result.end == WorldNodeEnd::kInterrupted || code == 1 ? 1 : code;
}

}  // namespace

void AddWorldCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("world",
                                 "Run the simulated world as its own process over DDS (with `mdock "
                                 "child` and `mdock mother`)");
  auto o = std::make_shared<WorldOptions>();
  AddRunOptions(cmd, o->run);
  // --child once for one child, or once per child of a team (ID:X,Y,YAW).
  cmd->remove_option(cmd->get_option("--child"));
  cmd->add_option("--child", o->child,
                  "X,Y,YAW: the child's start in the mother's frame (m, m, deg); with --children, "
                  "ID:X,Y,YAW per child (the others drawn from --seed)")
      ->allow_extra_args(false);
  cmd->add_option("--children", o->children,
                  "A team of N children (ids 1..N), one `mdock child --id i` each, and `mdock "
                  "mother`, judged as `mdock team`")
      ->check(CLI::Range(1, control::kMaxTeamChildren));
  cmd->add_option("--retrieve", o->retrieve,
                  "With --children: children to dock and stow, IDS or all (default: all, unless "
                  "--deploy)");
  cmd->add_option("--deploy", o->deploy,
                  "With --children: children to put down, IDS or all; they start in the capsules");
  cmd->add_option("--policy", o->policy,
                  "With --children: whom the mother grants next: fifo, nearest or priority");
  cmd->add_option("--namespace", o->node.ns,
                  "Prefix of every topic (as a ROS 2 namespace), e.g. robots/a");
  cmd->add_option("--wait", o->node.wait_s,
                  "Seconds to wait for the child and the mother to appear")
      ->check(FiniteInRange(0.1, 3600.0));
  cmd->add_option(
         "--command-timeout", o->node.command_timeout_s,
         "A robot's velocity command older than this many seconds is replaced by zero (its "
         "motor driver's watchdog)")
      ->check(FiniteInRange(0.01, 10.0));
  cmd->add_option(
      "--out", o->out,
      "Write trajectory/features/states/events CSV, summary.json and plots here (as simulate)");
  cmd->add_flag(
      "--undock", o->undock,
      "After docking, ask to undock (platform state's undock_request): lower and reverse out");
  cmd->add_flag("--serve", o->node.serve,
                "With --children: simulate and wait for the missions from `mdock request` (the "
                "mother's actions), one after another, until SIGINT; --deploy IDS only says "
                "which children start in the capsules");
  cmd->callback([o, &exit_code] { exit_code = RunWorld(*o); });
}

}  // namespace mdock::app
