// mdock experiment: the paper's section 4 experiments, many seeded dockings each, on a
// thread pool; shards and their merge.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <system_error>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "mdock/experiments/experiment_report.hpp"
#include "mdock/experiments/trial_runner.hpp"
#include "mdock/geometry/precision.hpp"
#include "option_checks.hpp"
#include "mdock/sim/plot_script.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

namespace fs = std::filesystem;
using experiments::TrialRow;

struct ExperimentArgs {
  std::string name;
  std::vector<std::string> inputs;  // merge: the shard directories
  std::string config, calibration, out, shard, profile = "realistic";
  int trials = 0;
  int jobs = 0;
  std::uint64_t seed = 1;
  bool json = false, quiet = false;
};

// "I/N" with 0 <= I < N.
bool ParseShard(const std::string& text, int* index, int* count) {
  if (text.empty()) {
    *index = 0;
    *count = 1;
    return true;
  }
  int i = -1, n = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> n) || slash != '/' || !in.eof() || n < 1 || i < 0 || i >= n) return false;
  *index = i;
  *count = n;
  return true;
}

experiments::PrecisionBounds BoundsFor(const sim::WorldConfig& world,
                                       const control::Calibration& calibration) {
  config::SystemConfig system = world.system;
  system.docking.criterion_su_px = static_cast<int>(std::lround(calibration.seu_px));
  system.docking.criterion_distance_cm = calibration.criterion_distance_m * 100.0;
  const geometry::PrecisionReport r = geometry::AnalysePrecision(system.precision_inputs());
  return {r.dxe_bound_cm, r.dalpha_bound_rad * 180.0 / M_PI, r.eq8_lhs_cm, r.eq8_rhs_cm};
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
}

// trials.csv, summary.json, report.md and the plots.
int WriteOutputs(const std::string& dir, const std::vector<TrialRow>& rows,
                 const nlohmann::ordered_json& summary, const std::string& command_line) {
  WriteFile(fs::path(dir) / "trials.csv", experiments::FormatTrialCsv(rows));
  WriteFile(fs::path(dir) / "summary.json", summary.dump(2) + "\n");
  WriteFile(fs::path(dir) / "report.md", experiments::FormatReport(summary, command_line));
  const std::string script = sim::PlotScriptPath("plot_experiment.py", "MDOCK_EXPERIMENT_PLOT_SCRIPT");
  if (!sim::RunPlotScript(script, dir)) {
    std::cerr << "mdock experiment: plotting failed (" << script << "); the tables are in " << dir
              << "\n";
    return 1;
  }
  return 0;
}

// What a merge needs to rebuild the run's summary and command: the files and the trial
// count it was planned with.
void AddProvenance(nlohmann::ordered_json& summary, const ExperimentArgs& a, int planned_trials) {
  summary["planned_trials"] = planned_trials;
  summary["trials_option"] = a.trials;
  summary["config"] = a.config;
  summary["calibration"] = a.calibration;
}

std::string CommandLine(const ExperimentArgs& a) {
  std::string c = "mdock experiment " + a.name;
  if (!a.config.empty()) c += " --config " + a.config;
  if (a.trials > 0) c += " --trials " + std::to_string(a.trials);
  c += " --seed " + std::to_string(a.seed);
  if (a.profile != "realistic") c += " --profile " + a.profile;
  if (!a.shard.empty()) c += " --shard " + a.shard;
  if (!a.out.empty()) c += " --out " + a.out;
  return c;
}

// The end of a run and of a merge: the files under --out (when given), then the summary
// (--json) or the report on stdout.
int Finish(const ExperimentArgs& a, const std::string& command_line,
           const std::vector<TrialRow>& rows, const nlohmann::ordered_json& summary,
           const char* command) {
  int code = 0;
  if (!a.out.empty()) {
    try {
      code = WriteOutputs(a.out, rows, summary, command_line);
    } catch (const std::exception& e) {
      std::cerr << command << ": " << e.what() << "\n";
      return 1;
    }
  }
  if (a.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("%s", experiments::FormatReport(summary, command_line).c_str());
  }
  return code;
}

