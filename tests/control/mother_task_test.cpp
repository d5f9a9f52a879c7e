#include "mdock/control/mother_task.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace mdock::control {
namespace {

constexpr double kDt = 0.05;

Features Seen(double kh, double su = 150) { return Features{true, 319.5, 150, kh, su}; }

struct Harness {
  MotherTaskParams p;
  MotherTaskState s;
  MotherStep last;
  MotherInputs base;  // sensors and requests
  std::uint32_t seq = 0;
  std::vector<MotherTransition> transitions;

  explicit Harness(MotherTaskParams params = {}) : p(params) { EXPECT_TRUE(p.Validate().empty()); }

  const MotherStep& Step(const MotherInputs& in) {
    last = StepMother(p, s, in);
    if (last.transitioned) {
      EXPECT_EQ(last.transition.from, s.state);
      EXPECT_EQ(last.transition.to, last.next.state);
      EXPECT_GT(std::strlen(last.transition.cause), 3u);
      transitions.push_back(last.transition);
    } else {
      EXPECT_EQ(last.next.state, s.state);
    }
    s = last.next;
    return last;
  }
  // A new message with the next seq, 20 ms old.
  const MotherStep& Send(ChildState child, const Features& f, double age_s = 0.02) {
    MotherInputs in = base;
    in.dt_s = kDt;
    in.new_message = true;
    in.message = FeatureMessage{++seq, 0.0, f, child};
    in.message_age_s = age_s;
    return Step(in);
  }
  // A message with a chosen seq.
  const MotherStep& SendSeq(std::uint32_t q, ChildState child, const Features& f) {
    MotherInputs in = base;
    in.dt_s = kDt;
    in.new_message = true;
    in.message = FeatureMessage{q, 0.0, f, child};
    in.message_age_s = 0.02;
    return Step(in);
  }
  const MotherStep& Idle() {
    MotherInputs in = base;
    in.dt_s = kDt;
    return Step(in);
  }
  bool IdleUntil(MotherState to, int max_steps = 20000) {
    for (int i = 0; i < max_steps; ++i) {
      Idle();
      if (s.state == to) return true;
    }
    return false;
  }
  void ToAligning() {
    Send(ChildState::kApproaching, Seen(0.0));
    ASSERT_EQ(s.state, MotherState::kAligning);
  }
  void ToDirecting() {
    ToAligning();
    Send(ChildState::kDirected, Seen(0.0));
    ASSERT_EQ(s.state, MotherState::kDirecting);
  }
  void ToHolding() {
    ToDirecting();
    base.child_on_platform = true;
    ASSERT_TRUE(IdleUntil(MotherState::kLifting, 100));
    base.platform_raised = true;
    Idle();
    ASSERT_EQ(s.state, MotherState::kHolding);
  }
};

void ExpectStill(const MotherStep& step) {
  EXPECT_EQ(step.command.omega_radps, 0.0);
  EXPECT_EQ(step.command.platform, PlatformCommand::kHold);
}

TEST(MotherTask, NamesAndPaperStates) {
  EXPECT_STREQ(ToString(MotherState::kAligning), "aligning");
  EXPECT_STREQ(ToString(PlatformCommand::kRaise), "raise");
  EXPECT_EQ(PaperMState(MotherState::kLinking), 1);
  EXPECT_EQ(PaperMState(MotherState::kAligning), 2);
  EXPECT_EQ(PaperMState(MotherState::kDirecting), 3);
  for (MotherState s : {MotherState::kLifting, MotherState::kHolding, MotherState::kLowering,
                        MotherState::kIdle, MotherState::kFailed}) {
    EXPECT_EQ(PaperMState(s), 0);
  }
}

TEST(MotherTask, ValidateNamesEachBadField) {
  EXPECT_TRUE(MotherTaskParams{}.Validate().empty());
  MotherTaskParams p;
  p.gains.k_align_radps = NAN;
  p.feature_timeout_s = -0.1;
  p.seu_px = 0;
  p.timeouts.lifting_s = INFINITY;
  p.gains.min_omega_radps = 1.0;  // above max_omega_radps
  const std::vector<std::string> e = p.Validate();
  for (const char* field : {"k_align_radps:", "feature_timeout_s:", "seu_px:",
                            "timeouts.lifting_s:", "min_omega_radps:"}) {
    bool found = false;
    for (const std::string& s : e) found = found || s.rfind(field, 0) == 0;
    EXPECT_TRUE(found) << field;
  }
  EXPECT_EQ(e.size(), 5u);
}

TEST(MotherTask, SequenceNumbersWrapAround) {
  EXPECT_TRUE(SeqNewer(2, 1));
  EXPECT_FALSE(SeqNewer(1, 1));
  EXPECT_FALSE(SeqNewer(1, 2));
  EXPECT_TRUE(SeqNewer(0, 0xFFFFFFFFu));
  EXPECT_TRUE(SeqNewer(5, 0xFFFFFFF0u));
  EXPECT_FALSE(SeqNewer(0xFFFFFFF0u, 5));
}

TEST(MotherTask, LinkingTurnsSlowlyUntilTheChildCapturesTheBenchmark) {
  Harness h;
  const MotherStep& first = h.Idle();
  EXPECT_EQ(first.next.state, MotherState::kLinking);
  EXPECT_DOUBLE_EQ(first.command.omega_radps, h.p.link_omega_radps);
  EXPECT_LT(h.p.link_omega_radps,
            ChildTaskParams{}.link_turn_speed_radps);  // slower than the child
  h.Send(ChildState::kLinking, Seen(0.0));             // found once, not yet C1
  EXPECT_EQ(h.s.state, MotherState::kLinking);
  EXPECT_DOUBLE_EQ(h.last.command.omega_radps, h.p.link_omega_radps);
  h.Send(ChildState::kApproaching, Seen(-0.05));
  EXPECT_EQ(h.s.state, MotherState::kAligning);
  EXPECT_STREQ(h.transitions.back().cause, "C1: child captured the benchmark");
  EXPECT_GT(h.last.command.omega_radps, 0.0);  // aligns from the same message
}

TEST(MotherTask, AligningTurnSignFollowsKh) {
  Harness h;
  h.ToAligning();
  h.Send(ChildState::kApproaching, Seen(-0.05));  // alpha < pi/2: turn counter-clockwise
  EXPECT_GT(h.last.command.omega_radps, 0.0);
  h.Send(ChildState::kMatching, Seen(0.05));
  EXPECT_LT(h.last.command.omega_radps, 0.0);
  h.Send(ChildState::kMatching, Seen(0.001));  // dead band
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  EXPECT_DOUBLE_EQ(AlignOmega(h.p.gains, -0.05, 150, h.p.seu_px),
                   h.Send(ChildState::kMatching, Seen(-0.05)).command.omega_radps);
}

TEST(MotherTask, StaleFeaturesStopTheTurn) {
  Harness h;
  h.ToAligning();
  h.Send(ChildState::kApproaching, Seen(-0.05));
  const double omega = h.last.command.omega_radps;
  ASSERT_GT(omega, 0.0);
  // Held while fresh: age 0.02 + n dt <= 0.3.
  int fresh_steps = 0;
  while (h.Idle().command.omega_radps == omega) ++fresh_steps;
  EXPECT_EQ(fresh_steps, static_cast<int>((h.p.feature_timeout_s - 0.02) / kDt + 1e-9));
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  EXPECT_EQ(h.s.state, MotherState::kAligning);
  // A new message that is already too old when it arrives: accepted, but not acted on.
  h.Send(ChildState::kApproaching, Seen(-0.05), /*age_s=*/0.5);
  EXPECT_EQ(h.s.accepted, 3);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  h.Send(ChildState::kApproaching, Seen(-0.05));
  EXPECT_GT(h.last.command.omega_radps, 0.0);
}

TEST(MotherTask, DuplicateAndLateMessagesAreIgnored) {
  Harness h;
  h.SendSeq(10, ChildState::kApproaching, Seen(0.0));
  ASSERT_EQ(h.s.state, MotherState::kAligning);
  h.SendSeq(11, ChildState::kApproaching, Seen(-0.05));
  const double omega = h.last.command.omega_radps;
  ASSERT_GT(omega, 0.0);
  h.SendSeq(11, ChildState::kApproaching, Seen(0.05));  // duplicate seq
  EXPECT_EQ(h.last.command.omega_radps, omega);
  h.SendSeq(9, ChildState::kDirected, Seen(0.0));  // late: must not trigger C3
  EXPECT_EQ(h.s.state, MotherState::kAligning);
  EXPECT_EQ(h.last.command.omega_radps, omega);
  EXPECT_EQ(h.s.rejected, 2);
  EXPECT_EQ(h.s.accepted, 2);
  EXPECT_EQ(h.s.last_seq, 11u);
  // A late message does not refresh the age either.
  for (int i = 0; i < 10; ++i) h.SendSeq(3, ChildState::kApproaching, Seen(-0.05));
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  // Across the wrap-around.
  Harness w;
  w.SendSeq(0xFFFFFFFFu, ChildState::kApproaching, Seen(0.0));
  w.SendSeq(0, ChildState::kApproaching, Seen(-0.05));
  EXPECT_EQ(w.s.accepted, 2);
  EXPECT_GT(w.last.command.omega_radps, 0.0);
}

TEST(MotherTask, HoldsStillWhileTheChildRelinks) {
  Harness h;
  h.ToAligning();
  h.Send(ChildState::kApproaching, Seen(-0.05));
  ASSERT_GT(h.last.command.omega_radps, 0.0);
  h.Send(ChildState::kApproaching, Features{});  // lost frames before C4
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  for (int i = 0; i < 50; ++i) h.Send(ChildState::kLinking, Features{});
  EXPECT_EQ(h.s.state, MotherState::kAligning);  // keeps in aligning (experiment II)
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  h.Send(ChildState::kLinking, Seen(-0.05));  // found again, child still linking
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  h.Send(ChildState::kApproaching, Seen(-0.05));
  EXPECT_GT(h.last.command.omega_radps, 0.0);
}

TEST(MotherTask, LinksAgainWhenTheChildRelinksTooLong) {
  Harness h;
  h.ToAligning();
  const int steps = static_cast<int>(std::ceil(h.p.relink_s / kDt));
  for (int i = 0; i < steps - 1; ++i) h.Send(ChildState::kLinking, Features{});
  EXPECT_EQ(h.s.state, MotherState::kAligning);  // a short re-link: keeps in aligning
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  h.Send(ChildState::kLinking, Features{});
  EXPECT_EQ(h.s.state, MotherState::kLinking);
  EXPECT_STREQ(h.last.transition.cause, "child re-linking too long: turning again");
  EXPECT_DOUBLE_EQ(h.last.command.omega_radps, h.p.link_omega_radps);
  // And back to aligning on the next C1.
  h.Send(ChildState::kApproaching, Seen(0.0));
  EXPECT_EQ(h.s.state, MotherState::kAligning);
  // Independent mode never turns, so never links again.
  MotherTaskParams independent;
  independent.mode = DockingMode::kIndependent;
  Harness i(independent);
  i.ToAligning();
  for (int k = 0; k < 2 * steps; ++k) i.Send(ChildState::kLinking, Features{});
  EXPECT_EQ(i.s.state, MotherState::kAligning);
}

TEST(MotherTask, DirectingLiftingHoldingLoweringIdle) {
  Harness h;
  h.ToAligning();
  h.Send(ChildState::kMatching, Seen(-0.05));
  h.Send(ChildState::kDirected, Seen(-0.05));
  EXPECT_EQ(h.s.state, MotherState::kDirecting);
  EXPECT_STREQ(h.transitions.back().cause, "C3: child directed");
  ExpectStill(h.last);
  h.base.child_on_platform = true;
  const int delay_steps = static_cast<int>(std::round(h.p.lift_delay_s / kDt));
  for (int i = 1; i < delay_steps; ++i) {
    h.Idle();
    EXPECT_EQ(h.s.state, MotherState::kDirecting);
  }
  h.Idle();
  EXPECT_EQ(h.s.state, MotherState::kLifting);
  EXPECT_EQ(h.last.command.platform, PlatformCommand::kRaise);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  h.Idle();
  EXPECT_EQ(h.last.command.platform, PlatformCommand::kRaise);
  h.base.platform_raised = true;
  h.Idle();
  EXPECT_EQ(h.s.state, MotherState::kHolding);
  ExpectStill(h.last);
  h.base.undock_request = true;
  h.Idle();
  EXPECT_EQ(h.s.state, MotherState::kLowering);
  EXPECT_EQ(h.last.command.platform, PlatformCommand::kLower);
  h.base.platform_raised = false;
  h.base.platform_lowered = true;
  h.Idle();
  EXPECT_EQ(h.s.state, MotherState::kIdle);
  ExpectStill(h.last);
  std::vector<MotherState> path;
  for (const MotherTransition& t : h.transitions) path.push_back(t.to);
  EXPECT_EQ(path, (std::vector<MotherState>{MotherState::kAligning, MotherState::kDirecting,
                                            MotherState::kLifting, MotherState::kHolding,
                                            MotherState::kLowering, MotherState::kIdle}));
}

TEST(MotherTask, OnPlatformBrieflyDoesNotLift) {
  Harness h;
  h.ToDirecting();
  h.base.child_on_platform = true;
  h.Idle();
  h.base.child_on_platform = false;
  h.Idle();
  h.base.child_on_platform = true;
  h.Idle();
  EXPECT_EQ(h.s.state, MotherState::kDirecting);
}

TEST(MotherTask, PlatformSensorStopsTheTurnEvenWithoutC3) {
  Harness h;
  h.ToAligning();
  h.Send(ChildState::kMatching, Seen(-0.05));
  h.base.child_on_platform = true;  // the directed message was lost
  h.Idle();
  EXPECT_EQ(h.s.state, MotherState::kDirecting);
  ExpectStill(h.last);
  EXPECT_TRUE(h.IdleUntil(MotherState::kLifting, 20));
}

TEST(MotherTask, ChildFailureFailsTheMother) {
  Harness h;
  h.ToAligning();
  h.Send(ChildState::kFailed, Features{});
  EXPECT_EQ(h.s.state, MotherState::kFailed);
  EXPECT_EQ(h.s.failure, FailureCause::kChildFailed);
  ExpectStill(h.last);
}

TEST(MotherTask, EveryTimeoutFailsWithAZeroCommand) {
  struct Case {
    const char* name;
    void (*setup)(Harness&);
    const char* cause;
  };
  const Case cases[] = {
      {"linking", [](Harness&) {}, "timeout: linking"},
      {"aligning", [](Harness& h) { h.ToAligning(); }, "timeout: aligning"},
      {"directing", [](Harness& h) { h.ToDirecting(); }, "timeout: directing"},
      {"lifting",
       [](Harness& h) {
         h.ToDirecting();
         h.base.child_on_platform = true;
         h.IdleUntil(MotherState::kLifting, 100);
       },
       "timeout: lifting"},
      {"lowering",
       [](Harness& h) {
         h.ToHolding();
         h.base.undock_request = true;
         h.base.platform_raised = false;
         h.Idle();
       },
       "timeout: lowering"},
  };
  for (const Case& c : cases) {
    Harness h;
    c.setup(h);
    ASSERT_TRUE(h.IdleUntil(MotherState::kFailed)) << c.name;
    EXPECT_STREQ(h.transitions.back().cause, c.cause);
    EXPECT_EQ(h.s.failure, FailureCause::kTimeout);
    for (int i = 0; i < 20; ++i) {
      ExpectStill(h.Send(ChildState::kApproaching, Seen(-0.1)));
      EXPECT_EQ(h.s.state, MotherState::kFailed);
    }
  }
}

TEST(MotherTask, HoldingAndIdleNeverTurn) {
  Harness h;
  h.ToHolding();
  for (int i = 0; i < 100; ++i) ExpectStill(h.Send(ChildState::kDocked, Seen(-0.1)));
  EXPECT_EQ(h.s.state, MotherState::kHolding);
}

TEST(MotherTask, IndependentModeNeverTurnsButRunsThePlatform) {
  MotherTaskParams p;
  p.mode = DockingMode::kIndependent;
  Harness h(p);
  EXPECT_EQ(h.Idle().command.omega_radps, 0.0);
  h.Send(ChildState::kApproaching, Seen(-0.1));
  EXPECT_EQ(h.s.state, MotherState::kAligning);
  for (double kh : {-0.2, -0.05, 0.05, 0.2}) {
    EXPECT_EQ(h.Send(ChildState::kMatching, Seen(kh)).command.omega_radps, 0.0);
  }
  h.Send(ChildState::kDirected, Seen(0.0));
  h.base.child_on_platform = true;
  ASSERT_TRUE(h.IdleUntil(MotherState::kLifting, 100));
  EXPECT_EQ(h.last.command.platform, PlatformCommand::kRaise);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
}

}  // namespace
}  // namespace mdock::control
