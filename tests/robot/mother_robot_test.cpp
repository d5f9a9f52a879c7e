#include "mdock/robot/mother_robot.hpp"

#include <gtest/gtest.h>

#include "count_allocations.hpp"
#include "fixtures.hpp"

namespace mdock::testing {
namespace {

constexpr double kPeriod = 1.0 / 15.0;

struct Fixture {
  robot::RobotConfig config = DefaultRobotConfig();
  control::Calibration calibration =
      control::ModelCalibration(config.camera, config.mount(), config.team.benchmark_width_m, 0.45,
                                config.criterion_distance_m);
};

// Her step at time t_s (both her clocks), with a message from a child in state s that
// arrived just now, when seq > 0.
robot::MotherInputs At(double t_s, std::uint32_t seq = 0,
                       control::ChildState s = control::ChildState::kLinking, double kh = 0.0) {
  robot::MotherInputs in;
  in.stamp_clock_s = in.steady_s = t_s;
  in.dt_s = kPeriod;
  if (seq > 0) {
    in.message_arrived = true;
    in.message.seq = seq;
    in.message.capture_time_s = t_s - 0.01;
    in.message.child_state = s;
    in.message.features = {s != control::ChildState::kLinking, 320.0, 200.0, kh, 120.0};
    in.message_arrival_steady_s = t_s;
  }
  return in;
}

TEST(MotherRobot, WaitsStillForTheChildsFirstMessageWithHerTimeoutsStopped) {
  Fixture f;
  f.config.mother.timeouts.linking_s = 1.0;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kCoordinated);
  for (int k = 0; k < 100; ++k) {  // much longer than her linking timeout
    const robot::MotherOutputs out = mother.Step(At(k * kPeriod));
    EXPECT_TRUE(out.waiting);
    EXPECT_EQ(out.omega_radps, 0.0);
  }
  EXPECT_FALSE(mother.begun());
  EXPECT_EQ(mother.steps(), 0u);
  const robot::MotherOutputs first = mother.Step(At(100 * kPeriod, 1));
  EXPECT_FALSE(first.waiting);
  EXPECT_TRUE(mother.begun());
  EXPECT_EQ(first.omega_radps, f.config.mother.link_omega_radps);  // linking: she turns slowly
  EXPECT_EQ(mother.task().state, control::MotherState::kLinking);
}

TEST(MotherRobot, ARequestedDockingBeginsAtOnce) {
  Fixture f;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kCoordinated);
  robot::MotherInputs in = At(0.0);
  in.docking_requested = true;
  const robot::MotherOutputs out = mother.Step(in);
  EXPECT_FALSE(out.waiting);
  EXPECT_EQ(out.omega_radps, f.config.mother.link_omega_radps);
  EXPECT_FALSE(out.stale);  // the link's watchdog is armed only once the child has spoken
}

TEST(MotherRobot, StopsTurningWhenTheLinkFallsSilentAndTurnsAgainWhenItSpeaks) {
  Fixture f;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kCoordinated);
  mother.Step(At(0.0, 1));
  const double timeout = f.config.mother.feature_timeout_s;
  robot::MotherOutputs out = mother.Step(At(timeout - 0.01));
  EXPECT_EQ(out.omega_radps, f.config.mother.link_omega_radps);
  out = mother.Step(At(timeout + 0.01));
  EXPECT_EQ(out.omega_radps, 0.0);
  EXPECT_TRUE(out.stale);
  out = mother.Step(At(timeout + 0.05, 2));
  EXPECT_EQ(out.omega_radps, f.config.mother.link_omega_radps);
  EXPECT_FALSE(out.stale);
  // A child whose clock runs far ahead (a capture stamp in her future) cannot keep her
  // turning: what counts is when its messages arrive on her clock.
  robot::MotherInputs ahead = At(1.0, 3);
  ahead.message.capture_time_s = 50.0;
  mother.Step(ahead);
  EXPECT_EQ(mother.Step(At(1.0 + timeout + 0.01)).omega_radps, 0.0);
}

