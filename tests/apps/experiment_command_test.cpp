// The experiments in small: a few trials each, through the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;

const std::string kWorld = " --config " MDOCK_SOURCE_DIR "/config/world.yaml --quiet";

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mdock_exp_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

nlohmann::json Summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(ExperimentCommand, RepeatabilityHasGradesWithWilsonIntervalsAndIgnoresJobs) {
  const fs::path one = TempDir("rep1"), two = TempDir("rep2");
  const CliResult a = RunMdock("experiment repeatability --trials 2 --jobs 1 --seed 5 --out " +
                               one.string() + kWorld);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CliResult b = RunMdock("experiment repeatability --trials 2 --jobs 2 --seed 5 --out " +
                               two.string() + kWorld);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(ReadAll((one / "trials.csv").string()), ReadAll((two / "trials.csv").string()));
  EXPECT_EQ(ReadAll((one / "summary.json").string()), ReadAll((two / "summary.json").string()));
  const nlohmann::json s = Summary(one);
  EXPECT_EQ(s["experiment"], "repeatability");
  // The paper's 8 grades, 0.5 to 2.6 m in the configured room, then the range grade at 1.5x
  // the farthest, in the room moved out by the difference.
  ASSERT_EQ(s["grades"].size(), 9u);
  double distance = 0.5;
  for (const auto& g : s["grades"]) {
    for (const char* k : {"distance_m", "trials", "successes", "rate", "wilson_low", "wilson_high",
                          "mean_time_s", "room_moved_out_m"}) {
      EXPECT_TRUE(g.contains(k)) << k;
    }
    const bool range = distance > 2.7;
    EXPECT_NEAR(g["distance_m"].get<double>(), range ? 3.9 : distance, 1e-9);
    EXPECT_NEAR(g["room_moved_out_m"].get<double>(), range ? 1.3 : 0.0, 1e-12);
    EXPECT_EQ(g["trials"], 2);
    EXPECT_LE(g["wilson_low"].get<double>(), g["rate"].get<double>());
    EXPECT_GE(g["wilson_high"].get<double>(), g["rate"].get<double>());
    distance += 0.3;
  }
  // 18 trials, one row each, and the report and the plot.
  EXPECT_EQ(CountLines(ReadAll((one / "trials.csv").string())), 19);
  EXPECT_NE(ReadAll((one / "report.md").string()).find("| distance (m) |"), std::string::npos);
  EXPECT_TRUE(fs::exists(one / "repeatability.png"));
}

