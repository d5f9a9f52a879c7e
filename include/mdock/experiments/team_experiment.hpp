// `mdock experiment team`: missions of N = 1, 2, 3 children from random seeded starts, each
// run twice from the same starts and seed: as a team (the queue, sim::RunTeam) and as the
// one-after-another baseline (each child starts when the one before is stowed). Success per
// child with Wilson intervals, mission and waiting times, and the team's time against the
// baseline's on the missions both completed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mdock/control/calibration.hpp"
#include "mdock/sim/team_run.hpp"

namespace mdock::experiments {

struct TeamExperimentOptions {
  std::vector<int> sizes{1, 2, 3};
  int trials = 30;  // missions per size
  std::uint64_t seed = 1;
  std::string profile = "realistic";
  control::GrantPolicy policy = control::GrantPolicy::kFifo;
  // The children start this far from the mother's footprint (clearance, m).
  double min_clearance_m = 0.3;
  double max_clearance_m = 2.0;
  int jobs = 1;
  // Run only the missions whose number (size by size, index within) % shard_count ==
  // shard_index; a merge of every shard gives the whole run's table and summary.
  int shard_index = 0;
  int shard_count = 1;
};

// One mission, run as a team or as the baseline.
struct TeamTrialRow {
  int index = 0;  // within its size
  int children = 0;
  bool sequential = false;
  std::uint64_t seed = 0;
  bool success = false;
  std::string failure;
  double time_s = 0.0;
  int stowed = 0;
  int collisions = 0;
  double mean_wait_s = 0.0;
  double mother_rotation_rad = 0.0;
  double wall_time_s = 0.0;  // not part of the result
};

// The seed and the starts of mission `index` of size n.
std::uint64_t TeamTrialSeed(std::uint64_t seed, int n, int index);

// Every mission of every size, both ways, on `jobs` threads; rows ordered by size, index,
// then team before baseline. on_done (may be null) after each mission.
std::vector<TeamTrialRow> RunTeamExperiment(
    const sim::WorldConfig& world, const control::Calibration& calibration,
    const TeamExperimentOptions& options, const std::function<void(int done, int total)>& on_done);

// trials.csv (fixed formatting, the same bytes for the same rows; no wall times).
std::string FormatTeamTrialCsv(const std::vector<TeamTrialRow>& rows);
// Its rows back; throws std::runtime_error naming source_name and the line.
std::vector<TeamTrialRow> ParseTeamTrialCsv(const std::string& text,
                                            const std::string& source_name);

// The shards of one team experiment read back (their trials.csv and summary.json): the
// rows in order, the options they ran with, and their simulated and wall seconds. Throws
// std::runtime_error naming the file: unreadable, another experiment or other options
// than the first shard's, a mission in two shards, a mission missing.
struct TeamShards {
  std::vector<TeamTrialRow> rows;
  TeamExperimentOptions options;
  double simulated_s = 0.0, wall_s = 0.0;
};
TeamShards ReadTeamShards(const std::vector<std::string>& dirs);

// Keys: experiment "team", seed, profile, policy, trials_per_size, sizes [{children,
// missions, team: {missions_done, children, children_stowed, child_rate, wilson_low,
// wilson_high, collisions, mean_time_s, mean_wait_s, failures}, baseline: {...},
// both_done, team_mean_time_s, baseline_mean_time_s, time_ratio}], realtime_factor.
// Rows ordered by size, index, then team before baseline. realtime_factor < 0: from the
// rows' wall times.
nlohmann::ordered_json SummarizeTeamExperiment(const std::vector<TeamTrialRow>& rows,
                                               const TeamExperimentOptions& options,
                                               double realtime_factor = -1.0);

// report.md: the command and the tables.
std::string FormatTeamReport(const nlohmann::ordered_json& summary, const std::string& command);

}  // namespace mdock::experiments
