// mdock experiment: the paper's section 4 experiments, many seeded dockings each, on a
// thread pool; shards and their merge (mdock::experiments).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "commands.hpp"
#include "mdock/experiments/experiment_outputs.hpp"
#include "mdock/experiments/experiment_report.hpp"
#include "mdock/experiments/team_experiment.hpp"
#include "mdock/experiments/trial_runner.hpp"
#include "mdock/sim/plot_script.hpp"
#include "option_checks.hpp"
#include "out_dir.hpp"
#include "run_options.hpp"
#include "world_option.hpp"

namespace mdock::app {

namespace {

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

bool MakeOutDir(const std::string& out, const char* command) { return PrepareOutDir(out, command); }

// The end of a run and of a merge: the files under --out (when given), then the summary
// (--json) or the report on stdout.
int Finish(const ExperimentArgs& a, const std::vector<TrialRow>& rows,
           const nlohmann::ordered_json& summary, const char* command) {
  int code = 0;
  if (!a.out.empty()) {
    code = ReportOutputs(experiments::WriteExperimentOutputs(a.out, rows, summary, CommandLine(a)),
                         command);
  }
  if (a.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("%s", experiments::FormatReport(summary, CommandLine(a)).c_str());
  }
  return code;
}

// The trials of this shard on a thread pool, with a progress line on a terminal.
std::vector<TrialRow> RunShard(const ExperimentArgs& a, const sim::WorldConfig& world,
                               const control::Calibration& calibration,
                               experiments::Experiment experiment,
                               const std::vector<experiments::TrialSpec>& trials, int shard_index,
                               int shard_count) {
  experiments::RunnerOptions runner;
  runner.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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
  std::vector<TrialRow> rows =
      experiments::RunTrials(world, calibration, experiment, trials, runner);
  if (show_progress) std::fprintf(stderr, "\n");
  // Summarised as written, so that a merge of shards, which reads the CSV back, gives the
  // same summary bit for bit.
  return experiments::ParseTrialCsv(experiments::FormatTrialCsv(rows), "trials.csv");
}

// The world (with --profile checked), its calibration and the --out directory, or false
// with one line on stderr.
bool LoadExperimentInputs(const ExperimentArgs& a, std::optional<sim::WorldConfig>& world,
                          std::optional<control::Calibration>& calibration) {
  world = LoadWorldOrReport(a.config, "experiment");
  if (world && !world->profiles.count(a.profile)) {
    std::cerr << "mdock experiment: --profile: '" << a.profile << "' is not a profile of "
              << (a.config.empty() ? "the built-in world" : a.config) << " (it has "
              << world->ProfileNames() << ")\n";
    return false;
  }
  calibration =
      world ? LoadCalibrationOrReport(*world, a.config, a.calibration, "experiment") : std::nullopt;
  return calibration && MakeOutDir(a.out, "mdock experiment");
}

// The team experiment's end, as Finish: its files under --out, then the summary (--json) or
// the report on stdout.
int FinishTeam(const ExperimentArgs& a, const std::vector<experiments::TeamTrialRow>& rows,
               const nlohmann::ordered_json& summary, const char* who) {
  int code = 0;
  if (!a.out.empty()) {
    code = ReportOutputs(
        experiments::WriteTeamExperimentOutputs(a.out, rows, summary, CommandLine(a)), who);
  }
  if (a.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("%s\n", experiments::FormatTeamReport(summary, CommandLine(a)).c_str());
  }
  return code;
}

// --shard I/N as the experiments take it, or one line on stderr.
bool ParseShardOrReport(const std::string& shard, int* index, int* count) {
  if (experiments::ParseShard(shard, index, count)) return true;
  std::cerr << "mdock experiment: --shard: expected I/N with 0 <= I < N, got '" << shard << "'\n";
  return false;
}

// The team experiment (experiments/team_experiment.hpp): its own table and summary.
int RunTeamExperimentCommand(const ExperimentArgs& a) {
  experiments::TeamExperimentOptions o;
  if (!ParseShardOrReport(a.shard, &o.shard_index, &o.shard_count)) return 2;
  std::optional<sim::WorldConfig> world;
  std::optional<control::Calibration> calibration;
  if (!LoadExperimentInputs(a, world, calibration)) return 2;
  if (world->world.station.capsules < 3) {
    std::cerr << "mdock experiment team: the world's mother has " << world->world.station.capsules
              << " capsules; the experiment needs 3\n";
    return 2;
  }
  if (a.trials > 0) o.trials = a.trials;
  o.seed = a.seed;
  o.profile = a.profile;
  o.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bool show_progress = !a.quiet && isatty(STDERR_FILENO);
  std::vector<experiments::TeamTrialRow> rows;
  try {
    rows = experiments::RunTeamExperiment(*world, *calibration, o, [&](int done, int total) {
      if (show_progress) std::fprintf(stderr, "\rteam: %d/%d missions   ", done, total);
    });
  } catch (const std::exception& e) {
    std::cerr << "\nmdock experiment: " << e.what() << "\n";
    return 1;
  }
  if (show_progress) std::fprintf(stderr, "\n");
  // Summarised as written, so that a merge of shards, which reads the CSV back, gives the
  // same summary bit for bit; the wall times (the realtime factor only) are kept.
  std::vector<experiments::TeamTrialRow> as_written =
      experiments::ParseTeamTrialCsv(experiments::FormatTeamTrialCsv(rows), "trials.csv");
  for (std::size_t k = 0; k < rows.size(); ++k) as_written[k].wall_time_s = rows[k].wall_time_s;
  nlohmann::ordered_json summary = experiments::SummarizeTeamExperiment(as_written, o);
  if (o.shard_count > 1) summary["shard"] = a.shard;
  return FinishTeam(a, as_written, summary, "mdock experiment");
}

// A team experiment's shards merged: the whole run's table and summary (its realtime
// factor from the shards' own).
int MergeTeam(const ExperimentArgs& a) {
  experiments::TeamShards shards;
  try {
    shards = experiments::ReadTeamShards(a.inputs);
  } catch (const std::exception& e) {
    std::cerr << "mdock experiment merge: " << e.what() << "\n";
    return 2;
  }
  const nlohmann::ordered_json summary = experiments::SummarizeTeamExperiment(
      shards.rows, shards.options, shards.wall_s > 0 ? shards.simulated_s / shards.wall_s : 0.0);
  ExperimentArgs as_run = a;
  as_run.name = "team";
  as_run.seed = shards.options.seed;
  as_run.profile = shards.options.profile;
  as_run.trials = shards.options.trials;
  return FinishTeam(as_run, shards.rows, summary, "mdock experiment merge");
}

// The experiment a shard directory holds, from its summary.json ("" when unreadable: the
// merge says why).
std::string ShardExperiment(const std::string& dir) {
  try {
    const nlohmann::json s = experiments::ReadShardSummary(dir);
    return s.is_object() ? s.value("experiment", "") : "";
  } catch (const std::runtime_error&) {
    return "";
  }
}

int RunExperiment(const ExperimentArgs& a) {
  if (a.name == "team") return RunTeamExperimentCommand(a);
  experiments::Experiment experiment;
  int shard_index = 0, shard_count = 1;
  if (!experiments::ParseExperiment(a.name, &experiment)) {
    std::cerr
        << "mdock experiment: unknown experiment '" << a.name
        << "' (trajectory, interference, comparison, repeatability, precision, team, merge)\n";
    return 2;
  }
  if (!ParseShardOrReport(a.shard, &shard_index, &shard_count)) return 2;
  std::optional<sim::WorldConfig> world;
  std::optional<control::Calibration> calibration;
  if (!LoadExperimentInputs(a, world, calibration)) return 2;
  const std::vector<experiments::TrialSpec> trials =
      experiments::PlanExperiment(*world, {experiment, a.trials, a.seed, a.profile});
  for (const experiments::TrialSpec& t : trials) {
    const std::vector<std::string> problems =
        sim::CheckStartPose(experiments::TrialWorld(*world, t), t.options.child_start_M);
    if (!problems.empty()) {
      std::cerr << "mdock experiment: trial " << t.index << " (group " << t.group + 1
                << "): " << problems.front() << "; this world does not allow the experiment\n";
      return 2;
    }
  }
  std::vector<TrialRow> rows;
  try {
    rows = RunShard(a, *world, *calibration, experiment, trials, shard_index, shard_count);
  } catch (const std::exception& e) {
    std::cerr << "\nmdock experiment: " << e.what() << "\n";
    return 1;
  }
  std::vector<int> recorded;
  for (const experiments::TrialSpec& t : trials) {
    if (t.record && t.index % shard_count == shard_index) recorded.push_back(t.index);
  }
  nlohmann::ordered_json summary = experiments::SummarizeExperiment(
      a.name, rows, experiments::BoundsFor(*world, *calibration), a.seed, a.profile, recorded);
  AddProvenance(summary, a, static_cast<int>(trials.size()));
  if (shard_count > 1) summary["shard"] = a.shard;
  return Finish(a, rows, summary, "mdock experiment");
}

int Merge(const ExperimentArgs& a) {
  if (a.inputs.empty() || a.out.empty()) {
    std::cerr << "mdock experiment merge: expected DIR... --out DIR\n";
    return 2;
  }
  if (!MakeOutDir(a.out, "mdock experiment merge")) return 2;
  if (ShardExperiment(a.inputs.front()) == "team") return MergeTeam(a);
  experiments::ShardSet shards;
  try {
    shards = experiments::ReadShards(a.inputs, a.out);
  } catch (const std::exception& e) {
    std::cerr << "mdock experiment merge: " << e.what() << "\n";
    return 2;
  }
  // Every planned trial exactly once: a missing shard must not pass for a whole run.
  const nlohmann::json& first = shards.first_summary;
  const int planned = first.value("planned_trials", -1);
  const std::string incomplete = experiments::CheckComplete(shards.rows, planned);
  if (!incomplete.empty()) {
    std::cerr << "mdock experiment merge: " << incomplete << "\n";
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
  const auto calibration =
      world ? LoadCalibrationOrReport(*world, as_run.config, as_run.calibration, "experiment merge")
            : std::nullopt;
  if (!calibration) return 2;
  nlohmann::ordered_json summary = experiments::SummarizeExperiment(
      as_run.name, shards.rows, experiments::BoundsFor(*world, *calibration), as_run.seed,
      as_run.profile, shards.recorded);
  AddProvenance(summary, as_run, planned);
  return Finish(as_run, shards.rows, summary, "mdock experiment merge");
}

}  // namespace

void AddExperimentCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "experiment",
      "Run one of the paper's experiments (trajectory, interference, comparison, repeatability, "
      "precision), or merge shards: experiment merge DIR... --out DIR");
  auto a = std::make_shared<ExperimentArgs>();
  cmd->add_option(
         "name", a->name,
         "trajectory | interference | comparison | repeatability | precision | team | merge")
      ->required();
  cmd->add_option("inputs", a->inputs, "merge: the shard output directories");
  cmd->add_option("--config", a->config,
                  "World file (default: the built-in config/world.yaml values)");
  cmd->add_option("--calibration", a->calibration, "Calibration file (default: the world file's)");
  cmd->add_option("--trials", a->trials,
                  "Trials per grade / location and mode / in all (default: the paper's)")
      ->check(FiniteInRange(1, 100000));
  cmd->add_option("--jobs", a->jobs, "Threads (default: all cores); results do not depend on it")
      ->check(FiniteInRange(1, 1024));
  cmd->add_option("--seed", a->seed,
                  "Seed of the experiment; each trial's derives from it and its index")
      ->check(SeedCheck());
  cmd->add_option("--shard", a->shard, "I/N: run only the trials whose index % N == I");
  cmd->add_option("--profile", a->profile, "Noise profile (default realistic)");
  cmd->add_option("--out", a->out, "Write trials.csv, summary.json, report.md and plots here");
  cmd->add_flag("--json", a->json, "Print the summary as one JSON object");
  cmd->add_flag("--quiet", a->quiet, "No progress line on stderr");
  cmd->callback([a, &exit_code] {
    if (a->name == "merge") {
      exit_code = Merge(*a);
    } else if (!a->inputs.empty()) {
      std::cerr << "mdock experiment: unexpected argument '" << a->inputs.front() << "'\n";
      exit_code = 2;
    } else {
      exit_code = RunExperiment(*a);
    }
  });
}

}  // namespace mdock::app