// The range grade (issue 13): 1.5x the farthest of the paper's grades, 3.9 m from the mother,
// where the benchmark is imaged about 21 px wide. A handful of seeded random starts there
// dock, and so do the starts close to the mother (0.5 m) of the same run; the starts lie
// where the configured room has no space (4.15 m or more from her centre), in the room
// moved out by 1.3 m.
TEST(ExperimentCommand, TheRangeGradeDocksFromRandomStartsAtOneAndAHalfTimesTheFarthest) {
  const fs::path dir = TempDir("range");
  const CliResult r = RunMdock("experiment repeatability --trials 5 --seed 11 --json --out " +
                               dir.string() + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["grades"].size(), 9u);
  const auto& close = j["grades"][0];
  const auto& range = j["grades"][8];
  EXPECT_NEAR(close["distance_m"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(close["successes"], 5) << close["failures"].dump();
  EXPECT_NEAR(range["distance_m"].get<double>(), 3.9, 1e-12);
  EXPECT_NEAR(range["room_moved_out_m"].get<double>(), 1.3, 1e-12);
  EXPECT_EQ(range["trials"], 5);
  EXPECT_EQ(range["successes"], 5) << range["failures"].dump();
  // The starts: 3.9 m from her footprint, so at least 3.9 m + her half width (0.25 m) from
  // her centre, at bearings all round.
  std::istringstream csv(ReadAll((dir / "trials.csv").string()));
  std::string line;
  std::getline(csv, line);
  int far = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream cell(line);
    for (std::string c; std::getline(cell, c, ',');) cells.push_back(c);
    ASSERT_GT(cells.size(), 10u);
    if (cells[3] != "8") continue;
    ++far;
    EXPECT_GE(std::hypot(std::stod(cells[7]), std::stod(cells[8])), 4.15 - 1e-3) << line;
    EXPECT_EQ(cells[10], "1") << line;
  }
  EXPECT_EQ(far, 5);
  EXPECT_NE(ReadAll((dir / "report.md").string()).find("--room-moved-out 1.3"), std::string::npos);
  fs::remove_all(dir);
}

// The harsh profile (slipping wheels of the wrong radius, a camera mounted off by 2 deg /
// 5 mm, 20 % of the features lost): every grade docks, none by collision. The full
// 270-trial runs behind the README's table are too long for a test; these 18 stand in.
TEST(ExperimentCommand, HarshProfileDocksAtEveryGradeWithoutCollisions) {
  const fs::path dir = TempDir("harsh");
  const CliResult r = RunMdock("experiment repeatability --profile harsh --trials 2 --seed 14 " +
                               std::string("--json --out ") + dir.string() + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["profile"], "harsh");
  EXPECT_EQ(j["trials"], 18);
  EXPECT_EQ(j["successes"], 18) << j["failures"].dump();
  EXPECT_FALSE(j["failures"].contains("collision"));
  // Not the realistic world under another name: the same trials there go otherwise.
  const fs::path real = TempDir("harsh_vs_realistic");
  ASSERT_EQ(
      RunMdock("experiment repeatability --trials 2 --seed 14 --out " + real.string() + kWorld)
          .exit_code,
      0);
  EXPECT_NE(ReadAll((dir / "trials.csv").string()), ReadAll((real / "trials.csv").string()));
}

TEST(ExperimentCommand, TeamRunsEachMissionAsATeamAndAsTheBaselineWhateverTheJobs) {
  const fs::path a = TempDir("team_j1"), b = TempDir("team_j2");
  const CliResult r1 =
      RunMdock("experiment team --trials 1 --seed 3 --jobs 1 --json --out " + a.string() + kWorld);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const CliResult r2 =
      RunMdock("experiment team --trials 1 --seed 3 --jobs 2 --out " + b.string() + kWorld);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  // The same missions whatever the threads: the table byte for byte.
  EXPECT_EQ(ReadAll((a / "trials.csv").string()), ReadAll((b / "trials.csv").string()));
  const auto j = nlohmann::json::parse(r1.out);
  EXPECT_EQ(j["experiment"], "team");
  ASSERT_EQ(j["sizes"].size(), 3u);
  for (const auto& z : j["sizes"]) {
    for (const char* side : {"team", "baseline"}) {
      for (const char* k : {"missions_done", "children", "children_stowed", "child_rate",
                            "wilson_low", "wilson_high", "collisions", "mean_time_s"}) {
        EXPECT_TRUE(z[side].contains(k)) << side << "." << k;
      }
    }
    EXPECT_TRUE(z.contains("time_ratio"));
  }
  // 3 sizes x 1 mission x (team, baseline), after the header.
  const std::string csv = ReadAll((a / "trials.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  for (const char* f : {"summary.json", "report.md", "team_experiment.png"}) {
    EXPECT_TRUE(fs::exists(a / f)) << f;
  }
  EXPECT_EQ(RunMdock("experiment team --shard 2/2" + kWorld).exit_code, 2);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(ExperimentCommand, TeamShardsMergeIntoTheSameTableAndSummary) {
  const fs::path whole = TempDir("team_whole"), s0 = TempDir("team_s0"), s1 = TempDir("team_s1"),
                 merged = TempDir("team_merged");
  const std::string run = "experiment team --trials 2 --seed 4 --quiet";
  ASSERT_EQ(RunMdock(run + " --out " + whole.string() + kWorld).exit_code, 0);
  ASSERT_EQ(RunMdock(run + " --shard 0/2 --out " + s0.string() + kWorld).exit_code, 0);
  ASSERT_EQ(RunMdock(run + " --shard 1/2 --out " + s1.string() + kWorld).exit_code, 0);
  // 6 missions (3 sizes x 2), team and baseline each: 3 of them in each shard.
  EXPECT_EQ(CountLines(ReadAll((s0 / "trials.csv").string())), 1 + 6);
  EXPECT_EQ(CountLines(ReadAll((s1 / "trials.csv").string())), 1 + 6);
  // A shard alone is not a whole run.
  const CliResult half = RunMdock("experiment merge " + s0.string() + " --out " + merged.string());
  EXPECT_EQ(half.exit_code, 2);
  EXPECT_NE(half.err.find("is in no shard: a shard is missing"), std::string::npos) << half.err;
  // Nor is a shard given twice.
  const CliResult twice =
      RunMdock("experiment merge " + s0.string() + " " + s0.string() + " --out " + merged.string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("is also in another shard"), std::string::npos) << twice.err;
  const CliResult m = RunMdock("experiment merge " + s1.string() + " " + s0.string() + " --out " +
                               merged.string() + " --json");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(ReadAll((merged / "trials.csv").string()), ReadAll((whole / "trials.csv").string()));
  auto a = nlohmann::json::parse(ReadAll((whole / "summary.json").string()));
  auto b = nlohmann::json::parse(ReadAll((merged / "summary.json").string()));
  a.erase("realtime_factor");  // the machine's, not the result's
  b.erase("realtime_factor");
  EXPECT_EQ(a, b);
  EXPECT_TRUE(fs::exists(merged / "team_experiment.png"));
  for (const fs::path& d : {whole, s0, s1, merged}) fs::remove_all(d);
}

TEST(ExperimentCommand, ShardsMergeIntoTheSameCsvAndSummary) {
  const fs::path whole = TempDir("whole"), s0 = TempDir("s0"), s1 = TempDir("s1"),
                 merged = TempDir("merged");
  ASSERT_EQ(RunMdock("experiment precision --trials 6 --seed 3 --out " + whole.string() + kWorld)
                .exit_code,
            0);
  ASSERT_EQ(
      RunMdock("experiment precision --trials 6 --seed 3 --shard 0/2 --out " + s0.string() + kWorld)
          .exit_code,
      0);
  ASSERT_EQ(
      RunMdock("experiment precision --trials 6 --seed 3 --shard 1/2 --out " + s1.string() + kWorld)
          .exit_code,
      0);
  EXPECT_EQ(CountLines(ReadAll((s0 / "trials.csv").string())), 4);
  const CliResult m = RunMdock("experiment merge " + s0.string() + " " + s1.string() + " --out " +
                               merged.string() + kWorld);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(ReadAll((whole / "trials.csv").string()), ReadAll((merged / "trials.csv").string()));
  EXPECT_EQ(ReadAll((whole / "summary.json").string()),
            ReadAll((merged / "summary.json").string()));
  const nlohmann::json s = Summary(whole);
  for (const char* k : {"bounds", "dxe_cm", "dalpha_deg", "fraction_inside_dxe",
                        "fraction_inside_dalpha", "fraction_inside_both", "fraction_eq8"}) {
    EXPECT_TRUE(s.contains(k)) << k;
  }
  EXPECT_GT(s["bounds"]["dxe_cm"].get<double>(), 0.8);
  // Merging a shard twice is refused.
  const CliResult twice = RunMdock("experiment merge " + s0.string() + " " + s0.string() +
                                   " --out " + TempDir("twice").string() + kWorld);
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("also in another shard"), std::string::npos) << twice.err;
}

TEST(ExperimentCommand, AShardWithNoTrialsIsNotAFailure) {
  // More shards than trials: shard 1 of 2 of one trial has none; no warning that the plot
  // failed, exit 0, and the (empty) tables are there.
  const fs::path dir = TempDir("empty_shard");
  const CliResult r = RunMdock("experiment precision --trials 1 --shard 1/2 --quiet --out " +
                               dir.string() + kWorld);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("plotting failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a shard with no trials, nothing to plot"), std::string::npos) << r.err;
  EXPECT_EQ(CountLines(ReadAll((dir / "trials.csv").string())), 1);
}

TEST(ExperimentCommand, ComparisonHasLocationsWithBothModes) {
  const fs::path dir = TempDir("cmp");
  const CliResult r =
      RunMdock("experiment comparison --trials 1 --json --out " + dir.string() + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(r.out);
  ASSERT_EQ(s["locations"].size(), 10u);
  for (const auto& l : s["locations"]) {
    for (const char* k : {"location", "coordinated_mean_time_s", "independent_mean_time_s",
                          "coordinated_successes", "independent_successes"}) {
      EXPECT_TRUE(l.contains(k)) << k;
    }
  }
  EXPECT_TRUE(fs::exists(dir / "comparison_times.png"));
  EXPECT_TRUE(fs::exists(dir / "comparison_trajectories.png"));
  EXPECT_TRUE(fs::exists(dir / "runs" / "0" / "trajectory.csv"));
}

TEST(ExperimentCommand, SingleRunExperimentsWriteTheirPlots) {
  for (const char* name : {"trajectory", "interference"}) {
    const fs::path dir = TempDir(name);
    const CliResult r =
        RunMdock(std::string("experiment ") + name + " --out " + dir.string() + kWorld);
    ASSERT_EQ(r.exit_code, 0) << name << r.err;
    const nlohmann::json s = Summary(dir);
    EXPECT_EQ(s["trials"], 1) << name;
    EXPECT_EQ(s["successes"], 1) << name;
    EXPECT_EQ(s["run"], "runs/0") << name;
    for (const char* png : {"trajectory.png", "features.png", "states.png"}) {
      EXPECT_TRUE(fs::exists(dir / png)) << name << " " << png;
    }
  }
}

TEST(ExperimentCommand, InterferenceMakesTheChildRelinkAndStillDock) {
  const fs::path dir = TempDir("interference2");
  ASSERT_EQ(RunMdock("experiment interference --out " + dir.string() + kWorld).exit_code, 0);
  const std::string events = ReadAll((dir / "runs" / "0" / "events.csv").string());
  EXPECT_NE(events.find("interference: child moved by hand"), std::string::npos) << events;
  EXPECT_NE(events.find("approaching,linking,C4"), std::string::npos) << events;
  EXPECT_NE(events.find("directed,docked"), std::string::npos) << events;
  EXPECT_GE(Summary(dir)["trials"].get<int>(), 1);
}

TEST(ExperimentCommand, MergeCopiesTheRecordedRunsAndRefusesMissingShards) {
  const fs::path t0 = TempDir("mt0"), tm = TempDir("mtm");
  ASSERT_EQ(RunMdock("experiment trajectory --out " + t0.string() + kWorld).exit_code, 0);
  const CliResult m =
      RunMdock("experiment merge " + t0.string() + " --out " + tm.string() + kWorld);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_TRUE(fs::exists(tm / "runs" / "0" / "trajectory.csv"));
  EXPECT_EQ(ReadAll((t0 / "summary.json").string()), ReadAll((tm / "summary.json").string()));
  const fs::path s0 = TempDir("ms0");
  ASSERT_EQ(RunMdock("experiment precision --trials 4 --shard 0/2 --out " + s0.string() + kWorld)
                .exit_code,
            0);
  const CliResult partial =
      RunMdock("experiment merge " + s0.string() + " --out " + TempDir("msm").string() + kWorld);
  EXPECT_EQ(partial.exit_code, 2);
  EXPECT_EQ(CountLines(partial.err), 1) << partial.err;
  EXPECT_NE(partial.err.find("2 of 4 planned trials (trial 1 is missing)"), std::string::npos)
      << partial.err;
}

TEST(ExperimentCommand, BadArgumentsAreOneLine) {
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"experiment foo" + kWorld, "unknown experiment 'foo'"},
      {"experiment repeatability --shard 2/2" + kWorld, "--shard: expected I/N"},
      {"experiment repeatability --shard x" + kWorld, "--shard: expected I/N"},
      {"experiment merge" + kWorld, "expected DIR... --out DIR"},
      {"experiment merge /nonexistent --out " + TempDir("bad").string() + kWorld,
       "/nonexistent/summary.json: cannot open the file"},
      {"experiment precision --profile foggy" + kWorld, "'foggy' is not a profile"},
      {"experiment precision --trials 0" + kWorld, "--trials: must be a number in [1, 100000]"},
      {"experiment precision --jobs -1" + kWorld, "--jobs: must be a number in [1, 1024]"},
  };
  for (const Case& c : cases) {
    const CliResult r = RunMdock(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_EQ(CountLines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace mdock::testing