int RunExperiment(const ExperimentArgs& a) {
  experiments::Experiment experiment;
  if (!experiments::ParseExperiment(a.name, &experiment)) {
    std::cerr << "mdock experiment: unknown experiment '" << a.name
              << "' (trajectory, interference, comparison, repeatability, precision, merge)\n";
    return 2;
  }
  int shard_index = 0, shard_count = 1;
  if (!ParseShard(a.shard, &shard_index, &shard_count)) {
    std::cerr << "mdock experiment: --shard: expected I/N with 0 <= I < N, got '" << a.shard << "'\n";
    return 2;
  }
  const auto world = LoadWorldOrReport(a.config, "experiment");
  if (!world) return 2;
  if (!world->profiles.count(a.profile)) {
    std::cerr << "mdock experiment: --profile: '" << a.profile << "' is not a profile of "
              << (a.config.empty() ? "the built-in world" : a.config) << "\n";
    return 2;
  }
  const auto calibration = LoadCalibrationOrReport(*world, a.config, a.calibration, "experiment");
  if (!calibration) return 2;
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) {
      std::cerr << "mdock experiment: --out " << a.out << ": cannot create the directory: "
                << ec.message() << "\n";
      return 2;
    }
  }
  experiments::PlanOptions plan;
  plan.experiment = experiment;
  plan.trials = a.trials;
  plan.seed = a.seed;
  plan.profile = a.profile;
  const std::vector<experiments::TrialSpec> trials = experiments::PlanExperiment(*world, plan);
  for (const experiments::TrialSpec& t : trials) {
    const std::vector<std::string> problems = sim::CheckStartPose(*world, t.options.child_start_M);
    if (!problems.empty()) {
      std::cerr << "mdock experiment: trial " << t.index << " (group " << t.group + 1
                << "): " << problems.front() << "; this world does not allow the experiment\n";
      return 2;
    }
  }

  experiments::RunnerOptions runner;
  runner.jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  runner.shard_index = shard_index;
  runner.shard_count = shard_count;
  runner.records_dir = a.out;
  const bool show_progress = !a.quiet && isatty(STDERR_FILENO);
  if (show_progress) {
    runner.on_progress = [&](const experiments::RunProgress& p) {
      const double left_s = p.done ? p.elapsed_s * (p.total - p.done) / p.done : 0.0;
      std::fprintf(stderr, "\r%s: %d/%d trials, %d docked, %.0f s, about %.0f s left   ",
                   a.name.c_str(), p.done, p.total, p.successes, p.elapsed_s, left_s);
      std::fflush(stderr);
    };
  }
  std::vector<TrialRow> rows;
  try {
    rows = experiments::RunTrials(*world, *calibration, experiment, trials, runner);
  } catch (const std::exception& e) {
    std::cerr << "\nmdock experiment: " << e.what() << "\n";
    return 1;
  }
  if (show_progress) std::fprintf(stderr, "\n");
  // Summarised as written, so that a merge of shards, which reads the CSV back, gives the
  // same summary bit for bit.
  rows = experiments::ParseTrialCsv(experiments::FormatTrialCsv(rows), "trials.csv");
  std::vector<int> recorded;
  for (const experiments::TrialSpec& t : trials) {
    if (t.record && t.index % shard_count == shard_index) recorded.push_back(t.index);
  }
  nlohmann::ordered_json summary = experiments::SummarizeExperiment(
      a.name, rows, BoundsFor(*world, *calibration), a.seed, a.profile, recorded);
  AddProvenance(summary, a, static_cast<int>(trials.size()));
  if (shard_count > 1) summary["shard"] = a.shard;
  return Finish(a, CommandLine(a), rows, summary, "mdock experiment");
}