TEST(MotherRobot, AlignsByFreshFeaturesOnly) {
  Fixture f;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kCoordinated);
  robot::MotherOutputs out = mother.Step(At(0.0, 1, control::ChildState::kApproaching, -0.05));
  EXPECT_EQ(mother.task().state, control::MotherState::kAligning);
  EXPECT_GT(out.omega_radps, 0.0);  // kh < 0: alpha < pi/2, she turns counter-clockwise
  // Arrived now, but captured long ago: her machine does not align by it.
  robot::MotherInputs old = At(0.1, 2, control::ChildState::kApproaching, -0.05);
  old.message.capture_time_s = 0.1 - 2.0;
  out = mother.Step(old);
  EXPECT_EQ(out.omega_radps, 0.0);
  EXPECT_NEAR(out.message_age_s, 2.0, 1e-12);
}

TEST(MotherRobot, ANewDockingStartsHerAfresh) {
  Fixture f;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kCoordinated);
  robot::MotherInputs in = At(0.0, 1, control::ChildState::kApproaching, -0.05);
  in.platform.docking_id = 4;
  EXPECT_TRUE(mother.Step(in).waiting);  // taking up docking 4; its message may be the last one's
  in = At(0.1, 2, control::ChildState::kApproaching, -0.05);
  in.platform.docking_id = 4;
  mother.Step(in);
  ASSERT_EQ(mother.task().state, control::MotherState::kAligning);
  in = At(0.2, 3, control::ChildState::kApproaching, -0.05);
  in.platform.docking_id = 5;
  const robot::MotherOutputs out = mother.Step(in);
  EXPECT_TRUE(out.restarted);
  EXPECT_EQ(out.restarted_from, control::MotherState::kAligning);
  EXPECT_EQ(out.restarted_after_steps, 1u);
  EXPECT_TRUE(out.waiting);  // the last docking's message does not begin the new one
  EXPECT_EQ(mother.task().state, control::MotherState::kLinking);
  EXPECT_EQ(mother.Step(At(0.3, 4)).omega_radps, f.config.mother.link_omega_radps);
}

TEST(MotherRobot, CountsWhatBecameOfEveryMessageAcrossDockings) {
  Fixture f;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kCoordinated);
  double t_s = 0.0;
  const auto step = [&](std::uint32_t seq, std::uint32_t docking_id) {
    robot::MotherInputs in = At(t_s, seq, control::ChildState::kApproaching, -0.05);
    in.platform.docking_id = docking_id;
    mother.Step(in);
    t_s += kPeriod;
  };
  step(1, 4);  // dropped: taking up docking 4, it may be the last docking's
  step(2, 4);  // accepted
  step(2, 4);  // rejected: a duplicate
  step(1, 4);  // rejected: late
  step(0, 4);  // none arrived
  step(3, 4);  // accepted
  step(9, 5);  // dropped: docking 5 restarts her (her machine's counts start afresh)
  step(4, 5);  // accepted
  step(4, 5);  // rejected
  const robot::MotherMessageCounts& c = mother.message_counts();
  EXPECT_EQ(c.arrived, 8u);
  EXPECT_EQ(c.dropped_at_restart, 2u);
  EXPECT_EQ(c.accepted, 3u);
  EXPECT_EQ(c.rejected, 3u);
  EXPECT_EQ(c.arrived, c.accepted + c.rejected + c.dropped_at_restart);
  // Her machine's own counts are this docking's alone.
  EXPECT_EQ(mother.task().accepted, 1);
  EXPECT_EQ(mother.task().rejected, 1);
}

TEST(MotherRobot, StepAllocatesNothing) {
  Fixture f;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kCoordinated);
  long allocations = 0;
  {
    const CountAllocations counting;
    for (int k = 0; k < 2000; ++k) {
      const auto state =
          k < 500 ? control::ChildState::kLinking : control::ChildState::kApproaching;
      robot::MotherInputs in =
          At(k * kPeriod, k % 3 ? static_cast<std::uint32_t>(k) : 0, state, -0.02);
      in.platform.child_on_platform = k > 1800;
      mother.Step(in);
    }
    allocations = counting.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(mother.steps(), 1000u);
}

TEST(MotherRobot, IndependentNeverTurns) {
  Fixture f;
  robot::MotherRobot mother(f.config, f.calibration, control::DockingMode::kIndependent);
  EXPECT_EQ(mother.Step(At(0.0, 1)).omega_radps, 0.0);
  EXPECT_EQ(mother.Step(At(0.1, 2, control::ChildState::kApproaching, -0.1)).omega_radps, 0.0);
}

}  // namespace
}  // namespace mdock::testing
