// What an experiment (or a merge of its shards) leaves under --out: trials.csv,
// summary.json, report.md and the plots; and what a merge needs to read shards back.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mdock/control/calibration.hpp"
#include "mdock/experiments/experiment_report.hpp"
#include "mdock/experiments/team_experiment.hpp"
#include "mdock/experiments/trial_table.hpp"
#include "mdock/sim/plot_script.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::experiments {

// Section 3.4's bounds (eqs. 12, 16, 8) for the world with this calibration's de and seu.
PrecisionBounds BoundsFor(const sim::WorldConfig& world, const control::Calibration& calibration);

// "I/N" with 0 <= I < N ("" is 0/1); false for anything else.
bool ParseShard(const std::string& text, int* index, int* count);

// Writes the four files and runs tools/plot_experiment.py: a file that cannot be written is
// the error, plots that failed the warning (one line each).
// The same for the team experiment: its trials.csv, summary.json and report.md, then
// tools/plot_team.py.
sim::OutputsWritten WriteTeamExperimentOutputs(const std::string& dir,
                                               const std::vector<TeamTrialRow>& rows,
                                               const nlohmann::ordered_json& summary,
                                               const std::string& command_line);

sim::OutputsWritten WriteExperimentOutputs(const std::string& dir,
                                           const std::vector<TrialRow>& rows,
                                           const nlohmann::ordered_json& summary,
                                           const std::string& command_line);

// Shards read back for a merge: every trial of each, in index order, the trials whose runs
// were recorded, and the first shard's summary (its provenance: experiment, seed, profile,
// planned_trials, trials_option, config, calibration).
struct ShardSet {
  std::vector<TrialRow> rows;
  std::vector<int> recorded;
  nlohmann::json first_summary;
};

// Reads the shard directories and copies their runs/ into out_dir/runs. Throws
// std::runtime_error naming the file: a summary missing or not JSON, shards of different
// runs, a trial in two shards, a run directory not named by its trial.
ShardSet ReadShards(const std::vector<std::string>& dirs, const std::string& out_dir);

// A shard directory's summary.json; throws std::runtime_error naming the file when it
// cannot be opened or is not JSON.
nlohmann::json ReadShardSummary(const std::string& dir);

// "" when the rows are exactly the planned trials, else why not (the first missing one).
std::string CheckComplete(const std::vector<TrialRow>& rows, int planned_trials);

}  // namespace mdock::experiments
