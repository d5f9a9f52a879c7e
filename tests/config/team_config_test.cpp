// The robots' configuration from a world file: the same file the simulator reads, in SI,
// with the simulator's sections skipped and every other problem named.
#include "mdock/config/team_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mdock/util/angles.hpp"

namespace mdock::config {
namespace {

const std::string kWorld = std::string(MDOCK_SOURCE_DIR) + "/config/world.yaml";

TEST(TeamConfig, TheShippedWorldFileIsTheDefaultsInSiUnits) {
  const TeamConfig file = LoadTeamConfig(kWorld);
  const robot::RobotConfig r = MakeRobotConfig(file);
  const robot::RobotConfig d = MakeRobotConfig(TeamConfig::Defaults());
  EXPECT_EQ(r.tilt_rad, 15.0 * util::kRadPerDeg);
  EXPECT_DOUBLE_EQ(r.criterion_distance_m, 0.22);
  EXPECT_DOUBLE_EQ(r.mount().benchmark_height_m, 0.12);
  EXPECT_EQ(r.camera.width_px, 640);
  EXPECT_NEAR(r.camera.kx_px, 679.1, 0.1);
  EXPECT_EQ(r.team.station_entrance_width_m, 0.19);
  EXPECT_EQ(r.team.child_width_m, 0.17);
  EXPECT_EQ(r.camera_rate_hz, d.camera_rate_hz);
  EXPECT_EQ(r.max_task_time_s, 180.0);
  EXPECT_EQ(r.child.gains.k_bearing_per_s, d.child.gains.k_bearing_per_s);
  EXPECT_EQ(r.mother.feature_timeout_s, 0.3);
  EXPECT_EQ(file.CalibrationPath(), std::string(MDOCK_SOURCE_DIR) + "/config/calibration.yaml");
}

TEST(TeamConfig, ARobotSkipsTheSimulatorsSectionsButNamesEveryOtherProblem) {
  // The room, the profiles and the calibration set-up are the simulator's: a robot reads past them.
  EXPECT_NO_THROW(ParseTeamConfig(
      "world:\n  room: {half_size_m: 2}\nprofiles: {x: {}}\ncalibration: {}\n", "w.yaml", ""));
  try {
    ParseTeamConfig(
        "control:\n  child:\n    k_bearing_per_s: -1\n    k_bering_per_s: 2\nworld:\n  child:\n    "
        "length_m: "
        "0.3\ncamera:\n  tilt_deg: 15\n  tilt_deg: 16\n",
        "w.yaml", "");
    FAIL();
  } catch (const ConfigError& e) {
    // The repeated key stops the file at once, before anything is read.
    EXPECT_NE(std::string(e.what()).find("camera.tilt_deg: repeated at line 10 (first at line 9)"),
              std::string::npos)
        << e.what();
  }
  try {
    ParseTeamConfig(
        "control:\n  child:\n    k_bearing_per_s: -1\n    k_bering_per_s: 2\nworld:\n  child:\n    "
        "length_m: 0.3\n",
        "w.yaml", "");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("control.child.k_bering_per_s: unknown key"), std::string::npos) << what;
    EXPECT_NE(what.find("control.child.k_bearing_per_s: must be in (0, 100], got -1"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("world.child.length_m: the child (0.3 m) is longer than the platform"),
              std::string::npos)
        << what;
  }
  EXPECT_THROW(ParseTeamConfig("docking: {criterion_su_px: 200}\n", "w.yaml", ""), ConfigError);
}

TEST(TeamConfig, TheMarginsAndTheWatchdogAreTheFilesToSet) {
  const robot::RobotConfig r = MakeRobotConfig(
      ParseTeamConfig("control:\n  margins: {gate_margin_m: 0.08, directed_stop_margin_m: 0.02}\n  "
                      "watchdogs: {input_timeout_s: 0.5}\n",
                      "w.yaml", ""));
  EXPECT_EQ(r.margins.gate_margin_m, 0.08);
  EXPECT_EQ(r.margins.directed_stop_margin_m, 0.02);
  EXPECT_EQ(r.margins.mother_hold_inside_gate_m, robot::SafetyMargins{}.mother_hold_inside_gate_m);
  EXPECT_EQ(r.input_timeout_s, 0.5);
  try {
    ParseTeamConfig(
        "control:\n  margins: {gate_margin_m: -0.1}\n  watchdogs: {input_timeout_s: 0}\n", "w.yaml",
        "");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "w.yaml: control.margins.gate_margin_m: must be in [0, 1], got -0.1; "
              "control.watchdogs.input_timeout_s: must be in (0, 60], got 0");
  }
}

TEST(TeamConfig, AGateTooNearTheSweepForTheRingIsRefused) {
  // The old default (0.03 m) put a waiting child inside what her ring treats as her sweep.
  try {
    ParseTeamConfig("control:\n  margins: {gate_margin_m: 0.03}\n", "w.yaml", "");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("w.yaml: control.margins.gate_margin_m: must exceed the "
                                         "child's gate_band_m plus sweep_clearance_m"),
              std::string::npos)
        << e.what();
  }
  // A narrower band fits.
  EXPECT_NO_THROW(ParseTeamConfig(
      "control:\n  margins: {gate_margin_m: 0.05}\n  child: {gate_band_m: 0.02}\n", "w.yaml", ""));
}

TEST(TeamConfig, ARobotsCalibrationMustBeRecordedAtItsCriterionDistance) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("mdock_team_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string world = (dir / "world.yaml").string();
  std::ofstream(world)
      << "docking: {criterion_distance_cm: 25}\nsimulation: {calibration_file: cal.yaml}\n";
  std::ifstream shipped(std::string(MDOCK_SOURCE_DIR) + "/config/calibration.yaml");
  std::ofstream((dir / "cal.yaml").string()) << shipped.rdbuf();
  try {
    LoadRobotFiles(world, "");
    FAIL() << "a calibration recorded at de = 0.22 m accepted for de = 0.25 m";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  (dir / "cal.yaml").string() + ": calibration.criterion_distance_m", 0),
              0u)
        << e.what();
  }
  const RobotFiles files = LoadRobotFiles(kWorld, "");
  ASSERT_TRUE(files.calibration.has_value());
  EXPECT_GT(files.calibration->seu_px, 300.0);
  EXPECT_FALSE(LoadRobotFiles("", "").calibration.has_value());  // no file: a robot has none
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mdock::config
