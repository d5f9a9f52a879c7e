#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;

const std::string kWorld = " --config " MDOCK_SOURCE_DIR "/config/world.yaml";

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mdock_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SimulateCommand, JsonSummaryHasTheDocumentedKeysAndDocks) {
  const CliResult r = RunMdock("simulate --json --profile ideal --child=-1.2,0.4,150" + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"success", "failure", "time_s", "child_path_m", "mother_rotation_rad",
                        "final_dxe_cm", "final_dalpha_deg", "c4_events", "retries", "frames"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_TRUE(j["success"].get<bool>());
  EXPECT_EQ(j["failure"], "none");
  EXPECT_GT(j["frames"].get<int>(), 10);
  EXPECT_NEAR(j["start"]["x_m"].get<double>(), -1.2, 1e-12);
  EXPECT_NEAR(j["start"]["yaw_deg"].get<double>(), 150.0, 1e-9);
}

// The repeatability experiment's range grade replayed: a start 3.9 m behind the station
// fits only the room moved out by 1.3 m, and docks there.
TEST(SimulateCommand, RoomMovedOutHoldsTheRangeGradesStartsAndDocks) {
  const CliResult r =
      RunMdock("simulate --json --seed 4 --room-moved-out 1.3 --child=-4.46,0.2,30" + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["success"].get<bool>()) << r.out;
  EXPECT_GT(j["child_path_m"].get<double>(), 3.5);
}

TEST(SimulateCommand, SameSeedSameResult) {
  const std::string args = "simulate --json --seed 11 --child=-1.4,-0.3,-120" + kWorld;
  auto a = nlohmann::json::parse(RunMdock(args).out);
  auto b = nlohmann::json::parse(RunMdock(args).out);
  a.erase("realtime_factor");
  b.erase("realtime_factor");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(SimulateCommand, OutWritesTheRecordsAndPlots) {
  const fs::path dir = TempDir("out");
  const CliResult r = RunMdock("simulate --profile ideal --out " + dir.string() + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  for (const char* f : {"trajectory.csv", "features.csv", "states.csv", "events.csv",
                        "summary.json", "trajectory.png", "features.png", "states.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_GT(fs::file_size(dir / f), 100u) << f;
  }
  const std::string states = ReadAll((dir / "states.csv").string());
  EXPECT_EQ(states.rfind("t_s,child_state,mother_state,c_state,m_state,c_code,m_code\n", 0), 0u);
  EXPECT_NE(states.find("directed"), std::string::npos);
  // Docked reads as the end of the success path, not as Fig. 14's 0 ("other").
  EXPECT_NE(states.find(",docked,holding,0,0,5,5\n"), std::string::npos);
  const auto summary = nlohmann::json::parse(ReadAll((dir / "summary.json").string()));
  EXPECT_EQ(summary["features_kh"], "raw");
  const std::string events = ReadAll((dir / "events.csv").string());
  EXPECT_NE(events.find("C1"), std::string::npos);
  EXPECT_NE(events.find("C2"), std::string::npos);
  EXPECT_NE(events.find("C3"), std::string::npos);
}

TEST(SimulateCommand, AFailingPlotIsAWarningAndTheDockingStandsDocked) {
  const fs::path dir = TempDir("plot_fails");
  const CliResult failing =
      RunMdockWithEnv("MDOCK_PLOT_SCRIPT=/nonexistent/plot_run.py",
                      "simulate --profile ideal --out " + dir.string() + kWorld);
  EXPECT_EQ(failing.exit_code, 0) << failing.err;
  EXPECT_NE(failing.err.find("mdock simulate: warning: plotting failed (/nonexistent/plot_run.py)"),
            std::string::npos)
      << failing.err;
  EXPECT_TRUE(fs::exists(dir / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

TEST(SimulateCommand, AnOutputFolderThatCannotBeWrittenIsRefusedBeforeTheRun) {
  // /proc/self exists and takes no files (even for root): every command that writes there
  // says so in one line, exit 2, before it runs anything.
  for (const char* command : {"simulate --profile ideal", "team --children 1",
                              "experiment precision --trials 2", "world"}) {
    const CliResult r = RunMdock(std::string(command) + " --out /proc/self" + kWorld);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("--out /proc/self: cannot write there"), std::string::npos)
        << command << ": " << r.err;
    EXPECT_EQ(CountLines(r.err), 1) << command << ": " << r.err;
  }
}

TEST(SimulateCommand, VideoWritesAFileOpenCvCanRead) {
  const fs::path dir = TempDir("video");
  const CliResult r = RunMdock("simulate --profile ideal --max-time 4 --video " +
                               (dir / "run.mp4").string() + kWorld);
  // 4 s is too short to dock: exit 3 (not docked) with a timeout, and a 60-frame video.
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("timeout"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(dir / "run.mp4"), 1000u);
}

TEST(SimulateCommand, BadInputIsOneLineAndNonZero) {
  struct Case {
    std::string args, expected;
  };
  const fs::path dir = TempDir("bad");
  const std::string bad_world = (dir / "bad.yaml").string();
  std::ofstream(bad_world) << "world:\n  child: {length_m: -1}\n";
  const std::string no_calibration = (dir / "nocal.yaml").string();
  std::ofstream(no_calibration) << "simulation: {calibration_file: missing.yaml}\n";
  const std::string bad_calibration = (dir / "badcal.yaml").string();
  std::ofstream(bad_calibration) << "calibration: {seu_px: -3, flist: [{kh: 0.1}]}\n";
  // A calibration recorded at another criterion distance than the world's.
  const std::string far_calibration = (dir / "far.yaml").string();
  {
    std::string text = ReadAll(MDOCK_SOURCE_DIR "/config/calibration.yaml");
    const std::string key = "criterion_distance_m: ";
    const std::size_t at = text.find(key);
    text.replace(at + key.size(), text.find('\n', at) - at - key.size(), "0.40");
    std::ofstream(far_calibration) << text;
  }
  const Case cases[] = {
      {"simulate --child=0,0,0" + kWorld, "overlaps the mother"},
      {"simulate --child=-0.42,0,0" + kWorld, "overlaps the mother"},
      {"simulate --child=9,0,0" + kWorld, "outside the room"},
      {"simulate --child=1,2" + kWorld, "expected X,Y,YAW"},
      {"simulate --child=1,x,3" + kWorld, "'x' is not a finite number"},
      {"simulate --child=nan,1,3" + kWorld, "is not a finite number"},
      {"simulate --child=1,1,1e9" + kWorld, "--child: 1e9 is out of range"},
      {"simulate --profile foggy" + kWorld,
       "'foggy' is not a profile of " MDOCK_SOURCE_DIR "/config/world.yaml (it has harsh, ideal, "
       "realistic)"},
      {"simulate --config " + bad_world, "world.child.length_m: must be in"},
      {"simulate --config " + no_calibration, "missing.yaml: cannot open the file"},
      {"simulate --calibration " + bad_calibration + kWorld, "calibration.flist[0].su_px: missing"},
      {"simulate --video " + (dir / "x.gif").string() + kWorld, "x.gif"},
      {"simulate --child=1,2,3,4" + kWorld, "expected X,Y,YAW"},
      {"simulate --child=-1.6,0.6,160," + kWorld, "expected X,Y,YAW"},
      {"simulate --config " + dir.string(), "is a directory, not a file"},
      {"simulate --max-time nan" + kWorld, "--max-time: must be a number in"},
      {"simulate --max-time 0" + kWorld, "--max-time: must be a number in"},
      {"simulate --room-moved-out -1" + kWorld, "--room-moved-out: must be a number in"},
      {"simulate --room-moved-out nan" + kWorld, "--room-moved-out: must be a number in"},
      // 3.9 m behind the station: outside the configured room, and outside the room moved
      // out by less than it takes.
      {"simulate --child=-4.46,0,0" + kWorld, "outside the room"},
      {"simulate --room-moved-out 0.5 --child=-4.46,0,0" + kWorld, "outside the room"},
      {"simulate --calibration " + far_calibration + kWorld,
       "calibration.criterion_distance_m: 0.400000 is not the world's"},
  };
  for (const Case& c : cases) {
    const CliResult r = RunMdock(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_EQ(CountLines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(CalibrateCommand, ShippedCalibrationIsWhatCalibrateMeasures) {
  const fs::path dir = TempDir("cal");
  const std::string out = (dir / "calibration.yaml").string();
  const CliResult r = RunMdock("calibrate --out " + out + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The header comment names the command line; the data must match the shipped file.
  auto data = [](const std::string& text) { return text.substr(text.find("calibration:")); };
  EXPECT_EQ(data(ReadAll(out)), data(ReadAll(MDOCK_SOURCE_DIR "/config/calibration.yaml")));
  const auto j = nlohmann::json::parse(RunMdock("calibrate --json" + kWorld).out);
  EXPECT_GT(j["seu_px"].get<double>(), 300.0);
  for (const auto& s : j["samples"]) {
    EXPECT_TRUE(s["found"].get<bool>()) << s.dump();
    EXPECT_NEAR(s["kh"].get<double>(), s["model_kh"].get<double>(), 0.002) << s.dump();
    EXPECT_NEAR(s["su_px"].get<double>(), s["model_su_px"].get<double>(), 2.0) << s.dump();
  }
}

}  // namespace
}  // namespace mdock::testing
