#include "mdock/experiments/experiment_outputs.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mdock/geometry/precision.hpp"
#include "mdock/sim/plot_script.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::experiments {

namespace {

namespace fs = std::filesystem;

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
}

// The runs/<index> directories of a shard, copied into out_dir/runs; their indices.
std::vector<int> CopyRuns(const std::string& dir, const std::string& out_dir) {
  std::vector<int> recorded;
  const fs::path runs = fs::path(dir) / "runs";
  if (!fs::exists(runs)) return recorded;
  fs::create_directories(fs::path(out_dir) / "runs");
  for (const auto& entry : fs::directory_iterator(runs)) {
    const std::string name = entry.path().filename().string();
    int index = -1;
    const char* last = name.data() + name.size();
    const auto [end, err] = std::from_chars(name.data(), last, index);
    if (err != std::errc() || end != last || index < 0) {
      throw std::runtime_error(entry.path().string() + ": not a trial's run directory");
    }
    fs::copy(entry.path(), fs::path(out_dir) / "runs" / name,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    recorded.push_back(index);
  }
  return recorded;
}

}  // namespace

PrecisionBounds BoundsFor(const sim::WorldConfig& world, const control::Calibration& calibration) {
  config::SystemConfig system = world.system;
  system.docking.criterion_su_px = static_cast<int>(std::lround(calibration.seu_px));
  system.docking.criterion_distance_cm = calibration.criterion_distance_m * 100.0;
  const geometry::PrecisionReport r = geometry::AnalysePrecision(system.precision_inputs());
  return {r.dxe_bound_cm, r.dalpha_bound_rad * 180.0 / util::kPi, r.eq8_lhs_cm, r.eq8_rhs_cm};
}

bool ParseShard(const std::string& text, int* index, int* count) {
  if (text.empty()) {
    *index = 0;
    *count = 1;
    return true;
  }
  int i = -1, n = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> n) || slash != '/' || !in.eof() || n < 1 || i < 0 || i >= n)
    return false;
  *index = i;
  *count = n;
  return true;
}

sim::OutputsWritten WriteExperimentOutputs(const std::string& dir,
                                           const std::vector<TrialRow>& rows,
                                           const nlohmann::ordered_json& summary,
                                           const std::string& command_line) {
  try {
    WriteFile(fs::path(dir) / "trials.csv", FormatTrialCsv(rows));
    WriteFile(fs::path(dir) / "summary.json", summary.dump(2) + "\n");
    WriteFile(fs::path(dir) / "report.md", FormatReport(summary, command_line));
  } catch (const std::exception& e) {
    return {e.what(), ""};
  }
  return sim::PlotOutputs(sim::PlotScriptPath("plot_experiment.py", "MDOCK_EXPERIMENT_PLOT_SCRIPT"),
                          dir, "tables");
}

sim::OutputsWritten WriteTeamExperimentOutputs(const std::string& dir,
                                               const std::vector<TeamTrialRow>& rows,
                                               const nlohmann::ordered_json& summary,
                                               const std::string& command_line) {
  try {
    WriteFile(fs::path(dir) / "trials.csv", FormatTeamTrialCsv(rows));
    WriteFile(fs::path(dir) / "summary.json", summary.dump(2) + "\n");
    WriteFile(fs::path(dir) / "report.md", FormatTeamReport(summary, command_line));
  } catch (const std::exception& e) {
    return {e.what(), ""};
  }
  return sim::PlotOutputs(sim::PlotScriptPath("plot_team.py", "MDOCK_TEAM_PLOT_SCRIPT"), dir,
                          "tables");
}

nlohmann::json ReadShardSummary(const std::string& dir) {
  const std::string path = (fs::path(dir) / "summary.json").string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(path + ": not valid JSON");
  }
}

ShardSet ReadShards(const std::vector<std::string>& dirs, const std::string& out_dir) {
  ShardSet set;
  std::set<int> seen;
  for (const std::string& dir : dirs) {
    const nlohmann::json s = ReadShardSummary(dir);
    if (set.first_summary.is_null()) {
      set.first_summary = s;
    } else {
      for (const char* key : {"experiment", "seed", "profile", "planned_trials", "trials_option",
                              "config", "calibration"}) {
        if (s.value(key, nlohmann::json()) != set.first_summary.value(key, nlohmann::json())) {
          throw std::runtime_error((fs::path(dir) / "summary.json").string() + ": another " + key +
                                   " than " + dirs.front() + "'s");
        }
      }
    }
    for (const TrialRow& r : ReadTrialCsv((fs::path(dir) / "trials.csv").string())) {
      if (!seen.insert(r.index).second) {
        throw std::runtime_error(dir + "/trials.csv: trial " + std::to_string(r.index) +
                                 " is also in another shard");
      }
      set.rows.push_back(r);
    }
    for (int index : CopyRuns(dir, out_dir)) set.recorded.push_back(index);
  }
  std::sort(set.rows.begin(), set.rows.end(),
            [](const TrialRow& x, const TrialRow& y) { return x.index < y.index; });
  std::sort(set.recorded.begin(), set.recorded.end());
  return set;
}

std::string CheckComplete(const std::vector<TrialRow>& rows, int planned_trials) {
  if (planned_trials == static_cast<int>(rows.size())) return "";
  int missing = 0;
  while (missing < static_cast<int>(rows.size()) && rows[missing].index == missing) ++missing;
  return std::to_string(rows.size()) + " of " + std::to_string(planned_trials) +
         " planned trials (trial " + std::to_string(missing) + " is missing); merge every shard";
}

}  // namespace mdock::experiments
