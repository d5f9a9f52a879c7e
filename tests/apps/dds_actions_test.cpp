// The mother's ROS 2 actions over DDS on loopback, with the team's processes (mdock world
// --serve --children 3, one mdock child --id i each, mdock mother) and `mdock request`:
// a retrieve of two children with their feedback in order and results whose codes match
// what the world judged, and a deploy of one to a target pose whose client is killed; refusals with
// their codes; a second goal while one runs rejected; a cancel that halts the team; a client on the
// raw Cyclone C API written from the public layout only; and the mother killed mid-goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "process_runner.hpp"

namespace mdock::testing {
namespace {

const std::string kConfig = std::string(MDOCK_SOURCE_DIR) + "/config/world.yaml";
constexpr int kDomain = 93;

std::vector<nlohmann::json> JsonLines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line.front() == '{') out.push_back(nlohmann::json::parse(line));
  return out;
}

// The progress lines' mission times ("   12.3 s  serving 1: ..."), in the order printed.
std::vector<double> ProgressTimes(const std::string& err) {
  std::vector<double> t;
  const std::regex line(R"(^\s*([0-9]+\.[0-9]) s  )");
  std::istringstream in(err);
  std::string s;
  std::smatch m;
  while (std::getline(in, s))
    if (std::regex_search(s, m, line)) t.push_back(std::stod(m[1]));
  return t;
}

const nlohmann::json& Child(const nlohmann::json& summary_or_result, int id, const char* key) {
  for (const nlohmann::json& c : summary_or_result["children"])
    if (c[key].get<int>() == id) return c;
  static const nlohmann::json none;
  return none;
}

std::unique_ptr<MdockProcess> Request(const std::vector<std::string>& args,
                                      const std::string& name) {
  std::vector<std::string> a = {"request"};
  a.insert(a.end(), args.begin(), args.end());
  return std::make_unique<MdockProcess>(a, kDomain, LogStem(name));
}

