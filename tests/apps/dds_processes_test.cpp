// The docking as three processes over DDS on loopback (mdock world, child, mother): it
// docks where `mdock simulate` does and every process exits cleanly; the watchdogs stop
// the robots when their inputs die; the world refuses robots that are not ready.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "geometry_msgs/msg/Twist.h"
#include "mdock/sim/calibration_run.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/world_config.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/topics.hpp"
#include "mdock_msgs/msg/ImageFeatures.h"
#include "mdock_msgs/msg/TaskState.h"
#include "process_runner.hpp"

namespace mdock::testing {
namespace {

namespace tp = transport;

const std::string kConfig = std::string(MDOCK_SOURCE_DIR) + "/config/world.yaml";
const std::string kStart = "--child=-1.6,0.6,160";

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The processes' default: loopback only (the test's own participant must match it).
dds_domainid_t LoopbackDomain(int domain) {
  tp::UseLoopbackUnlessConfigured();
  return static_cast<dds_domainid_t>(domain);
}

// Records a Twist topic as (steady time, linear.x, angular.z).
struct TwistSample {
  double t_s, v, omega;
};
class TwistRecorder {
 public:
  TwistRecorder(int domain, const tp::Topic<tp::wire::Twist>& topic)
      : participant_(LoopbackDomain(domain)), reader_(tp::MakeReader(participant_, topic, "")) {}
  // Takes what has arrived; waits up to timeout_s for the first.
  void Poll(double timeout_s) {
    reader_.Wait(static_cast<dds_duration_t>(timeout_s * 1e9));
    geometry_msgs_msg_dds__Twist_ t{};
    while (reader_.Take(&t)) samples.push_back({Now(), t.linear.x, t.angular.z});
  }
  std::vector<TwistSample> samples;

