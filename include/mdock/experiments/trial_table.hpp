// One row per trial: the CSV that `mdock experiment` writes and `mdock experiment merge`
// reads back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/experiments/experiment_plan.hpp"

namespace mdock::experiments {

struct TrialRow {
  int index = 0;
  std::uint64_t seed = 0;
  std::string experiment;
  int group = 0;
  double group_value = 0.0;
  control::DockingMode mode = control::DockingMode::kCoordinated;
  std::string profile;
  double start_x_m = 0.0, start_y_m = 0.0, start_yaw_deg = 0.0;
  bool success = false;
  sim::RunFailure failure = sim::RunFailure::kNone;
  double time_s = 0.0;
  double child_path_m = 0.0;
  double mother_rotation_rad = 0.0;
  bool entered_directed = false;
  double final_dxe_cm = 0.0;  // NaN unless entered_directed
  double final_dalpha_deg = 0.0;
  int retries = 0;
  int c4_events = 0;
  int frames = 0;
};

TrialRow MakeRow(Experiment experiment, const TrialSpec& spec, const sim::RunSummary& summary);

// The header line (without the newline).
const char* TrialCsvHeader();

// Fixed formatting: the same rows give the same bytes.
std::string FormatTrialCsv(const std::vector<TrialRow>& rows);

// Throws std::runtime_error naming the file (and line) when it cannot be read or parsed.
std::vector<TrialRow> ReadTrialCsv(const std::string& path);
std::vector<TrialRow> ParseTrialCsv(const std::string& csv_text, const std::string& source_name);

}  // namespace mdock::experiments