TEST(DdsActions, RetrieveDeployRefuseCancelRawClientAndMotherLost) {
  // One Cyclone configuration for every process, the raw client's too: mdock's loopback
  // default (mdock keeps a CYCLONEDDS_URI the user set).
  ::setenv("CYCLONEDDS_URI",
           "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
           "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
           "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>32"
           "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
           "</Domain></CycloneDDS>",
           1);
  std::vector<std::unique_ptr<MdockProcess>> children;
  for (int id = 1; id <= 3; ++id) {
    children.push_back(std::make_unique<MdockProcess>(
        std::vector<std::string>{"child", "--config", kConfig, "--id", std::to_string(id)}, kDomain,
        LogStem("act_child" + std::to_string(id))));
  }
  auto mother = std::make_unique<MdockProcess>(
      std::vector<std::string>{"mother", "--config", kConfig}, kDomain, LogStem("act_mother"));
  MdockProcess world({"world", "--config", kConfig, "--serve", "--children", "3", "--deploy", "3",
                      "--seed", "4", "--json"},
                     kDomain, LogStem("act_world"));

  // 1. Retrieve children 1 and 2.
  auto retrieve = Request({"retrieve", "1,2", "--json", "--wait", "30"}, "act_retrieve");
  ASSERT_EQ(retrieve->Wait(240.0), std::optional<int>(0)) << retrieve->err() << world.err();
  const nlohmann::json r1 = FirstJsonLine(retrieve->out());
  EXPECT_EQ(r1["status"], "succeeded") << r1.dump();
  EXPECT_EQ(r1["error_code"], 0);
  const std::vector<double> times = ProgressTimes(retrieve->err());
  ASSERT_GE(times.size(), 5u) << retrieve->err();
  for (std::size_t k = 1; k < times.size(); ++k) EXPECT_LE(times[k - 1], times[k]) << k;
  // 2. Deploy child 3 to a pose behind her left; its client killed once the goal runs:
  // the mission goes on without it (no client needed), to the world's judgement.
  auto deploy = Request({"deploy", "3", "--to", "-1.2,0.8,90", "--json"}, "act_deploy");
  for (int i = 0; i < 100 && deploy->err().find("accepted") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_NE(deploy->err().find("accepted"), std::string::npos) << deploy->err();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  deploy->Signal(SIGKILL);
  std::vector<nlohmann::json> judged;
  for (int i = 0; i < 1200 && judged.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    judged = JsonLines(world.out());
  }
  ASSERT_GE(judged.size(), 2u) << world.out() << world.err();
  for (int id : {1, 2}) {
    const nlohmann::json& c = Child(judged[0], id, "id");
    EXPECT_EQ(c["job"], "stowed") << c.dump();
    EXPECT_EQ(c["success"].get<bool>(), Child(r1, id, "child_id")["success"].get<bool>());
    EXPECT_EQ(c["capsule"], Child(r1, id, "child_id")["capsule"].get<int>() + 1) << c.dump();
  }
  EXPECT_EQ(judged[0]["mission_id"], r1["mission_id"]);
  const nlohmann::json& deployed = Child(judged[1], 3, "id");
  EXPECT_EQ(deployed["job"], "deployed") << judged[1].dump();
  EXPECT_LT(deployed["park_error_m"].get<double>(), 0.10) << deployed.dump();
  EXPECT_LT(std::abs(deployed["park_yaw_error_deg"].get<double>()), 8.0) << deployed.dump();
  // Her own word on the goal whose client was gone: it ran to its end.
  EXPECT_TRUE(std::regex_search(mother->err(), std::regex("deploy goal [0-9a-f]+ succeeded")))
      << mother->err();

  // 3. Refusals, each with its code: no child 5 on the network; child 3 in no capsule.
  auto unknown = Request({"retrieve", "5", "--json"}, "act_unknown");
  ASSERT_EQ(unknown->Wait(30.0), std::optional<int>(1)) << unknown->err();
  EXPECT_EQ(FirstJsonLine(unknown->out())["error_code"], 901) << unknown->out();
  EXPECT_EQ(FirstJsonLine(unknown->out())["status"], "aborted");
  auto empty = Request({"deploy", "3", "--json"}, "act_empty");
  ASSERT_EQ(empty->Wait(30.0), std::optional<int>(1)) << empty->err();
  EXPECT_EQ(FirstJsonLine(empty->out())["error_code"], 908) << empty->out();

  // 4. While child 3 approaches: a second goal is rejected, and a cancel halts the team.
  auto running = Request({"retrieve", "3", "--json"}, "act_running");
  std::this_thread::sleep_for(std::chrono::seconds(4));
  auto second = Request({"deploy", "1"}, "act_second");
  ASSERT_EQ(second->Wait(30.0), std::optional<int>(1)) << second->err();
  EXPECT_NE(second->err().find("rejected"), std::string::npos) << second->err();
  running->Signal(SIGINT);
  ASSERT_EQ(running->Wait(15.0), std::optional<int>(1)) << running->err();
  EXPECT_EQ(FirstJsonLine(running->out())["status"], "canceled") << running->out();
  EXPECT_EQ(FirstJsonLine(running->out())["error_code"], 911);
  EXPECT_NE(running->err().find("cancel accepted"), std::string::npos) << running->err();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_NE(world.err().find("canceled: every robot holds still"), std::string::npos)
      << world.err();

  // 5. A client written from the public layout only retrieves child 3.
  MdockProcess raw(MDOCK_RAW_ACTION_CLIENT,
                   {"--domain", std::to_string(kDomain), "--timeout", "120", "3"}, kDomain,
                   LogStem("act_raw"));
  ASSERT_EQ(raw.Wait(180.0), std::optional<int>(0)) << raw.out() << raw.err();
  EXPECT_NE(raw.out().find("accepted"), std::string::npos) << raw.out();
  EXPECT_NE(raw.out().find("feedback"), std::string::npos) << raw.out();
  EXPECT_NE(raw.out().find("result status=4 error_code=0"), std::string::npos) << raw.out();

  // 6. The mother killed mid-goal: the client says so within about a second, non-zero.
  auto lost = Request({"deploy", "3"}, "act_lost");
  std::this_thread::sleep_for(std::chrono::seconds(4));
  const auto killed_at = std::chrono::steady_clock::now();
  mother->Signal(SIGKILL);
  const std::optional<int> code = lost->Wait(5.0);
  const double after_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  ASSERT_EQ(code, std::optional<int>(3)) << lost->err();
  EXPECT_LT(after_s, 1.5) << lost->err();
  EXPECT_NE(lost->err().find("lost"), std::string::npos) << lost->err();

  world.Signal(SIGINT);
  EXPECT_EQ(world.Wait(10.0), std::optional<int>(0)) << world.err();
  for (auto& c : children) c->Signal(SIGINT);
  for (auto& c : children) EXPECT_EQ(c->Wait(5.0), std::optional<int>(0)) << c->err();
}

// Without a platform reading (no world, no platform driver) her capsules are unknown: a
// retrieve waits the discovery grace, feedback "discovering", then ends no_platform (914)
// with the topic named.
TEST(DdsActions, AGoalWaitsForWhatItNamesThenSaysWhatIsMissing) {
  ::setenv("CYCLONEDDS_URI", "", 1);  // mdock's own loopback default
  MdockProcess child({"child", "--config", kConfig, "--id", "1"}, kDomain + 1,
                     LogStem("grace_child1"));
  MdockProcess mother({"mother", "--config", kConfig}, kDomain + 1, LogStem("grace_mother"));
  const auto asked_at = std::chrono::steady_clock::now();
  MdockProcess request({"request", "retrieve", "1", "--json", "--wait", "30"}, kDomain + 1,
                       LogStem("grace_request"));
  ASSERT_EQ(request.Wait(30.0), std::optional<int>(1)) << request.err() << mother.err();
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - asked_at).count();
  const nlohmann::json r = FirstJsonLine(request.out());
  EXPECT_EQ(r["status"], "aborted") << r.dump();
  EXPECT_EQ(r["error_code"], 914) << r.dump();
  EXPECT_NE(request.err().find("discovering"), std::string::npos) << request.err();
  EXPECT_NE(mother.err().find("rt/platform/state"), std::string::npos) << mother.err();
  EXPECT_GE(took_s, 3.0);
  mother.Signal(SIGINT);
  child.Signal(SIGINT);
  EXPECT_EQ(mother.Wait(10.0), std::optional<int>(0)) << mother.err();
  EXPECT_EQ(child.Wait(10.0), std::optional<int>(0)) << child.err();
}

