#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;

const std::string kWorld = " --config " MDOCK_SOURCE_DIR "/config/world.yaml";

TEST(TeamCommand, JsonSummaryHasTheDocumentedKeysAndEveryChildIsStowed) {
  const CliResult r = RunMdock("team --children 3 --seed 2 --json" + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"success", "failure", "time_s", "children", "mother_rotation_rad",
                        "collisions", "frames"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  ASSERT_EQ(j["children"].size(), 3u);
  for (const auto& c : j["children"]) {
    for (const char* k : {"id", "success", "failure", "time_s", "capsule", "path_m", "wait_s",
                          "final_dxe_cm", "final_dalpha_deg"}) {
      EXPECT_TRUE(c.contains(k)) << k;
    }
    EXPECT_TRUE(c["success"].get<bool>());
    EXPECT_GE(c["capsule"].get<int>(), 1);
  }
  EXPECT_EQ(j["collisions"], 0);
}

TEST(TeamCommand, GivenStartsAndADeployWithOutputs) {
  const fs::path dir = fs::temp_directory_path() / ("mdock_team_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CliResult r = RunMdock(
      "team --children 2 --child=2:1.4,0.6,-150 --deploy 1 --retrieve 2 "
      "--seed 3 --json --out " +
      dir.string() + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["children"][0]["job"], "deployed");
  EXPECT_EQ(j["children"][1]["job"], "stowed");
  for (const char* f : {"trajectory.csv", "states.csv", "events.csv", "summary.json",
                        "trajectories.png", "gantt.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  fs::remove_all(dir);
}

TEST(TeamCommand, VideoHasEveryCameraBesideTheTopDownView) {
  const fs::path dir =
      fs::temp_directory_path() / ("mdock_team_video_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const CliResult r = RunMdock("team --children 2 --profile ideal --max-time 3 --video " +
                               (dir / "team.mp4").string() + kWorld);
  // 3 s is too short: exit 3 (not done), and a 45-frame video two cameras high.
  EXPECT_EQ(r.exit_code, 3) << r.err;
  cv::VideoCapture video((dir / "team.mp4").string());
  ASSERT_TRUE(video.isOpened());
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  EXPECT_EQ(frame.rows, 480);
  EXPECT_GT(frame.cols, 480);
  EXPECT_GE(video.get(cv::CAP_PROP_FRAME_COUNT), 40);
  const CliResult bad = RunMdock("team --video " + (dir / "team.xyz").string() + kWorld);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("team.xyz"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

TEST(TeamCommand, BadInputIsOneLineAndExitTwo) {
  const char* cases[][2] = {
      {"team --children 4", "more children than the mother's 3 capsules"},
      {"team --children 2 --child=1:-1.5,0,0 --child=1:-1.5,1,0", "child 1 given twice"},
      {"team --children 2 --child=1:-1.5,0,0 --child=2:-1.5,0.05,0", "overlaps child 1"},
      {"team --children 2 --retrieve 3", "--retrieve: child 3 is not in the team"},
      {"team --children 2 --deploy 1 --retrieve 1", "cannot be both deployed and retrieved"},
      {"team --policy random", "--policy: 'random' is not fifo, nearest or priority"},
      {"team --child=1:nan,0,0", "not a finite number"},
      {"team --child=7:1,1,0", "ID in 1..3"},
  };
  for (const auto& c : cases) {
    const CliResult r = RunMdock(std::string(c[0]) + kWorld);
    EXPECT_EQ(r.exit_code, 2) << c[0] << ": " << r.err;
    EXPECT_NE(r.err.find(c[1]), std::string::npos) << c[0] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c[0] << ": " << r.err;
  }
}

}  // namespace
}  // namespace mdock::testing