 private:
  tp::Participant participant_;
  tp::Reader<tp::wire::Twist> reader_;
};

TEST(DdsProcesses, ThreeProcessesDockWhereSimulateDocksAndExitCleanlyAndDockAgain) {
  // The same start in one process first.
  const sim::WorldConfig world = sim::LoadWorldConfig(kConfig);
  sim::RunOptions options;
  options.child_start_M = {-1.6, 0.6, 160.0 * M_PI / 180.0};
  const control::Calibration calibration = sim::CalibrateInSimulation(world).calibration;
  ASSERT_TRUE(sim::RunDocking(world, calibration, options).success);

  constexpr int kDomain = 91;
  MdockProcess child({"child", "--config", kConfig, "--json"}, kDomain, LogStem("dock_child"));
  MdockProcess mother({"mother", "--config", kConfig, "--json"}, kDomain, LogStem("dock_mother"));
  const std::string out_dir = LogStem("dock_out");
  std::filesystem::remove_all(out_dir);
  MdockProcess run(
      {"world", "--config", kConfig, kStart, "--seed", "1", "--json", "--out", out_dir}, kDomain,
      LogStem("dock_world"));
  ASSERT_TRUE(child.started() && mother.started() && run.started());
  const std::optional<int> world_exit = run.Wait(120.0);
  ASSERT_TRUE(world_exit.has_value()) << "mdock world did not finish in 120 s";
  EXPECT_EQ(*world_exit, 0) << run.err();
  const nlohmann::json summary = FirstJsonLine(run.out());
  ASSERT_TRUE(summary.is_object()) << run.out() << run.err();
  EXPECT_TRUE(summary["success"].get<bool>()) << summary.dump();
  EXPECT_EQ(summary["failure"], "none");
  // The same object as `mdock simulate --json`, plus the transport's counts.
  for (const char* key : {"time_s", "child_path_m", "mother_rotation_rad", "final_dxe_cm", "frames",
                          "frames_found", "link", "mode", "seed", "start", "trial", "world"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_GT(summary["frames_found"].get<int>(), 50);
  EXPECT_GT(summary["transport"]["images_published"].get<int>(), 100);
  // Eq. 8's bounds at the entry, as the in-process runs have them (0.817 cm, 2.556 deg).
  EXPECT_LT(std::abs(summary["final_dxe_cm"].get<double>()), 0.817);
  EXPECT_LT(std::abs(summary["final_dalpha_deg"].get<double>()), 2.556);

  // --out: the records and plots of `simulate --out`, the features rows from the child's
  // messages matched to their frames.
  for (const char* file : {"trajectory.csv", "features.csv", "states.csv", "events.csv",
                           "summary.json", "trajectory.png", "features.png", "states.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out_dir + "/" + file)) << file;
  }
  const int frames = summary["frames"].get<int>();
  EXPECT_EQ(CountLines(ReadAll(out_dir + "/trajectory.csv")), frames + 1);
  // Its kh is the child's roll-corrected one, and the plot says so.
  EXPECT_EQ(nlohmann::json::parse(ReadAll(out_dir + "/summary.json"))["features_kh"],
            "roll_corrected");
  const std::string features_csv = ReadAll(out_dir + "/features.csv");
  EXPECT_GE(CountLines(features_csv), frames - 5) << "features not matched to their frames";
  const std::string events = ReadAll(out_dir + "/events.csv");
  EXPECT_NE(events.find(",child,matching,directed,C3"), std::string::npos) << events;
  EXPECT_NE(events.find(",mother,lifting,holding,"), std::string::npos) << events;

  // A second world for the same robots: they start afresh on its docking (left docked and
  // holding by the first) and dock again.
  MdockProcess again({"world", "--config", kConfig, kStart, "--seed", "2", "--json"}, kDomain,
                     LogStem("dock_world2"));
  ASSERT_EQ(again.Wait(120.0), std::optional<int>(0)) << again.err();
  const nlohmann::json second = FirstJsonLine(again.out());
  ASSERT_TRUE(second.is_object()) << again.out();
  EXPECT_TRUE(second["success"].get<bool>()) << second.dump();
  EXPECT_NE(second["transport"]["docking_id"], summary["transport"]["docking_id"]);
  // The link's counts are this docking's alone.
  EXPECT_EQ(second["link"]["sent"], second["link"]["delivered"]);
  EXPECT_LE(second["link"]["sent"].get<int>(), second["frames"].get<int>() + 1);
  EXPECT_NE(child.err().find("starting afresh (was docked)"), std::string::npos) << child.err();
  EXPECT_NE(mother.err().find("starting afresh (was holding)"), std::string::npos) << mother.err();
  // Each world asked for its docking through her Dock action (child 0), and each goal
  // succeeded when she held the child; the dockings were the ids she named.
  const std::string log = mother.err();
  const std::regex done(R"(dock goal [0-9a-f]{32} succeeded: none \(0\))");
  const auto succeeded = static_cast<std::size_t>(
      std::distance(std::sregex_iterator(log.begin(), log.end(), done), std::sregex_iterator()));
  EXPECT_NE(log.find("accepted: mission " + second["transport"]["docking_id"].dump()),
            std::string::npos)
      << log;
  EXPECT_EQ(succeeded, 2u) << log;

  child.Signal(SIGINT);
  mother.Signal(SIGTERM);
  const std::optional<int> child_exit = child.Wait(5.0), mother_exit = mother.Wait(5.0);
  ASSERT_TRUE(child_exit.has_value() && mother_exit.has_value()) << "a robot ignored its signal";
  EXPECT_EQ(*child_exit, 0) << child.err();
  EXPECT_EQ(*mother_exit, 0) << mother.err();
  const nlohmann::json child_stats = FirstJsonLine(child.out());
  const nlohmann::json mother_stats = FirstJsonLine(mother.out());
  ASSERT_TRUE(child_stats.is_object() && mother_stats.is_object()) << child.out() << mother.out();
  EXPECT_EQ(child_stats["state"], "docked");
  EXPECT_EQ(mother_stats["state"], "holding");
  // Reliable on loopback: every features message the child sent was taken, none twice.
  EXPECT_EQ(mother_stats["messages_taken"], child_stats["features_sent"]);
  EXPECT_EQ(mother_stats["rejected"], 0);
  // And each one taken is accounted for exactly once, over both dockings.
  const auto count = [&](const char* key) { return mother_stats.at(key).get<std::uint64_t>(); };
  EXPECT_EQ(count("messages_taken"), count("superseded") + count("pending") + count("accepted") +
                                         count("rejected") + count("dropped_at_restart"))
      << mother_stats.dump();
  EXPECT_GT(mother_stats["latency_ms"]["count"].get<int>(), 100);
}

TEST(DdsProcesses, MotherStopsTurningWhenTheChildDies) {
  constexpr int kDomain = 92;
  TwistRecorder mother_cmd(kDomain, tp::topics::kMotherCmdVel);
  MdockProcess child({"child", "--config", kConfig}, kDomain, LogStem("wd_child"));
  MdockProcess mother({"mother", "--config", kConfig, "--feature-timeout", "0.3"}, kDomain,
                      LogStem("wd_mother"));
  MdockProcess run({"world", "--config", kConfig, kStart, "--json"}, kDomain, LogStem("wd_world"));
  // Wait until she has been turning (aligning) for half a second.
  double turning_since = -1;
  const double give_up = Now() + 60.0;
  while (Now() < give_up) {
    mother_cmd.Poll(0.05);
    if (mother_cmd.samples.empty()) continue;
    const bool turning = std::abs(mother_cmd.samples.back().omega) > 0.01;
    if (!turning) turning_since = -1;
    if (turning && turning_since < 0) turning_since = Now();
    if (turning_since > 0 && Now() - turning_since > 0.5) break;
  }
  ASSERT_GT(turning_since, 0) << "the mother never turned: " << mother.err();
  child.Signal(SIGKILL);
  const double killed_at = Now();
  const std::size_t first = mother_cmd.samples.size();
  while (Now() < killed_at + 1.5) mother_cmd.Poll(0.02);
  // Zero within the feature timeout plus 200 ms, and zero from then on.
  double zero_at = -1;
  for (std::size_t i = first; i < mother_cmd.samples.size(); ++i) {
    const TwistSample& s = mother_cmd.samples[i];
    if (zero_at < 0 && s.omega == 0.0) zero_at = s.t_s;
    if (zero_at >= 0)
      EXPECT_EQ(s.omega, 0.0) << "turning again " << s.t_s - killed_at << " s after the kill";
  }
  ASSERT_GE(zero_at, 0) << "the mother kept turning";
  EXPECT_LE(zero_at - killed_at, 0.3 + 0.2);
  EXPECT_EQ(*child.Wait(1.0), 128 + SIGKILL);
  mother.Signal(SIGTERM);
  run.Signal(SIGTERM);
  EXPECT_EQ(mother.Wait(5.0), std::optional<int>(0));
}

TEST(DdsProcesses, ChildStopsWhenItsFramesStopAndOnSigterm) {
  constexpr int kDomain = 93;
  TwistRecorder child_cmd(kDomain, tp::topics::kChildCmdVel);
  MdockProcess child({"child", "--config", kConfig, "--input-timeout", "0.2"}, kDomain,
                     LogStem("stale_child"));
  MdockProcess mother({"mother", "--config", kConfig}, kDomain, LogStem("stale_mother"));
  MdockProcess run({"world", "--config", kConfig, kStart}, kDomain, LogStem("stale_world"));
  const double give_up = Now() + 60.0;
  while (Now() < give_up) {
    child_cmd.Poll(0.05);
    if (!child_cmd.samples.empty() && std::abs(child_cmd.samples.back().v) > 0.01) break;
  }
  ASSERT_FALSE(child_cmd.samples.empty());
  ASSERT_GT(std::abs(child_cmd.samples.back().v), 0.01) << "the child never drove: " << child.err();
  // The camera (the world) dies.
  run.Signal(SIGKILL);
  const double killed_at = Now();
  const std::size_t first = child_cmd.samples.size();
  while (Now() < killed_at + 1.0) child_cmd.Poll(0.02);
  double zero_at = -1;
  for (std::size_t i = first; i < child_cmd.samples.size() && zero_at < 0; ++i) {
    if (child_cmd.samples[i].v == 0.0 && child_cmd.samples[i].omega == 0.0)
      zero_at = child_cmd.samples[i].t_s;
  }
  ASSERT_GE(zero_at, 0) << "no zero command after the frames stopped";
  EXPECT_LE(zero_at - killed_at, 0.2 + 0.2);
  EXPECT_EQ(child_cmd.samples.back().v, 0.0);
  child.Signal(SIGTERM);
  EXPECT_EQ(child.Wait(5.0), std::optional<int>(0));
  child_cmd.Poll(0.2);
  EXPECT_EQ(child_cmd.samples.back().v, 0.0);
  EXPECT_NE(child.err().find("zero velocity"), std::string::npos) << child.err();
  mother.Signal(SIGINT);
  EXPECT_EQ(mother.Wait(5.0), std::optional<int>(0));
}

TEST(DdsProcesses, WorldRefusesMissingOrMismatchedRobots) {
  constexpr int kDomain = 94;
  {
    MdockProcess alone({"world", "--config", kConfig, "--wait", "1"}, kDomain,
                       LogStem("alone_world"));
    EXPECT_EQ(alone.Wait(20.0), std::optional<int>(1));
    EXPECT_NE(alone.err().find("no child after 1 s"), std::string::npos) << alone.err();
  }
  MdockProcess child({"child", "--config", kConfig, "--mode", "independent"}, kDomain,
                     LogStem("mode_child"));
  MdockProcess mother({"mother", "--config", kConfig}, kDomain, LogStem("mode_mother"));
  MdockProcess run({"world", "--config", kConfig, "--wait", "20"}, kDomain, LogStem("mode_world"));
  EXPECT_EQ(run.Wait(30.0), std::optional<int>(2));
  EXPECT_NE(run.err().find("--mode coordinated, but mdock child runs independent"),
            std::string::npos)
      << run.err();
  child.Signal(SIGINT);
  mother.Signal(SIGINT);
  EXPECT_EQ(child.Wait(5.0), std::optional<int>(0));
  EXPECT_EQ(mother.Wait(5.0), std::optional<int>(0));
}

// A video as a camera would record it: the child 0.6 m in front of the station, facing it.
std::string WriteCameraVideo(const std::string& path, const cv::Size& size) {
  const sim::WorldConfig world = sim::LoadWorldConfig(kConfig);
  sim::CameraRenderer renderer(world.world, world.system.intrinsics());
  const sim::Pose2 X_WK = sim::StartAroundMother(world, 0.6, M_PI, 0.0);
  const Eigen::Isometry3d X_WC =
      sim::ChildCameraPose(world.world.child, world.system.camera.tilt_deg * M_PI / 180.0, X_WK);
  cv::VideoWriter video(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15.0, size);
  EXPECT_TRUE(video.isOpened()) << path;
  cv::Mat bgr, resized;
  for (int i = 0; i < 30; ++i) {
    renderer.Render(X_WC, sim::Pose2{}, sim::Photometry{}, static_cast<std::uint64_t>(i), bgr);
    if (bgr.size() != size) {
      cv::resize(bgr, resized, size);
      video.write(resized);
    } else {
      video.write(bgr);
    }
  }
  return path;
}

TEST(DdsProcesses, ChildRunsOnAVideoFileAsItsCamera) {
  constexpr int kDomain = 95;
  const std::string video = WriteCameraVideo(LogStem("camera") + ".avi", {640, 480});
  const tp::Participant participant(LoopbackDomain(kDomain));
  const auto features = tp::MakeReader(participant, tp::topics::kChildFeatures, "");
  MdockProcess child({"child", "--config", kConfig, "--camera", video, "--json"}, kDomain,
                     LogStem("camera_child"));
  int received = 0, found = 0;
  std::uint32_t last_seq = 0;
  const double give_up = Now() + 20.0;
  mdock_msgs_msg_dds__ImageFeatures_ m{};
  while (Now() < give_up && child.err().find("no more frames") == std::string::npos) {
    features.Wait(DDS_MSECS(50));
    while (features.Take(&m)) {
      ++received;
      if (m.found) ++found;
      // The first may come after a few sent before the subscription matched (volatile).
      if (last_seq != 0) EXPECT_EQ(m.seq, last_seq + 1) << "features lost or out of order";
      last_seq = m.seq;
      // Head-on at 0.6 m: Ih near the image's centre column, H_GS level.
      if (m.found) {
        EXPECT_NEAR(m.uh_px, 319.5, 20.0);
        EXPECT_NEAR(m.kh, 0.0, 0.02);
      }
    }
  }
  dds_sample_free(&m, &mdock_msgs_msg_dds__ImageFeatures__desc, DDS_FREE_CONTENTS);
  EXPECT_NE(child.err().find("--camera " + video + ": no more frames"), std::string::npos)
      << child.err();
  // No world, so no wheel encoders: said, once, while it ran on the frames.
  EXPECT_NE(child.err().find("frames but no odometry on rt/child/odom"), std::string::npos)
      << child.err();
  // Every frame after the match, and the benchmark in every one.
  EXPECT_GE(received, 20);
  EXPECT_EQ(found, received);
  child.Signal(SIGINT);
  ASSERT_EQ(child.Wait(5.0), std::optional<int>(0)) << child.err();
  const nlohmann::json stats = FirstJsonLine(child.out());
  EXPECT_EQ(stats["frames"].get<int>(), 30);
  EXPECT_EQ(stats["state"], "approaching") << "C1 holds on a visible benchmark";
}

TEST(DdsProcesses, ChildRejectsCameraFramesOfTheWrongSize) {
  const std::string video = WriteCameraVideo(LogStem("small") + ".avi", {320, 240});
  MdockProcess child({"child", "--config", kConfig, "--camera", video, "--json"}, 96,
                     LogStem("small_child"));
  const double give_up = Now() + 20.0;
  while (Now() < give_up && child.err().find("no more frames") == std::string::npos) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  child.Signal(SIGTERM);
  ASSERT_EQ(child.Wait(5.0), std::optional<int>(0)) << child.err();
  const std::string err = child.err();
  EXPECT_NE(err.find("frame rejected: frame is 320x240, the configuration's camera 640x480"),
            std::string::npos)
      << err;
  // Said once, not once per frame.
  EXPECT_EQ(err.find("frame rejected"), err.rfind("frame rejected")) << err;
  const nlohmann::json stats = FirstJsonLine(child.out());
  EXPECT_EQ(stats["frames"].get<int>(), 0);
  EXPECT_EQ(stats["frames_rejected"].get<int>(), 30);
}

TEST(DdsProcesses, MotherActsOnEachFeaturesMessageOnceAndNeverOnALateOne) {
  constexpr int kDomain = 97;
  const tp::Participant participant(LoopbackDomain(kDomain));
  const auto features = tp::MakeWriter(participant, tp::topics::kChildFeatures, "");
  MdockProcess mother({"mother", "--config", kConfig, "--json"}, kDomain, LogStem("seq_mother"));
  const double give_up = Now() + 10.0;
  while (features.MatchedReaders() == 0 && Now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(features.MatchedReaders(), 1u);
  // 1, 2, 2 (duplicate), 1 (late), 3, 3 (duplicate), 4; each more than four steps apart
  // (15 Hz), so that she steps on each one alone.
  for (std::uint32_t seq : {1u, 2u, 2u, 1u, 3u, 3u, 4u}) {
    control::FeatureMessage m;
    m.seq = seq;
    m.capture_time_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    m.child_state = control::ChildState::kLinking;
    const mdock_msgs_msg_dds__ImageFeatures_ wire = tp::WireFromFeatureMessage(m);
    features.Write(wire);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  features.WaitForAcks(DDS_SECS(1));
  mother.Signal(SIGINT);
  ASSERT_EQ(mother.Wait(5.0), std::optional<int>(0)) << mother.err();
  const nlohmann::json stats = FirstJsonLine(mother.out());
  EXPECT_EQ(stats["messages_taken"], 7);
  EXPECT_EQ(stats["accepted"], 4);
  EXPECT_EQ(stats["rejected"], 3);
  // 300 ms apart: none superseded, none left unread, no restart.
  EXPECT_EQ(stats["superseded"], 0);
  EXPECT_EQ(stats["pending"], 0);
  EXPECT_EQ(stats["dropped_at_restart"], 0);
}

TEST(DdsProcesses, MotherWaitsForTheChildWithoutRunningHerTimeouts) {
  // A linking timeout of 0.5 s: were her machine running before the child appears, she
  // would fail within a second.
  const std::string config = LogStem("short_linking") + ".yaml";
  {
    std::ifstream in(kConfig);
    std::ofstream out(config);
    std::string line;
    int replaced = 0;
    while (std::getline(in, line)) {
      const std::size_t at = line.find("timeouts: {linking_s: 75,");
      if (at != std::string::npos) {
        line.replace(at, 25, "timeouts: {linking_s: 0.5,");
        ++replaced;
      }
      out << line << "\n";
    }
    ASSERT_EQ(replaced, 1) << "config/world.yaml no longer spells the mother's linking timeout so";
  }
  constexpr int kDomain = 98;
  const tp::Participant participant(LoopbackDomain(kDomain));
  const auto states = tp::MakeReader(participant, tp::topics::kMotherTaskState, "");
  const auto cmd = tp::MakeReader(participant, tp::topics::kMotherCmdVel, "");
  MdockProcess mother({"mother", "--config", config, "--calibration",
                       std::string(MDOCK_SOURCE_DIR) + "/config/calibration.yaml"},
                      kDomain, LogStem("waiting_mother"));
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  tp::Sample<mdock_msgs_msg_dds__TaskState_> state;
  int reports = 0;
  std::string last_state;
  while (states.Take(state.get())) {
    ++reports;
    last_state = state->state_name;
    EXPECT_EQ(state->steps, 0u);
  }
  EXPECT_GT(reports, 5) << mother.err();
  EXPECT_EQ(last_state, "linking");
  geometry_msgs_msg_dds__Twist_ t{};
  int twists = 0;
  while (cmd.Take(&t)) {
    ++twists;
    EXPECT_EQ(t.angular.z, 0.0);
  }
  EXPECT_GT(twists, 5);
  mother.Signal(SIGTERM);
  EXPECT_EQ(mother.Wait(5.0), std::optional<int>(0)) << mother.err();
}

TEST(DdsProcesses, TopicsAreListedAndDocumented) {
  const CliResult r = RunMdock("topics --json --namespace robots/a");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string readme = ReadAll(std::string(MDOCK_SOURCE_DIR) + "/README.md");
  int topics = 0, action_endpoints = 0;
  std::size_t start = 0;
  while (start < r.out.size()) {
    const std::size_t end = r.out.find('\n', start);
    const nlohmann::json t = nlohmann::json::parse(r.out.substr(start, end - start));
    start = end + 1;
    if (t.contains("action")) {
      // An action's endpoint: rq/rr/rt + its name; the action in the README's action table.
      ++action_endpoints;
      const std::string action = t["action"].get<std::string>();
      EXPECT_EQ(action.rfind("/robots/a/mother/", 0), 0u) << action;
      EXPECT_NE(t["topic"].get<std::string>().find(action + "/_action/"), std::string::npos);
      const std::string row = "| `" + action.substr(std::string("/robots/a").size()) + "` | `" +
                              t["action_type"].get<std::string>() + "` |";
      EXPECT_NE(readme.find(row), std::string::npos) << row << " is not in the README";
      continue;
    }
    ++topics;
    const std::string name =
        t["ros_name"].get<std::string>().substr(std::string("/robots/a/").size());
    EXPECT_EQ(t["topic"], "rt/robots/a/" + name);
    // The README's topic table has a row for it, with its ROS 2 type.
    const std::size_t row = readme.find("| `" + name + "` | `");
    ASSERT_NE(row, std::string::npos) << name << " is not in the README's topic table";
    std::string type = t["type"].get<std::string>();  // pkg::msg::dds_::Name_ -> pkg/msg/Name
    type = type.substr(0, type.find("::")) + "/msg/" +
           type.substr(type.rfind("::") + 2, type.size() - type.rfind("::") - 3);
    EXPECT_EQ(readme.compare(row + name.size() + 8, type.size(), type), 0) << name << ": " << type;
  }
  EXPECT_EQ(topics, 17);
  EXPECT_EQ(action_endpoints, 4 * 8);  // three services' two topics, feedback, status
  // A team's child speaks on its own namespace.
  const CliResult team = RunMdock("topics --json --child-id 2");
  ASSERT_EQ(team.exit_code, 0) << team.err;
  EXPECT_NE(team.out.find("\"topic\":\"rt/child_2/cmd_vel\""), std::string::npos) << team.out;
  EXPECT_NE(team.out.find("\"topic\":\"rt/mother/status\""), std::string::npos) << team.out;
}

TEST(DdsProcesses, ChildRejectsACameraItCannotOpen) {
  const CliResult r = RunMdock("child --config " + kConfig + " --camera /nonexistent/video.mp4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--camera /nonexistent/video.mp4: cannot open"), std::string::npos) << r.err;
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  // A file OpenCV opens but cannot decode a frame from (here text): refused at once, not a
  // robot that runs on with "no more frames".
  const std::string text = LogStem("not_a_video") + ".png";
  {
    std::ofstream out(text);
    out << "not an image\n";
  }
  const CliResult t = RunMdock("child --config " + kConfig + " --camera " + text);
  EXPECT_EQ(t.exit_code, 2) << t.err;
  EXPECT_NE(t.err.find("no frame could be read from it"), std::string::npos) << t.err;
  EXPECT_EQ(CountLines(t.err), 1) << t.err;
}

TEST(DdsProcesses, AChildStartedAloneSaysWhatItWaitsFor) {
  MdockProcess child({"child", "--config", kConfig}, 95, LogStem("alone_child"));
  std::this_thread::sleep_for(std::chrono::milliseconds(4500));
  child.Signal(SIGINT);
  EXPECT_EQ(child.Wait(5.0), std::optional<int>(0));
  EXPECT_NE(child.err().find("waiting for frames on rt/child/camera/image_raw (zero velocity)"),
            std::string::npos)
      << child.err();
}

}  // namespace
}  // namespace mdock::testing
