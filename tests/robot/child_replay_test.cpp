// The replay files of robot/child_replay.hpp: every step's inputs and the child's
// configuration read back exactly as written, malformed lines refused; and a docking the
// simulator records replays, through a child robot given the recorded frames, to the same
// outputs.
#include "mdock/robot/child_replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "fixtures.hpp"

namespace mdock::robot {
namespace {

ChildInputs RandomInputs(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(-1e3, 1e3);
  std::uniform_int_distribution<int> bit(0, 1), byte(0, 255), beams(0, RangeScan::kMaxBeams);
  ChildInputs in;
  in.frame_stamp_s = x(rng), in.stamp_clock_s = x(rng), in.steady_s = x(rng), in.dt_s = x(rng);
  in.odometry = {x(rng), -0.0};
  in.platform.position = x(rng);
  in.platform.raised = bit(rng), in.platform.child_on_platform = bit(rng);
  in.platform.docking_id = 4000000000u;
  for (auto& c : in.platform.capsule_child) c = static_cast<std::uint8_t>(byte(rng));
  in.proximity.beams = beams(rng);
  for (int i = 0; i < in.proximity.beams; ++i) {
    in.proximity.range_m[i] = i % 3 == 0 ? std::numeric_limits<double>::infinity() : x(rng);
  }
  in.status_heard = true;
  in.status.seq = 77, in.status.stamp_s = x(rng);
  in.status.state = control::MotherState::kAligning;
  in.status.release_park = {true, x(rng), x(rng), x(rng)};
  in.status.station_state = 5, in.status.halted = bit(rng);
  return in;
}

TEST(ChildReplay, InputsReadBackBitForBit) {
  std::mt19937 rng(5);
  for (int k = 0; k < 200; ++k) {
    const ChildInputs in = RandomInputs(rng);
    char line[2048];
    ASSERT_GT(FormatReplayInputs(line, sizeof line, k, k % 2 == 0, in), 0);
    ChildInputs back;
    std::uint32_t step = 0;
    bool has_frame = false;
    ASSERT_TRUE(ParseReplayInputs(line, &step, &has_frame, &back)) << line;
    EXPECT_EQ(step, static_cast<std::uint32_t>(k));
    EXPECT_EQ(has_frame, k % 2 == 0);
    char again[2048];
    FormatReplayInputs(again, sizeof again, k, k % 2 == 0, back);
    EXPECT_STREQ(again, line);
    EXPECT_TRUE(std::signbit(back.odometry.yaw_rad));  // -0 stays -0
  }
}

TEST(ChildReplay, MalformedOrCutLinesAreRefused) {
  std::mt19937 rng(6);
  char line[2048];
  FormatReplayInputs(line, sizeof line, 3, true, RandomInputs(rng));
  ChildInputs in;
  std::uint32_t step = 0;
  bool has_frame = false;
  const std::string whole = line;
  EXPECT_FALSE(
      ParseReplayInputs(whole.substr(0, whole.size() / 2).c_str(), &step, &has_frame, &in));
  EXPECT_FALSE(ParseReplayInputs((whole.substr(0, whole.size() - 1) + " 9\n").c_str(), &step,
                                 &has_frame, &in));
  EXPECT_FALSE(ParseReplayInputs("", &step, &has_frame, &in));
  EXPECT_FALSE(ParseReplayInputs("1 2 zz", &step, &has_frame, &in));
  EXPECT_EQ(FormatReplayInputs(line, 40, 3, true, RandomInputs(rng)), -1);  // does not fit
}

TEST(ChildReplay, TheRobotReadsBackAndABadFileNamesTheKey) {
  ReplayRobot r;
  r.config.detector.max_groups = 99;
  r.config.tilt_rad = 0.123456789;
  r.config.pipeline_latency_frames = 1;
  r.config.mother.timeouts.lifting_s = 7.5;
  r.calibration = control::ChildTaskParams{}.calibration;
  r.mode = control::DockingMode::kIndependent;
  const std::string text = FormatReplayRobot(r);
  ReplayRobot back;
  ASSERT_EQ(ParseReplayRobot(text, &back), "");
  EXPECT_EQ(FormatReplayRobot(back), text);
  EXPECT_EQ(back.config.detector.max_groups, 99);
  EXPECT_EQ(back.mode, control::DockingMode::kIndependent);
  EXPECT_EQ(back.calibration.flist.size(), r.calibration.flist.size());
  std::string missing = text;
  missing.erase(missing.find("tilt_rad"),
                missing.find('\n', missing.find("tilt_rad")) + 1 - missing.find("tilt_rad"));
  EXPECT_EQ(ParseReplayRobot(missing, &back), "robot.txt: no 'tilt_rad'");
  std::string bad = text;
  bad.replace(bad.find("child_id ") + 9, 1, "x");
  EXPECT_EQ(ParseReplayRobot(bad, &back), "robot.txt: 'child_id' is not a value");
}

// The whole loop: a docking recorded by the simulator (on the host, for a board's build),
// replayed through a child robot given its frames (as the firmware does with its streamed
// detections): every step's output line the same, to the last bit of each command.
TEST(ChildReplay, ARecordedDockingReplaysToTheSameOutputs) {
  const testing::RecordedDocking docking;
  const std::filesystem::path dir = docking.dir();

  std::ifstream robot_file(dir / "robot.txt");
  std::stringstream robot_text;
  robot_text << robot_file.rdbuf();
  ReplayRobot recorded;
  ASSERT_EQ(ParseReplayRobot(robot_text.str(), &recorded), "");
  ChildRobot child(recorded.config, recorded.calibration, recorded.mode);
  std::ifstream inputs(dir / "inputs.txt"), outputs(dir / "outputs.txt");
  std::string in_line, out_line;
  int steps = 0, transitions = 0;
  const int w = recorded.config.camera.width_px, h = recorded.config.camera.height_px;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h * 3);
  while (std::getline(inputs, in_line)) {
    ASSERT_TRUE(std::getline(outputs, out_line));
    ChildInputs in;
    std::uint32_t step = 0;
    bool has_frame = false;
    ASSERT_TRUE(ParseReplayInputs(in_line.c_str(), &step, &has_frame, &in));
    ASSERT_TRUE(has_frame);
    char name[32];
    std::snprintf(name, sizeof name, "%06u.raw", step);
    std::ifstream frame(dir / "frames" / name, std::ios::binary);
    ASSERT_TRUE(frame.read(reinterpret_cast<char*>(pixels.data()), pixels.size()));
    const vision::ImageView view =
        vision::ImageView::Packed(pixels.data(), w, h, recorded.frame_format);
    in.frame = &view;
    const ChildOutputs out = child.Step(in);
    char line[256];
    FormatReplayOutputs(line, sizeof line, step, out, child.task().state);
    EXPECT_EQ(std::string(line), out_line + "\n") << "step " << step;
    transitions += out.transitioned;
    ++steps;
  }
  EXPECT_GT(steps, 60);
  EXPECT_GE(transitions, 1);  // it got somewhere: C1 at least
}

}  // namespace
}  // namespace mdock::robot