// Bad arguments: one line naming what is wrong, exit 2, before any goal is sent.
TEST(DdsActions, RequestRefusesBadArgumentsInOneLine) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"retrieve", "9"}, "child id '9'"},
      {{"retrieve"}, "give child ids or all"},
      {{"dock", "1,2"}, "exactly one child id"},
      {{"deploy", "3", "--to", "1,2"}, "--to: expected X,Y,YAW"},
      {{"deploy", "3", "--to", "1,inf,0"}, "--to: 'inf' is not a finite number"},
      {{"deploy", "3,2", "--to", "-1.2,0.8,90"}, "--to: 1 poses for 2 child ids"},
      {{"deploy", "all", "--to", "-1.2,0.8,90"}, "--to: 1 poses for all"},
      {{"retrieve", "3", "--to", "-1.2,0.8,90"}, "--to is a deploy's only"},
  };
  for (const auto& [args, expected] : cases) {
    std::vector<std::string> a = {"request"};
    a.insert(a.end(), args.begin(), args.end());
    MdockProcess p(a, kDomain + 2, LogStem("bad_request"));
    ASSERT_EQ(p.Wait(10.0), std::optional<int>(2)) << expected << ": " << p.err();
    const std::string err = p.err();
    EXPECT_NE(err.find(expected), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

}  // namespace
}  // namespace mdock::testing
