// The mother robot as a DDS process: the child's features are taken on DDS's receive
// thread the moment they arrive (their one-way latency is measured there), and
// robot::MotherRobot::Step runs at the camera rate; her turn goes to mother/cmd_vel, her
// platform command to mother/platform/command, her task state to the world. She runs until
// SIGINT or SIGTERM, and on every exit commands zero and holds the platform. Given a team's
// mission (mother/mission) she serves its children instead, each on its own namespace
// (child_<id>/features), with robot::StationRobot: her grant and waits go to
// mother/status, her capsules and records to mother/station/state. Her proximity ring
// (mother/proximity) holds her turn in both.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/calibration.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/control/station_task.hpp"
#include "mdock/robot/robot_config.hpp"

namespace mdock::transport {

struct MotherNodeOptions {
  std::string ns;
  std::string log_name = "mdock mother";
  int capsules = 3;  // her storing capsules (world.station.capsules), for a team's mission
};

struct MotherNodeReport {
  control::MotherState state = control::MotherState::kLinking;
  // The features messages, over her lifetime; each taken from DDS is exactly one of:
  // messages_taken == superseded + pending + accepted + rejected + dropped_at_restart.
  std::uint32_t messages_taken = 0;  // taken from DDS, well formed and hers
  std::uint32_t superseded = 0;      // overwritten by a newer one before her step read it
  std::uint32_t pending = 0;         // taken, not yet read by a step when she stopped (0 or 1)
  std::uint64_t accepted = 0, rejected = 0;  // by her machine (rejected: duplicate or late)
  std::uint64_t dropped_at_restart = 0;      // read in the step a new docking restarted her
  std::uint32_t malformed = 0, take_errors = 0;
  std::vector<double> latency_ms;  // write to take, per message (the first 65536)
  // A team's: features messages from children on their own namespaces, the last mission
  // (0 none) and where her station ended.
  std::uint32_t team_messages_taken = 0;
  // Each exactly one of: team_messages_taken == team_superseded + team_cleared +
  // team_pending + team_stepped (read by a step of her station, which refuses one no newer
  // than that child's last by its sequence number).
  std::uint32_t team_superseded = 0;  // overwritten by a newer one before a step read it
  std::uint32_t team_cleared = 0;     // unread when a mission began (its inbox cleared)
  std::uint32_t team_pending = 0;     // unread when she stopped
  std::uint32_t team_stepped = 0;
  std::uint32_t mission_id = 0;
  control::StationState station_state = control::StationState::kIdle;
  std::uint64_t bad_messages = 0;  // a proximity scan or mission she could not read
};

// Runs until a stop signal (transport::InstallStopSignals first). Returns 0, or 1 after a
// DDS error (logged in one line). Throws std::invalid_argument for a configuration the
// robot refuses, before anything starts.
int RunMotherNode(const robot::RobotConfig& config, const control::Calibration& calibration,
                  control::DockingMode mode, const MotherNodeOptions& options,
                  MotherNodeReport* report);

}  // namespace mdock::transport
