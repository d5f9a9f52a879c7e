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

// Keys: experiment "team", seed, profile, policy, trials_per_size, sizes [{children,
// missions, team: {missions_done, children, children_stowed, child_rate, wilson_low,
// wilson_high, collisions, mean_time_s, mean_wait_s, failures}, baseline: {...},
// both_done, team_mean_time_s, baseline_mean_time_s, time_ratio}], realtime_factor.
nlohmann::ordered_json SummarizeTeamExperiment(const std::vector<TeamTrialRow>& rows,
                                               const TeamExperimentOptions& options);

// report.md: the command and the tables.
std::string FormatTeamReport(const nlohmann::ordered_json& summary, const std::string& command);

}  // namespace mdock::experiments
