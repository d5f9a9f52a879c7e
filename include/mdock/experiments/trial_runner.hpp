// Runs an experiment's trials on a pool of threads. Each trial is a whole docking with its
// own seed, so the results are the same whatever the number of threads.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mdock/control/calibration.hpp"
#include "mdock/experiments/experiment_plan.hpp"
#include "mdock/experiments/trial_table.hpp"

namespace mdock::experiments {

struct RunProgress {
  int done = 0;
  int total = 0;
  int successes = 0;
  double elapsed_s = 0.0;
};

struct RunnerOptions {
  int jobs = 1;
  int shard_index = 0;  // run only the trials whose index % shard_count == shard_index
  int shard_count = 1;
  std::string
      records_dir;  // trials with record set write their run files to records_dir/runs/<index>
  std::function<void(const RunProgress&)>
      on_progress;  // called from the worker threads, serialised
};

// The rows of the trials this shard runs, in index order. Throws std::runtime_error when a
// record cannot be written.
std::vector<TrialRow> RunTrials(const sim::WorldConfig& config,
                                const control::Calibration& calibration, Experiment experiment,
                                const std::vector<TrialSpec>& trials, const RunnerOptions& options);

}  // namespace mdock::experiments
