// What a team mission leaves behind: its JSON summary, the text summary, and the files of
// `mdock team --out DIR` (trajectory.csv, states.csv, events.csv, summary.json, the top-down
// trajectory plot and the Gantt chart of every robot's states by tools/plot_team.py).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mdock/sim/plot_script.hpp"
#include "mdock/sim/team_run.hpp"

namespace mdock::sim {

// Keys: success, failure, failure_detail, time_s, children (id, success, failure,
// failure_detail, job, time_s, capsule (1-based, 0 none), path_m, wait_s, final_dxe_cm,
// final_dalpha_deg, retries), mother_rotation_rad, collisions, frames, sweep_hold_s, seed,
// policy, sequential, profile, mode, realtime_factor.
nlohmann::json TeamSummaryJson(const TeamOptions& options, const TeamSummary& summary);

std::string FormatTeamSummary(const TeamOptions& options, const TeamSummary& summary);

// Writes the files and runs the plot script: a file not written is the error, a plot that
// failed the warning (one line each, naming the file or the script).
OutputsWritten WriteTeamOutputsAndPlots(const std::string& dir, const TeamOptions& options,
                                        const TeamSummary& summary, const TeamRecord& record);

}  // namespace mdock::sim
