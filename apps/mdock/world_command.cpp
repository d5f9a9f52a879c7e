// mdock world: the simulated world as its own process over DDS (world_node::RunWorldNode),
// judged as `mdock simulate` judges a run.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/world_node/world_node.hpp"
#include "option_checks.hpp"
#include "run_options.hpp"

namespace mdock::app {

namespace {

struct WorldOptions {
  RunCommandOptions run;
  world_node::WorldNodeOptions node;
  bool undock = false;
  std::string out;
};

int RunWorld(const WorldOptions& o) {
  auto run = PrepareRun(o.run, "world");
  std::error_code ec;
  if (!run || (!o.out.empty() && !std::filesystem::create_directories(o.out, ec) && ec)) {
    if (ec)
      std::cerr << "mdock world: --out " << o.out
                << ": cannot create the directory: " << ec.message() << "\n";
    return 2;
  }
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
  cmd->callback([o, &exit_code] { exit_code = RunWorld(*o); });
}

}  // namespace mdock::app
