// Outputs unchanged: dockings and a small repeatability experiment give, for the same seed,
// what main gave before the robots became units of their own (tests/data/pinned/runs.txt
// says how each was taken). Compared bit for bit, but for the runs noted there.
#include <gtest/gtest.h>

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

const std::string kSource = MDOCK_SOURCE_DIR;
const std::string kPinned = kSource + "/tests/data/pinned";

struct PinnedRun {
  std::string name, compare, args;
};

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<PinnedRun> ReadRuns() {
  std::vector<PinnedRun> runs;
  std::ifstream in(kPinned + "/runs.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t a = line.find('|'), b = line.find('|', a + 1);
    runs.push_back(
        {Trim(line.substr(0, a)), Trim(line.substr(a + 1, b - a - 1)), Trim(line.substr(b + 1))});
  }
  return runs;
}

// Every leaf equal; numbers within rel (0: bit for bit).
void ExpectSame(const nlohmann::json& expected, const nlohmann::json& actual, double rel,
                const std::string& path) {
  if (expected.is_object()) {
    ASSERT_TRUE(actual.is_object()) << path;
    EXPECT_EQ(expected.size(), actual.size()) << path << ": " << actual.dump();
    for (auto it = expected.begin(); it != expected.end(); ++it) {
      ASSERT_TRUE(actual.contains(it.key())) << path << "." << it.key();
      ExpectSame(it.value(), actual[it.key()], rel, path + "." + it.key());
    }
  } else if (expected.is_number_float() || (expected.is_number() && actual.is_number_float())) {
    const double e = expected.get<double>(), a = actual.get<double>();
    if (rel == 0.0) {
      EXPECT_EQ(e, a) << path;
    } else {
      EXPECT_LE(std::abs(a - e), rel * std::max(1.0, std::abs(e)))
          << path << ": " << a << " vs " << e;
    }
  } else {
    EXPECT_EQ(expected, actual) << path;
  }
}

TEST(PinnedOutputs, DockingSummariesAreWhatMainGave) {
  const std::vector<PinnedRun> runs = ReadRuns();
  ASSERT_GE(runs.size(), 8u);
  for (const PinnedRun& run : runs) {
    SCOPED_TRACE(run.name);
    const CliResult r =
        RunMdock("simulate --config " + kSource + "/config/world.yaml " + run.args + " --json");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
    nlohmann::json actual = nlohmann::json::parse(r.out);
    actual.erase("realtime_factor");
    std::ifstream in(kPinned + "/" + run.name + ".json");
    const nlohmann::json expected = nlohmann::json::parse(in);
    ASSERT_TRUE(run.compare == "exact" || run.compare == "near") << run.compare;
    ExpectSame(expected, actual, run.compare == "exact" ? 0.0 : 1e-9, run.name);
  }
}

TEST(PinnedOutputs, RepeatabilityTrialsCsvIsWhatMainGave) {
  const std::string out =
      (std::filesystem::temp_directory_path() / ("mdock_pinned_" + std::to_string(::getpid())))
          .string();
  std::filesystem::remove_all(out);
  const CliResult r = RunMdock("experiment repeatability --config " + kSource +
                               "/config/world.yaml --trials 3 --seed 5 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadAll(out + "/trials.csv"), ReadAll(kPinned + "/repeatability_trials3_seed5.csv"));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace mdock::testing