int Merge(const ExperimentArgs& a) {
  if (a.inputs.empty() || a.out.empty()) {
    std::cerr << "mdock experiment merge: expected DIR... --out DIR\n";
    return 2;
  }
  std::vector<TrialRow> rows;
  std::set<int> seen;
  std::vector<int> recorded;
  std::string name;
  nlohmann::json first;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) {
    std::cerr << "mdock experiment merge: --out " << a.out << ": cannot create the directory: "
              << ec.message() << "\n";
    return 2;
  }
  try {
    for (const std::string& dir : a.inputs) {
      const std::string summary_path = (fs::path(dir) / "summary.json").string();
      std::ifstream in(summary_path);
      if (!in) throw std::runtime_error(summary_path + ": cannot open the file");
      nlohmann::json s;
      try {
        s = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception&) {
        throw std::runtime_error(summary_path + ": not valid JSON");
      }
      if (first.is_null()) {
        first = s;
      } else {
        for (const char* key : {"experiment", "seed", "profile", "planned_trials", "trials_option",
                                "config", "calibration"}) {
          if (s.value(key, nlohmann::json()) != first.value(key, nlohmann::json())) {
            throw std::runtime_error(summary_path + ": another " + key + " than " +
                                     a.inputs.front() + "'s");
          }
        }
      }
      for (const TrialRow& r : experiments::ReadTrialCsv((fs::path(dir) / "trials.csv").string())) {
        if (!seen.insert(r.index).second) {
          throw std::runtime_error(dir + "/trials.csv: trial " + std::to_string(r.index) +
                                   " is also in another shard");
        }
        rows.push_back(r);
      }
      const fs::path runs = fs::path(dir) / "runs";
      if (fs::exists(runs)) {
        fs::create_directories(fs::path(a.out) / "runs");
        for (const auto& entry : fs::directory_iterator(runs)) {
          const std::string run_name = entry.path().filename().string();
          int index = -1;
          const char* last = run_name.data() + run_name.size();
          const auto [end, err] = std::from_chars(run_name.data(), last, index);
          if (err != std::errc() || end != last || index < 0) {
            throw std::runtime_error(entry.path().string() + ": not a trial's run directory");
          }
          fs::copy(entry.path(), fs::path(a.out) / "runs" / run_name,
                   fs::copy_options::recursive | fs::copy_options::overwrite_existing);
          recorded.push_back(index);
        }
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "mdock experiment merge: " << e.what() << "\n";
    return 2;
  }
  std::sort(rows.begin(), rows.end(), [](const TrialRow& x, const TrialRow& y) { return x.index < y.index; });
  std::sort(recorded.begin(), recorded.end());
  // Every planned trial exactly once: a missing shard must not pass for a whole run.
  const int planned = first.value("planned_trials", -1);
  if (planned != static_cast<int>(rows.size())) {
    int missing = 0;
    while (missing < static_cast<int>(rows.size()) && rows[missing].index == missing) ++missing;
    std::cerr << "mdock experiment merge: " << rows.size() << " of " << planned
              << " planned trials (trial " << missing << " is missing); merge every shard\n";
    return 2;
  }
  // The world, calibration and trial count the shards ran with.
  ExperimentArgs as_run = a;
  as_run.name = first.value("experiment", "");
  as_run.seed = first.value("seed", 1ull);
  as_run.profile = first.value("profile", "realistic");
  as_run.trials = first.value("trials_option", 0);
  as_run.config = first.value("config", "");
  as_run.calibration = first.value("calibration", "");
  as_run.shard.clear();
  const auto world = LoadWorldOrReport(as_run.config, "experiment merge");
  if (!world) return 2;
  const auto calibration =
      LoadCalibrationOrReport(*world, as_run.config, as_run.calibration, "experiment merge");
  if (!calibration) return 2;
  nlohmann::ordered_json summary = experiments::SummarizeExperiment(
      as_run.name, rows, BoundsFor(*world, *calibration), as_run.seed, as_run.profile, recorded);
  AddProvenance(summary, as_run, planned);
  return Finish(a, CommandLine(as_run), rows, summary, "mdock experiment merge");
}

}  // namespace

void AddExperimentCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "experiment",
      "Run one of the paper's experiments (trajectory, interference, comparison, repeatability, "
      "precision), or merge shards: experiment merge DIR... --out DIR");
  auto a = std::make_shared<ExperimentArgs>();
  cmd->add_option("name", a->name, "trajectory | interference | comparison | repeatability | precision | merge")
      ->required();
  cmd->add_option("inputs", a->inputs, "merge: the shard output directories");
  cmd->add_option("--config", a->config, "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--calibration", a->calibration, "Calibration file (default: the world file's)");
  cmd->add_option("--trials", a->trials, "Trials per grade / location and mode / in all (default: the paper's)")
      ->check(FiniteInRange(1, 100000));
  cmd->add_option("--jobs", a->jobs, "Threads (default: all cores); results do not depend on it")
      ->check(FiniteInRange(1, 1024));
  cmd->add_option("--seed", a->seed, "Seed of the experiment; each trial's derives from it and its index");
  cmd->add_option("--shard", a->shard, "I/N: run only the trials whose index % N == I");
  cmd->add_option("--profile", a->profile, "Noise profile (default realistic)");
  cmd->add_option("--out", a->out, "Write trials.csv, summary.json, report.md and plots here");
  cmd->add_flag("--json", a->json, "Print the summary as one JSON object");
  cmd->add_flag("--quiet", a->quiet, "No progress line on stderr");
  cmd->callback([a, &exit_code] {
    if (a->name == "merge") {
      exit_code = Merge(*a);
      return;
    }
    if (!a->inputs.empty()) {
      std::cerr << "mdock experiment: unexpected argument '" << a->inputs.front() << "'\n";
      exit_code = 2;
      return;
    }
    exit_code = RunExperiment(*a);
  });
}

}  // namespace mdock::app
