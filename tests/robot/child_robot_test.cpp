#include "mdock/robot/child_robot.hpp"

#include <gtest/gtest.h>

#include "count_allocations.hpp"
#include "fixtures.hpp"
#include "mdock/vision/streaming_detector.hpp"

namespace mdock::testing {
namespace {

constexpr double kPeriod = 1.0 / 15.0;

struct Fixture {
  robot::RobotConfig config = DefaultRobotConfig();
  control::Calibration calibration = SimulatedCalibration();
  Frame head_on = ChildView(0.6, 0.0);
  Frame away = ChildView(0.6, 0.0, true);
};

// A frame at step k of a camera running at 15 Hz, acted on at once.
robot::ChildInputs FrameAt(const vision::ImageView& view, int k) {
  robot::ChildInputs in;
  in.frame = &view;
  in.frame_stamp_s = in.stamp_clock_s = in.steady_s = 100.0 + k * kPeriod;
  return in;
}

TEST(ChildRobot, ActsOnEachFrameAndSendsItsFeatures) {
  Fixture f;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView view = ViewOf(f.head_on);
  const robot::ChildOutputs first = child.Step(FrameAt(view, 0));
  EXPECT_EQ(first.frame, robot::FrameUse::kActed);
  EXPECT_TRUE(first.command_new);
  EXPECT_TRUE(first.measured.found);
  EXPECT_EQ(first.message.seq, 1u);
  EXPECT_EQ(first.message.capture_time_s, 100.0);
  EXPECT_TRUE(first.message.features.found);
  EXPECT_EQ(first.message.features.uh_px, first.measured.uh_px);
  EXPECT_EQ(first.message.child_state, control::ChildState::kLinking);  // C1 needs 2 frames
  const robot::ChildOutputs second = child.Step(FrameAt(view, 1));
  EXPECT_TRUE(second.transitioned);
  EXPECT_STREQ(second.transition.cause, "C1: benchmark captured");
  EXPECT_EQ(second.message.child_state, control::ChildState::kApproaching);
  EXPECT_EQ(second.message.seq, 2u);
  EXPECT_STREQ(child.last_cause(), "C1: benchmark captured");
  // Approaching: it turns toward Ih and drives toward it.
  EXPECT_GT(second.command.v_mps, 0.0);
  EXPECT_EQ(child.counts().steps, 2u);
  EXPECT_EQ(child.counts().frames_found, 2u);
  EXPECT_GT(child.DetectionTimeMs(0.5), 0.0);
}

// A board without a frame buffer: its camera streams rows into a StreamingDetector and the
// child robot is given the detections. Step by step it does what the child given the
// frames does (the same state, message and command), and it holds no detector.
TEST(ChildRobot, GivenAStreamingDetectorsDetectionsItActsAsOnTheFrames) {
  Fixture f;
  f.config.detector = vision::StreamingParams(f.config.detector);  // what a board runs
  robot::ChildRobot on_frames(f.config, f.calibration, control::DockingMode::kCoordinated);
  robot::ChildRobot on_detections(f.config, f.calibration, control::DockingMode::kCoordinated,
                                  robot::FrameSource::kDetections);
  const Frame near = ChildView(0.45, 10.0);
  const Frame far = ChildView(0.9, -15.0);
  const Frame* sequence[] = {&f.head_on, &f.head_on, &near, &f.away, &far, &far, &near};
  vision::StreamingDetector streaming(f.config.detector, f.head_on.width_px, f.head_on.height_px,
                                      vision::PixelFormat::kBgr888);
  int k = 0;
  for (const Frame* image : sequence) {
    SCOPED_TRACE(::testing::Message() << "frame " << k);
    const vision::ImageView view = ViewOf(*image);
    const vision::Detection detection = streaming.Detect(view);
    robot::ChildInputs with_detection = FrameAt(view, k);
    with_detection.frame = nullptr;
    with_detection.detection = &detection;
    with_detection.detection_width_px = view.width_px;
    with_detection.detection_height_px = view.height_px;
    const robot::ChildOutputs a = on_frames.Step(FrameAt(view, k));
    const robot::ChildOutputs b = on_detections.Step(with_detection);
    EXPECT_EQ(b.frame, a.frame);
    EXPECT_EQ(b.measured.found, a.measured.found);
    EXPECT_EQ(b.measured.uh_px, a.measured.uh_px);
    EXPECT_EQ(b.measured.kh, a.measured.kh);
    EXPECT_EQ(b.command.v_mps, a.command.v_mps);
    EXPECT_EQ(b.command.omega_radps, a.command.omega_radps);
    EXPECT_EQ(b.message.child_state, a.message.child_state);
    EXPECT_EQ(on_detections.task().state, on_frames.task().state);
    ++k;
  }
  EXPECT_EQ(on_detections.counts().frames_found, on_frames.counts().frames_found);
  EXPECT_GE(on_frames.counts().frames_found, 5u);
  // A wrong size is refused from the size it is given, as from a frame's.
  vision::Detection d;
  robot::ChildInputs wrong = FrameAt(ViewOf(f.head_on), k);
  wrong.frame = nullptr;
  wrong.detection = &d;
  wrong.detection_width_px = 320;
  wrong.detection_height_px = 240;
  EXPECT_EQ(on_detections.Step(wrong).frame, robot::FrameUse::kWrongSize);
}

// A team child whose mother's mission was canceled (MotherStatus.halted) holds still with
// its task as it was, keeps sending features, and goes on when the halt is lifted.
TEST(ChildRobot, AHaltedTeamChildCommandsZeroAndKeepsItsState) {
  Fixture f;
  f.config.child_id = 2;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView view = ViewOf(f.head_on);
  robot::ChildInputs in = FrameAt(view, 0);
  in.status_heard = true;
  child.Step(in);
  in = FrameAt(view, 1);
  in.status_heard = true;
  const robot::ChildOutputs moving = child.Step(in);
  ASSERT_EQ(moving.message.child_state, control::ChildState::kApproaching);
  ASSERT_GT(moving.command.v_mps, 0.0);
  for (int k = 2; k < 30; ++k) {
    in = FrameAt(view, k);
    in.status_heard = true;
    in.status.halted = true;
    const robot::ChildOutputs held = child.Step(in);
    EXPECT_TRUE(held.command_new) << k;
    EXPECT_EQ(held.command.v_mps, 0.0) << k;
    EXPECT_EQ(held.command.omega_radps, 0.0) << k;
    EXPECT_FALSE(held.transitioned) << k;
    EXPECT_EQ(held.message.child_state, control::ChildState::kApproaching) << k;
    EXPECT_EQ(held.message.seq, static_cast<std::uint32_t>(k + 1)) << k;
  }
  EXPECT_STREQ(child.last_cause(), "halted: the mother's mission was canceled");
  // The halt lifted, its task steps again: at 0.6 m and not granted, it waits at the standoff.
  in = FrameAt(view, 30);
  in.status_heard = true;
  const robot::ChildOutputs resumed = child.Step(in);
  EXPECT_TRUE(resumed.transitioned);
  EXPECT_EQ(resumed.message.child_state, control::ChildState::kWaiting);
  EXPECT_STRNE(child.last_cause(), "halted: the mother's mission was canceled");
}

TEST(ChildRobot, AHaltedChildAloneCommandsZeroToo) {
  Fixture f;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView view = ViewOf(f.head_on);
  robot::ChildInputs in = FrameAt(view, 0);
  child.Step(in);
  in = FrameAt(view, 1);
  ASSERT_GT(child.Step(in).command.v_mps, 0.0);
  in = FrameAt(view, 2);
  in.status_heard = true;
  in.status.halted = true;
  const robot::ChildOutputs held = child.Step(in);
  EXPECT_EQ(held.command.v_mps, 0.0);
  EXPECT_EQ(held.command.omega_radps, 0.0);
  EXPECT_EQ(held.message.child_state, control::ChildState::kApproaching);
  in = FrameAt(view, 3);
  in.status_heard = true;  // her status without the halt: on it goes
  EXPECT_GT(child.Step(in).command.v_mps, 0.0);
}

TEST(ChildRobot, TheWatchdogCommandsZeroWhenFramesStop) {
  Fixture f;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView view = ViewOf(f.head_on);
  child.Step(FrameAt(view, 0));
  const robot::ChildOutputs driving = child.Step(FrameAt(view, 1));
  ASSERT_GT(driving.command.v_mps, 0.0);
  robot::ChildInputs none;
  none.steady_s = 100.0 + kPeriod + 0.15;  // within the 0.2 s input timeout: keep the last
  robot::ChildOutputs out = child.Step(none);
  EXPECT_EQ(out.frame, robot::FrameUse::kNone);
  EXPECT_FALSE(out.command_new);
  EXPECT_FALSE(out.watchdog);
  none.steady_s = 100.0 + kPeriod + 0.25;  // beyond it: zero
  out = child.Step(none);
  EXPECT_TRUE(out.watchdog);
  EXPECT_TRUE(out.command_new);
  EXPECT_EQ(out.command.v_mps, 0.0);
  EXPECT_EQ(out.command.omega_radps, 0.0);
  EXPECT_NEAR(out.since_frame_s, 0.25, 1e-9);
  EXPECT_EQ(child.task().state, control::ChildState::kApproaching);  // the machine held
  // The input timeout runs from the first step even before any frame.
  robot::ChildRobot idle(f.config, f.calibration, control::DockingMode::kCoordinated);
  none.steady_s = 5.0;
  EXPECT_FALSE(idle.Step(none).watchdog);
  none.steady_s = 5.3;
  EXPECT_TRUE(idle.Step(none).watchdog);
}

TEST(ChildRobot, LateBackloggedAndWrongSizedFramesAreNotActedOn) {
  Fixture f;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView view = ViewOf(f.head_on);
  child.Step(FrameAt(view, 3));
  robot::ChildInputs again = FrameAt(view, 3);  // sent twice
  EXPECT_EQ(child.Step(again).frame, robot::FrameUse::kLate);
  robot::ChildInputs older = FrameAt(view, 2);
  older.stamp_clock_s = older.steady_s = 100.0 + 4 * kPeriod;
  EXPECT_EQ(child.Step(older).frame, robot::FrameUse::kLate);
  robot::ChildInputs backlog = FrameAt(view, 5);
  backlog.stamp_clock_s += 0.5;  // arrived half a second after its capture
  EXPECT_EQ(child.Step(backlog).frame, robot::FrameUse::kLate);
  const Frame small = BlackFrame(320, 240);
  const vision::ImageView small_view = ViewOf(small);
  EXPECT_EQ(child.Step(FrameAt(small_view, 6)).frame, robot::FrameUse::kWrongSize);
  EXPECT_EQ(child.counts().frames_late, 3u);
  EXPECT_EQ(child.counts().frames_wrong_size, 1u);
  EXPECT_EQ(child.counts().steps, 1u);
  EXPECT_EQ(child.Step(FrameAt(view, 7)).message.seq, 2u);
}

TEST(ChildRobot, ThePipelineLatencyActsOnTheFrameBefore) {
  Fixture f;
  f.config.pipeline_latency_frames = 1;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView seen = ViewOf(f.head_on), empty = ViewOf(f.away);
  const robot::ChildOutputs a = child.Step(FrameAt(seen, 0));
  EXPECT_TRUE(a.measured.found);
  EXPECT_FALSE(a.message.features.found);  // the pipeline is filling
  EXPECT_EQ(a.message.capture_time_s, 100.0);
  const robot::ChildOutputs b = child.Step(FrameAt(empty, 1));
  EXPECT_FALSE(b.measured.found);
  EXPECT_TRUE(b.message.features.found);  // frame 0's
  EXPECT_EQ(b.message.capture_time_s, 100.0);
  EXPECT_EQ(b.message.features.uh_px, a.measured.uh_px);
  EXPECT_EQ(child.Step(FrameAt(seen, 2)).message.capture_time_s, 100.0 + kPeriod);
}

TEST(ChildRobot, ANewDockingStartsAfresh) {
  Fixture f;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView view = ViewOf(f.head_on);
  robot::ChildInputs in = FrameAt(view, 0);
  in.platform.docking_id = 7;
  EXPECT_TRUE(child.Step(in).restarted);  // the first id taken up
  in = FrameAt(view, 1);
  in.platform.docking_id = 7;
  child.Step(in);
  ASSERT_EQ(child.task().state, control::ChildState::kApproaching);
  in = FrameAt(view, 2);
  in.platform.docking_id = 9;
  const robot::ChildOutputs out = child.Step(in);
  EXPECT_TRUE(out.restarted);
  EXPECT_EQ(out.restarted_from, control::ChildState::kApproaching);
  EXPECT_EQ(out.restarted_after_steps, 2u);
  EXPECT_EQ(child.docking_id(), 9u);
  EXPECT_EQ(child.counts().steps, 1u);
  EXPECT_EQ(out.message.child_state, control::ChildState::kLinking);  // C1 counts again
  EXPECT_EQ(out.message.seq, 3u);  // the sequence runs on across dockings
}

TEST(ChildRobot, TimeBetweenFramesComesFromTheirStampsUnlessGiven) {
  EXPECT_EQ(robot::StepInterval(false, 0.0, 5.0, 0.1), 0.1);
  EXPECT_NEAR(robot::StepInterval(true, 5.0, 5.05, 0.1), 0.05, 1e-12);
  EXPECT_EQ(robot::StepInterval(true, 5.0, 65.0, 0.1), 1.0);  // a stalled camera
  EXPECT_EQ(robot::StepInterval(true, 5.0, 5.0, 0.1), 1e-3);
  Fixture f;
  robot::ChildRobot a(f.config, f.calibration, control::DockingMode::kCoordinated);
  robot::ChildRobot b(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView view = ViewOf(f.away);
  for (int k = 0; k < 3; ++k) {
    robot::ChildInputs by_stamp = FrameAt(view, 2 * k);  // 7.5 frames a second
    robot::ChildInputs given = by_stamp;
    given.dt_s = k == 0 ? kPeriod : 2 * kPeriod;  // the first: the camera's nominal period
    a.Step(by_stamp);
    b.Step(given);
  }
  // Linking turns on the spot for the time it was given: the same either way.
  EXPECT_NEAR(a.task().time_in_state_s, b.task().time_in_state_s, 1e-12);
  EXPECT_NEAR(a.task().time_in_state_s, 1.0 / 15.0 + 2 * 2 * kPeriod, 1e-12);
}

TEST(ChildRobot, StepAllocatesNothingAndKeepsABoundedWindowOfTimes) {
  Fixture f;
  f.config.pipeline_latency_frames = 2;
  robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
  const vision::ImageView seen = ViewOf(f.head_on), empty = ViewOf(f.away);
  for (int k = 0; k < 4; ++k) child.Step(FrameAt(k % 2 ? seen : empty, k));  // sizes the buffers
  long allocations = 0;
  {
    const CountAllocations counting;
    for (int k = 4; k < 1200; ++k) {
      robot::ChildInputs in = FrameAt(k % 3 ? seen : empty, k);
      in.odometry = {0.001, 0.0005};
      child.Step(in);
      robot::ChildInputs none;
      none.steady_s = in.steady_s + 0.01;
      child.Step(none);
    }
    allocations = counting.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(child.counts().steps, 1200u);
  EXPECT_GT(child.DetectionTimeMs(0.5), 0.0);
  EXPECT_EQ(child.detection_times(), robot::kDetectionTimeWindow);
}

TEST(ChildRobot, RefusesABadConfigurationNamingTheField) {
  Fixture f;
  f.config.input_timeout_s = -1.0;
  f.config.child.c1_frames = 0;
  try {
    robot::ChildRobot child(f.config, f.calibration, control::DockingMode::kCoordinated);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("input_timeout_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("c1_frames"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mdock::testing
