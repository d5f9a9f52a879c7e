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

// states.csv's c_code and m_code: Fig. 14's c_state (1..4) and m_state (1..3) carried on
// along the success path, so that a docking ends at the top of the plot rather than in the
// paper's 0 ("other"): child 5 docked, 6 undocking, 7 undocked; mother 4 lifting,
// 5 holding, 6 lowering, 7 idle (platform down after an undocking). 0 for the rest
// (backing off, repositioning, clearing, waiting, parking, failed).
int ChildStateCode(control::ChildState s);
int MotherStateCode(control::MotherState s);

// The human-readable summary `mdock simulate` prints (and `mdock world` without --json).
std::string FormatRunSummary(const RunOptions& options, const RunSummary& summary);

}  // namespace mdock::sim
