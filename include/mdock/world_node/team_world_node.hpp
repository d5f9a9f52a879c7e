// The team's simulated world as its own DDS process (`mdock world --children N`): it
// renders every child's camera and publishes it with that child's odometry, platform
// reading and proximity ring on the child's namespace (child_<id>/...), gives the mother
// her mission, heading, platform and ring, moves every robot by the commands it receives
// from the `mdock child --id i` processes and `mdock mother`, and judges the mission with
// the same sim::TeamWorld as `mdock team`. Phases: wait for the robots, hand the mother
// her mission, run the steps in real time, drain their last reports, summarise.
#pragma once

#include <functional>

#include "mdock/sim/team_run.hpp"
#include "mdock/sim/world_config.hpp"
#include "mdock/world_node/world_node.hpp"

namespace mdock::world_node {

struct TeamWorldNodeResult {
  WorldNodeEnd end = WorldNodeEnd::kJudged;
  sim::TeamSummary summary;
  double simulated_s = 0.0;
  sim::TeamRecord record;  // with options.record
  TransportCounts transport;
};

// The options must have passed sim::CheckTeam, and not be sequential (the baseline is the
// in-process simulator's). What went wrong is on stderr in one line. Install
// transport::InstallStopSignals first.
// Without node_options.serve the world starts its mission itself: a retrieve only or a
// deploy only through the mother's action (mother/retrieve, mother/deploy), a mixed one on
// mother/mission; either way it adopts the mission she announces (mother/mission/active).
// With serve it waits for the missions the mother takes up from `mdock request`, judges
// each, hands it to on_mission (the options as that mission ran), and goes on from where
// the bodies are until a stop signal.
using TeamMissionReport =
    std::function<void(const sim::TeamOptions& mission, const TeamWorldNodeResult& result)>;
TeamWorldNodeResult RunTeamWorldNode(const sim::WorldConfig& config, const sim::TeamOptions& team,
                                     const WorldNodeOptions& node_options,
                                     const TeamMissionReport& on_mission = nullptr);

}  // namespace mdock::world_node
