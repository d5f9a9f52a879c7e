// The team as processes over DDS on loopback (mdock world --children N, one mdock child
// --id i per child, mdock mother): it docks where `mdock team` docks, deploys and
// retrieves in one mission, every process exits cleanly, and bad teams are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "process_runner.hpp"

namespace mdock::testing {
namespace {

const std::string kConfig = std::string(MDOCK_SOURCE_DIR) + "/config/world.yaml";

struct TeamProcesses {
  TeamProcesses(int children, int domain, const std::string& name) {
    for (int id = 1; id <= children; ++id) {
      robots.push_back(std::make_unique<MdockProcess>(
          std::vector<std::string>{"child", "--config", kConfig, "--id", std::to_string(id),
                                   "--json"},
          domain, LogStem(name + "_child" + std::to_string(id))));
    }
    robots.push_back(std::make_unique<MdockProcess>(
        std::vector<std::string>{"mother", "--config", kConfig, "--json"}, domain,
        LogStem(name + "_mother")));
  }
  // SIGINT to every robot; each exits 0 with its counts.
  std::vector<nlohmann::json> Stop() {
    std::vector<nlohmann::json> stats;
    for (auto& r : robots) r->Signal(SIGINT);
    for (auto& r : robots) {
      const std::optional<int> code = r->Wait(5.0);
      EXPECT_EQ(code, std::optional<int>(0)) << r->err();
      stats.push_back(FirstJsonLine(r->out()));
    }
    return stats;
  }
  std::vector<std::unique_ptr<MdockProcess>> robots;  // the children by id, then the mother
};

TEST(DdsTeam, TwoChildrenDockWhereTheTeamDocksAndEveryProcessExitsCleanly) {
  const std::string mission = "--children 2 --seed 3";
  const CliResult local = RunMdock("team --config " + kConfig + " " + mission + " --json");
  ASSERT_EQ(local.exit_code, 0) << local.err;
  ASSERT_TRUE(FirstJsonLine(local.out)["success"].get<bool>());

  constexpr int kDomain = 96;
  TeamProcesses robots(2, kDomain, "team");
  const std::string out_dir = LogStem("team_out");
  std::filesystem::remove_all(out_dir);
  MdockProcess world(
      {"world", "--config", kConfig, "--children", "2", "--seed", "3", "--json", "--out", out_dir},
      kDomain, LogStem("team_world"));
  const std::optional<int> code = world.Wait(240.0);
  ASSERT_TRUE(code.has_value()) << "mdock world --children 2 did not finish in 240 s";
  EXPECT_EQ(*code, 0) << world.err();
  const nlohmann::json summary = FirstJsonLine(world.out());
  ASSERT_TRUE(summary.is_object()) << world.out() << world.err();
  EXPECT_TRUE(summary["success"].get<bool>()) << summary.dump();
  EXPECT_EQ(summary["collisions"], 0);
  // `mdock team --json`'s object, plus the transport's counts.
  for (const char* key : {"time_s", "children", "mother_rotation_rad", "frames", "policy", "seed"})
    EXPECT_TRUE(summary.contains(key)) << key;
  std::set<int> capsules;
  for (const nlohmann::json& c : summary["children"]) {
    EXPECT_EQ(c["job"], "stowed") << c.dump();
    EXPECT_TRUE(c["entered_directed"].get<bool>()) << c.dump();
    // Eq. 8's bounds at the entry (0.817 cm, 2.556 deg), as the in-process runs have them.
    EXPECT_LT(std::abs(c["final_dxe_cm"].get<double>()), 0.817) << c.dump();
    EXPECT_LT(std::abs(c["final_dalpha_deg"].get<double>()), 2.556) << c.dump();
    capsules.insert(c["capsule"].get<int>());
  }
  EXPECT_EQ(capsules.size(), 2u) << "two children in one capsule";
  EXPECT_GT(summary["transport"]["images_published"].get<int>(), 200);
  EXPECT_EQ(summary["transport"]["bad_messages"], 0);
  for (const char* file :
       {"trajectory.csv", "states.csv", "events.csv", "summary.json", "trajectories.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out_dir + "/" + file)) << file;
  }
  const std::string events = ReadAll(out_dir + "/events.csv");
  // Who is served first depends on when each asks; both are, one after the other.
  EXPECT_NE(events.find(",station,queueing,serving,"), std::string::npos) << events;
  EXPECT_NE(events.find(",mother,aligning,directing,\"C3"), std::string::npos) << events;
  EXPECT_NE(events.find(",station,serving,stowing,\"child docked"), std::string::npos) << events;
  for (const char* child : {",child_1,matching,directed,\"C3", ",child_2,matching,directed,\"C3"})
    EXPECT_NE(events.find(child), std::string::npos) << child << "\n" << events;
  EXPECT_NE(events.find("into capsule"), std::string::npos) << events;

  const std::vector<nlohmann::json> stats = robots.Stop();
  ASSERT_EQ(stats.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(stats[i]["child_id"], i + 1) << stats[i].dump();
    EXPECT_EQ(stats[i]["state"], "docked") << stats[i].dump();
  }
  EXPECT_EQ(stats[2]["team"]["station_state"], "done") << stats[2].dump();
  EXPECT_EQ(stats[2]["team"]["mission_id"], summary["transport"]["docking_id"]);
  EXPECT_GT(stats[2]["team"]["messages_taken"].get<int>(), 100);
  // Each taken is accounted for exactly once.
  const nlohmann::json& team = stats[2]["team"];
  EXPECT_EQ(team["messages_taken"].get<int>(),
            team["superseded"].get<int>() + team["cleared"].get<int>() +
                team["pending"].get<int>() + team["stepped"].get<int>())
      << team.dump();
  EXPECT_EQ(stats[2]["malformed"], 0);
}

TEST(DdsTeam, ADeployAndARetrieveInOneMission) {
  constexpr int kDomain = 97;
  TeamProcesses robots(2, kDomain, "deploy");
  MdockProcess world({"world", "--config", kConfig, "--children", "2", "--deploy", "1",
                      "--retrieve", "2", "--seed", "4", "--json"},
                     kDomain, LogStem("deploy_world"));
  const std::optional<int> code = world.Wait(240.0);
  ASSERT_TRUE(code.has_value()) << "mdock world did not finish in 240 s";
  EXPECT_EQ(*code, 0) << world.err();
  const nlohmann::json summary = FirstJsonLine(world.out());
  ASSERT_TRUE(summary.is_object()) << world.out() << world.err();
  EXPECT_TRUE(summary["success"].get<bool>()) << summary.dump();
  EXPECT_EQ(summary["children"][0]["job"], "deployed") << summary.dump();
  EXPECT_EQ(summary["children"][0]["capsule"], 0) << "a deployed child is on the floor";
  EXPECT_EQ(summary["children"][1]["job"], "stowed") << summary.dump();
  const std::vector<nlohmann::json> stats = robots.Stop();
  EXPECT_EQ(stats[0]["state"], "undocked") << stats[0].dump();
  EXPECT_EQ(stats[1]["state"], "docked") << stats[1].dump();
}

TEST(DdsTeam, TheWorldRefusesABadTeamInOneLine) {
  const struct {
    std::string args, message;
  } cases[] = {
      {"--children 4", "--children 4: more children than the mother's 3 capsules"},
      {"--children 2 --child=3:-1.2,0.5,170", "--child 3:-1.2,0.5,170: expected ID:X,Y,YAW"},
      {"--children 2 --child=1:-1.2,0.5,170 --child=2:-1.2,0.5,170", "overlaps child 1"},
      {"--children 2 --retrieve 3", "--retrieve: child 3 is not in the team"},
      {"--children 2 --policy fastest", "--policy: 'fastest' is not fifo, nearest or priority"},
      {"--children 2 --undock", "--undock is for one child"},
      {"--children 2 --room-moved-out 1.3", "--room-moved-out is a single child's"},
      {"--retrieve 1", "--retrieve and --deploy are a team's"},
      {"--child=-1.2,0.5,170 --child=-1.6,0.6,160", "--child given 2 times for one child"},
  };
  for (const auto& c : cases) {
    const CliResult r = RunMdock("world --config " + kConfig + " " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(CountLines(r.err), 1) << c.args << ": " << r.err;
  }
}

TEST(DdsTeam, TheWorldSaysWhichRobotIsMissing) {
  constexpr int kDomain = 98;
  MdockProcess child({"child", "--config", kConfig, "--id", "1"}, kDomain, LogStem("missing_c1"));
  MdockProcess world({"world", "--config", kConfig, "--children", "2", "--wait", "3"}, kDomain,
                     LogStem("missing_world"));
  EXPECT_EQ(world.Wait(30.0), std::optional<int>(1));
  EXPECT_NE(world.err().find("no child 2 after 3 s"), std::string::npos) << world.err();
  EXPECT_NE(world.err().find("mdock child --id 2"), std::string::npos) << world.err();
  child.Signal(SIGINT);
  EXPECT_EQ(child.Wait(5.0), std::optional<int>(0)) << child.err();
}

}  // namespace
}  // namespace mdock::testing
