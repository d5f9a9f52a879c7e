// An experiment's summary (the `--json` object and summary.json) and its report.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mdock/experiments/trial_table.hpp"

namespace mdock::experiments {

// Section 3.4's bounds for the world (eqs. 12, 16, 8), to compare the measured offsets with.
struct PrecisionBounds {
  double dxe_cm = 0.0;
  double dalpha_deg = 0.0;
  double eq8_lhs_cm = 0.0;
  double eq8_rhs_cm = 0.0;
};

// The 95 % Wilson score interval of a success rate (z = 1.96); [0, 1] for no trials.
void WilsonInterval(int successes, int trials, double* low, double* high);

// Summary keys: experiment, seed, profile, trials, successes, success_rate, mean_time_s,
// failures {cause: count}; repeatability: grades [{distance_m, trials, successes, rate,
// wilson_low, wilson_high, mean_time_s, failures}]; comparison: locations [{location,
// bearing_deg, trials, coordinated_successes, independent_successes,
// coordinated_mean_time_s, independent_mean_time_s, coordinated_mean_path_m,
// independent_mean_path_m}], coordinated_faster_locations, trajectory_runs; precision:
// bounds, dxe_cm and dalpha_deg {n, mean, std, max_abs, p95_abs}, fraction_inside_dxe,
// fraction_inside_dalpha, fraction_inside_both, fraction_eq8; trajectory, interference: run.
// Means of times and paths are over the successful trials.
nlohmann::ordered_json SummarizeExperiment(const std::string& experiment,
                                           const std::vector<TrialRow>& rows,
                                           const PrecisionBounds& bounds, std::uint64_t seed,
                                           const std::string& profile,
                                           const std::vector<int>& recorded_indices);

// report.md: the command, the tables of the summary, the plots.
std::string FormatReport(const nlohmann::ordered_json& summary, const std::string& command_line);

}  // namespace mdock::experiments
