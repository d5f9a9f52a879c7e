#include "team_options.hpp"

#include <cstdlib>
#include <iostream>

#include "mode_option.hpp"
#include "run_options.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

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

}  // namespace

std::optional<PreparedTeam> PrepareTeam(const TeamCommandOptions& o, const char* command) {
  auto world = LoadWorldOrReport(o.config, command);
  if (!world) return std::nullopt;
  PreparedTeam p{*world, {}};
  sim::TeamOptions& team = p.team;
  team.mode = ParseMode(o.mode);
  team.seed = o.seed;
  team.profile = o.profile;
  team.max_time_s = o.max_time_s;
  team.sequential = o.sequential;
  std::string error;
  if (!world->profiles.count(o.profile)) {
    error = "--profile: '" + o.profile + "' is not a profile of the world (it has " +
            world->ProfileNames() + ")";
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
    std::cerr << "mdock " << command << ": " << error << "\n";
    return std::nullopt;
  }
  return p;
}

}  // namespace mdock::app
