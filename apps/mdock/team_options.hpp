// The team's options, shared by `mdock team` and `mdock world --children N`: the starts
// (--child=ID:X,Y,YAW, the rest drawn from the seed), the mission (--retrieve, --deploy,
// --policy) and their checks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mdock/sim/team_run.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::app {

struct TeamCommandOptions {
  std::string config, calibration, mode = "coordinated", profile = "realistic";
  std::string retrieve, deploy, policy = "fifo", out, video;
  int children = 3;
  std::vector<std::string> child;
  std::uint64_t seed = 1;
  double max_time_s = 0.0;
  bool sequential = false, json = false;
};

struct PreparedTeam {
  sim::WorldConfig world;
  sim::TeamOptions team;
};
// Loads the world and builds the team and its mission; prints one line naming the bad
// option (as "mdock COMMAND: ...") and returns nothing when any is wrong.
std::optional<PreparedTeam> PrepareTeam(const TeamCommandOptions& o, const char* command);

}  // namespace mdock::app
