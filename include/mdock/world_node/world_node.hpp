// The simulated world as its own DDS process (`mdock world`): it renders the child's camera
// and publishes it with the child's odometry and the platform's state, moves the robots by
// the velocity commands it receives from the child and the mother processes, and judges the
// docking with the same sim::DockingWorld as `mdock simulate`. Phases, as Nav2's docking
// server has them: wait for the robots, run the steps in real time, drain their last
// reports, summarise.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::world_node {

struct WorldNodeOptions {
  std::string ns;        // the robots' --namespace
  double wait_s = 30.0;  // for both robots to appear and take up the docking
  double command_timeout_s =
      0.5;              // an older command is replaced by zero (a motor driver's watchdog)
  bool record = false;  // keep the run's records (simulate --out's files)
  std::string log_name = "mdock world";
  // A team's world: simulate and wait for missions from the mother's actions (`mdock
  // request`), one after another in the same world, until a stop signal.
  bool serve = false;
};

enum class WorldNodeEnd : std::uint8_t {
  kJudged,              // the docking was run and judged (summary.success says how it ended)
  kInterrupted,         // a stop signal while running: judged as far as it went ("interrupted")
  kInterruptedWaiting,  // a stop signal while waiting for the robots
  kNoRobots,            // the robots did not appear or take up the docking within wait_s
  kRobotsRefused,       // a robot in another mode, or not linking on a new docking
  kDdsError,
};

struct TransportCounts {
  std::uint32_t docking_id = 0;
  std::uint64_t images_published = 0, image_bytes = 0;
  double wall_s = 0.0;
  std::uint64_t late_steps = 0, stale_child_command_steps = 0, stale_mother_command_steps = 0;
  std::uint32_t mother_rejected_messages = 0;
  std::uint64_t bad_messages = 0;
};

struct WorldNodeResult {
  WorldNodeEnd end = WorldNodeEnd::kJudged;
  sim::RunSummary summary;
  double simulated_s = 0.0;  // the world's time at the end (the judged time and the drain)
  sim::RunRecord record;     // with options.record
  TransportCounts transport;
};

// Runs the docking; what went wrong is on stderr in one line (the robots missing, their
// mode, a DDS error). Install transport::InstallStopSignals first.
WorldNodeResult RunWorldNode(const sim::WorldConfig& config, const sim::RunOptions& options,
                             const WorldNodeOptions& node_options);

// The `transport` object of `mdock world --json`.
nlohmann::json TransportJson(const TransportCounts& t);

}  // namespace mdock::world_node
