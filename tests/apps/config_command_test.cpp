// mdock config dump: the effective configuration as a world file that loads back to the
// same values, and runs the same docking.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;
const std::string kWorld = std::string(MDOCK_SOURCE_DIR) + "/config/world.yaml";

fs::path TempDir() {
  const fs::path dir = fs::temp_directory_path() / ("mdock_dump_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// The dump less its first line (the comment naming the command).
std::string Body(const std::string& dump) { return dump.substr(dump.find('\n') + 1); }

TEST(ConfigCommand, DumpLoadsBackToTheSameValuesFromAnywhere) {
  const fs::path dir = TempDir();
  const CliResult first = RunMdock("config dump --config " + kWorld);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  // Every section and the keys a file may leave out, with their defaults.
  for (const char* key : {"camera:",
                          "tilt_deg: 15",
                          "geometry:",
                          "docking:",
                          "detector:",
                          "min_group_size: 32",
                          "world:",
                          "mother:",
                          "station:",
                          "benchmark:",
                          "child:",
                          "room:",
                          "clutter:",
                          "simulation:",
                          "calibration_file: \"/",
                          "calibration:",
                          "profiles:",
                          "realistic:",
                          "ideal:",
                          "link_loss: 0.05",
                          "control:",
                          "timeouts:",
                          "feature_timeout_s: 0.3"}) {
    EXPECT_NE(first.out.find(key), std::string::npos) << key << "\n" << first.out;
  }
  EXPECT_EQ(first.out.find("criterion_su_px"), std::string::npos);  // a world's seu is measured
  const std::string dumped = (dir / "dumped.yaml").string();
  std::ofstream(dumped) << first.out;
  const CliResult second = RunMdock("config dump --config " + dumped);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(Body(second.out), Body(first.out));
  // The built-in defaults too. Their calibration file is a name relative to the world
  // file, so once written to a file it is that file's neighbour: the same value, resolved.
  const CliResult defaults = RunMdock("config dump");
  ASSERT_EQ(defaults.exit_code, 0) << defaults.err;
  EXPECT_NE(defaults.out.find("  calibration_file: \"calibration.yaml\"\n"), std::string::npos)
      << defaults.out;
  const std::string defaults_file = (dir / "defaults.yaml").string();
  std::ofstream(defaults_file) << defaults.out;
  const CliResult again = RunMdock("config dump --config " + defaults_file);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const std::string resolved =
      "  calibration_file: \"" + (dir / "calibration.yaml").string() + "\"\n";
  std::string expected = Body(defaults.out);
  expected.replace(expected.find("  calibration_file: \"calibration.yaml\"\n"), 39, resolved);
  EXPECT_EQ(Body(again.out), expected);
  fs::remove_all(dir);
}

TEST(ConfigCommand, TheDumpDocksAsTheFileItCameFrom) {
  const fs::path dir = TempDir();
  const std::string dumped = (dir / "world.yaml").string();
  std::ofstream(dumped) << RunMdock("config dump --config " + kWorld).out;
  auto summary = [](const std::string& config) {
    const CliResult r =
        RunMdock("simulate --config " + config + " --child=-1.2,-0.7,40 --seed 9 --json");
    nlohmann::json j = nlohmann::json::parse(r.out);
    j.erase("realtime_factor");
    return j;
  };
  const nlohmann::json original = summary(kWorld);
  EXPECT_TRUE(original["success"].get<bool>()) << original.dump();
  EXPECT_EQ(summary(dumped), original);
  fs::remove_all(dir);
}

TEST(ConfigCommand, ABadFileIsOneLineAndExitTwo) {
  const fs::path dir = TempDir();
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "camera:\n  tilt_deg: 15\ncamera:\n  tilt_deg: 15\n";
  const CliResult r = RunMdock("config dump --config " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "mdock config dump: " + bad + ": camera: repeated at line 3 (first at line 1)\n");
  EXPECT_TRUE(r.out.empty());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mdock::testing
