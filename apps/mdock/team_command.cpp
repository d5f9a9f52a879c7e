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
#include "run_options.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

struct TeamCommandOptions {
  std::string config, calibration, mode = "coordinated", profile = "realistic";
  std::string retrieve, deploy, policy = "fifo", out, video;
  int children = 3;
  std::vector<std::string> child;
  std::uint64_t seed = 1;
  double max_time_s = 0.0;
  bool sequential = false, json = false;
};

// "all" or "1,3": the ids as a mask over the team's ids. An id not in the team is an error.
bool ParseIds(const std::string& text, std::uint32_t team_mask, const char* option,
              std::uint32_t* mask, std::string* error) {
  *mask = 0;
  if (text == "all") {
    *mask = team_mask;
    return true;
  }
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    char* end = nullptr;
    const long id = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || end != item.c_str() + item.size() || id < 1 ||
        id > control::kMaxTeamChildren) {
      *error = std::string(option) + ": '" + item + "' is not a child id (1.." +
               std::to_string(control::kMaxTeamChildren) + ") or 'all'";
      return false;
    }
    if (!(team_mask & (1u << (id - 1)))) {
      *error = std::string(option) + ": child " + item + " is not in the team";
      return false;
    }
    *mask |= 1u << (id - 1);
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

// The team: --child=ID:X,Y,YAW where given, the rest of 1..N drawn from the seed; the
// children to deploy start in the capsules, in id order.
bool BuildTeam(const TeamCommandOptions& o, const sim::WorldConfig& world, sim::TeamOptions& team,
               std::string* error) {
  std::vector<sim::TeamChildStart> given;
  std::uint32_t given_mask = 0;
  for (const std::string& text : o.child) {
    const std::size_t colon = text.find(':');
    sim::TeamChildStart c;
    char* end = nullptr;
    const std::string id_text = colon == std::string::npos ? "" : text.substr(0, colon);
    const long id = std::strtol(id_text.c_str(), &end, 10);
    if (id_text.empty() || end != id_text.c_str() + id_text.size() || id < 1 || id > o.children) {
      *error = "--child " + text + ": expected ID:X,Y,YAW with ID in 1.." +
               std::to_string(o.children) + " (--children)";
      return false;
    }
    c.id = static_cast<std::uint32_t>(id);
    if (given_mask & (1u << (id - 1))) {
      *error = "--child " + text + ": child " + id_text + " given twice";
      return false;
    }
    given_mask |= 1u << (id - 1);
    if (!ParsePose(text.substr(colon + 1), c.start_M, *error)) return false;
    given.push_back(c);
  }
  const std::vector<sim::TeamChildStart> drawn =
      sim::RandomTeamStarts(world, o.children, o.seed, 0.3, 2.0);
  const std::uint32_t team_mask = (1u << o.children) - 1u;
  std::uint32_t deploy = 0, retrieve = 0;
  if (!o.deploy.empty() && !ParseIds(o.deploy, team_mask, "--deploy", &deploy, error)) return false;
  if (!o.retrieve.empty() && !ParseIds(o.retrieve, team_mask, "--retrieve", &retrieve, error)) {
    return false;
  }
  if (o.retrieve == "all") retrieve &= ~deploy;
  if (o.retrieve.empty()) retrieve = o.deploy.empty() ? team_mask : 0;
  team.mission.retrieve_mask = retrieve;
  team.mission.deploy_mask = deploy;
  int capsule = 0;
  for (int id = 1; id <= o.children; ++id) {
    sim::TeamChildStart c;
    c.id = static_cast<std::uint32_t>(id);
    bool found = false;
    for (const sim::TeamChildStart& g : given) {
      if (g.id == c.id) {
        c = g;
        found = true;
      }
    }
    if (!found) {
      for (const sim::TeamChildStart& d : drawn) {
        if (d.id == c.id) c.start_M = d.start_M;
      }
    }
    if (deploy & (1u << (id - 1))) c.capsule = capsule++;
    team.children.push_back(c);
  }
  return true;
}

int Team(const TeamCommandOptions& o) {
  auto world = LoadWorldOrReport(o.config, "team");
  if (!world) return 2;
  sim::TeamOptions team;
  team.mode = ParseMode(o.mode);
  team.seed = o.seed;
  team.profile = o.profile;
  team.max_time_s = o.max_time_s;
  team.sequential = o.sequential;
  std::string error;
  if (!world->profiles.count(o.profile)) {
    error = "--profile: '" + o.profile + "' is not a profile of the world";
  } else if (!control::GrantPolicyFromString(o.policy, &team.mission.policy)) {
    error = "--policy: '" + o.policy + "' is not fifo, nearest or priority";
  } else if (o.children > world->world.station.capsules) {
    error = "--children " + std::to_string(o.children) + ": more children than the mother's " +
            std::to_string(world->world.station.capsules) + " capsules (world.station.capsules)";
  } else if (BuildTeam(o, *world, team, &error)) {
    const std::vector<std::string> problems = sim::CheckTeam(*world, team);
    if (!problems.empty()) error = problems.front();
  }
  if (!error.empty()) {
    std::cerr << "mdock team: " << error << "\n";
    return 2;
  }
  const auto calibration = LoadCalibrationOrReport(*world, o.config, o.calibration, "team");
  if (!calibration) return 2;
  std::error_code ec;
  if (!o.out.empty() && !std::filesystem::create_directories(o.out, ec) && ec) {
    std::cerr << "mdock team: --out " << o.out << ": cannot create the directory: " << ec.message()
              << "\n";
    return 2;
  }
  sim::TeamVideo video(*world, static_cast<int>(team.children.size()));
  if (!o.video.empty() && !video.Open(o.video)) {
    std::cerr << "mdock team: " << video.error() << "\n";
    return 2;
  }
  sim::TeamRecord record;
  sim::TeamSummary summary;
  try {
    summary = sim::RunTeam(
        *world, *calibration, team, o.out.empty() ? nullptr : &record,
        o.video.empty() ? sim::TeamFrameObserver()
                        : [&](const sim::TeamFrameView& f) { video.Observe(f); });
  } catch (const std::exception& e) {
    std::cerr << "mdock team: " << e.what() << "\n";
    return 1;
  }
  video.Close();
  int code = summary.success ? 0 : 3;
  if (!o.out.empty()) {
    const std::string problem = sim::WriteTeamOutputsAndPlots(o.out, team, summary, record);
    if (!problem.empty()) {
      std::cerr << "mdock team: " << problem << "\n";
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
  cmd->add_option("--seed", o->seed, "Seed of every random draw, the drawn starts included");
  cmd->add_option("--profile", o->profile, "Noise profile from the world file: realistic or ideal");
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
