// A run's records and summary as files: trajectory.csv, features.csv, states.csv,
// events.csv and summary.json (the formats tools/plot_run.py reads).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/plot_script.hpp"

namespace mdock::sim {

// The summary object of `mdock simulate --json` and summary.json.
nlohmann::json SummaryJson(const WorldConfig& config, const RunOptions& options,
                           const RunSummary& summary);

// Writes the four CSV files and summary.json into dir (created if missing). Throws
// std::runtime_error naming the file that cannot be written.
void WriteRunOutputs(const std::string& dir, const WorldConfig& config, const RunOptions& options,
                     const RunSummary& summary, const RunRecord& record);

// WriteRunOutputs, then the plots (tools/plot_run.py): a file not written is the error, a
// plot that failed the warning (one line each).
OutputsWritten WriteRunOutputsAndPlots(const std::string& dir, const WorldConfig& config,
                                       const RunOptions& options, const RunSummary& summary,
                                       const RunRecord& record);

// The human-readable summary `mdock simulate` prints (and `mdock world` without --json).
std::string FormatRunSummary(const RunOptions& options, const RunSummary& summary);

}  // namespace mdock::sim
