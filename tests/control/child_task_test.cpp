#include "mdock/control/child_task.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace mdock::control {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.1;

ChildTaskParams Params(DockingMode mode = DockingMode::kCoordinated) {
  ChildTaskParams p;
  p.mode = mode;
  p.mount = geometry::CameraMount{15 * kDeg, 0.12};
  p.calibration = ModelCalibration(p.camera, p.mount, 0.12, 0.6, 0.3);
  p.tolerances.seu_px = p.calibration.seu_px;
  p.gains.gate_radius_m = 0.66;  // de = 0.3 m here: the gate head-on at su ~ 0.83 seu
  p.gains.mother_centre_behind_ih_m = 0.3;
  return p;
}

// Features centred, with slope kh and length su, and vh where a head-on benchmark is imaged
// at the range su implies (de seu / su), so that the gate (read from vh) agrees with su.
Features Centred(const ChildTaskParams& p, double kh, double su_px) {
  const double range_m = p.calibration.criterion_distance_m * p.tolerances.seu_px / su_px;
  const geometry::PredictedFeatures f =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, range_m, M_PI / 2}, 0.12);
  return {true, 319.5, f.vh_px, kh, su_px};
}
// Feature sets relative to the calibration.
Features Far(const ChildTaskParams& p) { return Centred(p, 0.0, 0.3 * p.tolerances.seu_px); }
Features Near(const ChildTaskParams& p) { return Centred(p, 0.0, 0.8 * p.tolerances.seu_px); }
Features AtEntry(const ChildTaskParams& p) { return Centred(p, 0.0, p.tolerances.seu_px + 5); }
Features Misaligned(const ChildTaskParams& p) { return Centred(p, 0.1, p.tolerances.seu_px + 5); }
Features Lost() { return Features{}; }

// Steps the machine with perfect odometry (what was commanded last step, over dt).
struct Harness {
  ChildTaskParams p;
  ChildTaskState s;
  ChildStep last;
  std::vector<Transition> transitions;
  ChildInputs base;  // platform flags and requests
  double odometry_scale = 1.0;

  explicit Harness(ChildTaskParams params) : p(std::move(params)) {
    EXPECT_TRUE(p.Validate().empty());
  }
  const ChildStep& Step(const Features& f) {
    ChildInputs in = base;
    in.features = f;
    in.dt_s = kDt;
    in.odometry_distance_m = odometry_scale * s.last_command.v_mps * kDt;
    in.odometry_yaw_rad = s.last_command.omega_radps * kDt;
    last = StepChild(p, s, in);
    if (last.transitioned) {
      EXPECT_EQ(last.transition.from, s.state);
      EXPECT_EQ(last.transition.to, last.next.state);
      EXPECT_NE(last.transition.cause, nullptr);
      EXPECT_GT(std::strlen(last.transition.cause), 3u);
      transitions.push_back(last.transition);
    } else {
      EXPECT_EQ(last.next.state, s.state);
    }
    s = last.next;
    return last;
  }
  void Steps(const Features& f, int n) {
    for (int i = 0; i < n; ++i) Step(f);
  }
  // Steps until the state changes or max_steps pass; true if it changed to `to`.
  bool RunUntil(const Features& f, ChildState to, int max_steps = 5000) {
    for (int i = 0; i < max_steps; ++i) {
      Step(f);
      if (s.state == to) return true;
    }
    return false;
  }
  const char* LastCause() const { return transitions.empty() ? "" : transitions.back().cause; }
  void ToMatching() {
    Steps(Far(p), p.c1_frames);
    ASSERT_EQ(s.state, ChildState::kApproaching);
    Steps(Near(p), p.c2_frames);
    ASSERT_EQ(s.state, ChildState::kMatching);
  }
  void ToDirected() {
    ToMatching();
    Steps(AtEntry(p), p.c3_frames);
    ASSERT_EQ(s.state, ChildState::kDirected);
  }
  void ToDocked() {
    ToDirected();
    base.on_platform = true;
    base.platform_raised = true;
    ASSERT_TRUE(RunUntil(Lost(), ChildState::kDocked, 200));
  }
};

bool StartsWith(const char* s, const char* prefix) {
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

TEST(ChildTask, NamesAndPaperStates) {
  EXPECT_STREQ(ToString(ChildState::kLinking), "linking");
  EXPECT_STREQ(ToString(ChildState::kBackingOff), "backing_off");
  EXPECT_STREQ(ToString(FailureCause::kNotFound), "not_found");
  EXPECT_STREQ(ToString(FailureCause::kLost), "lost");
  EXPECT_STREQ(ToString(FailureCause::kTimeout), "timeout");
  EXPECT_STREQ(ToString(FailureCause::kCollision), "collision");
  EXPECT_STREQ(ToString(FailureCause::kMisaligned), "misaligned");
  EXPECT_EQ(PaperCState(ChildState::kLinking), 1);
  EXPECT_EQ(PaperCState(ChildState::kApproaching), 2);
  EXPECT_EQ(PaperCState(ChildState::kMatching), 3);
  EXPECT_EQ(PaperCState(ChildState::kDirected), 4);
  for (ChildState s : {ChildState::kBackingOff, ChildState::kDocked, ChildState::kUndocking,
                       ChildState::kUndocked, ChildState::kFailed}) {
    EXPECT_EQ(PaperCState(s), 0);
  }
}

TEST(ChildTask, DefaultsAreValid) {
  EXPECT_TRUE(ChildTaskParams{}.Validate().empty());
  EXPECT_TRUE(Params().Validate().empty());
}

TEST(ChildTask, ValidateNamesEachBadField) {
  ChildTaskParams p = Params();
  p.gains.k_bearing_per_s = NAN;
  p.backoff_distance_m = -0.1;
  p.c1_frames = 0;
  p.timeouts.linking_s = -1;
  p.mount.tilt_rad = 2.0;
  p.camera.kx_px = 0;
  p.tolerances.seu_px = p.calibration.seu_px + 10;
  p.calibration.flist[0].su_px = NAN;
  const std::vector<std::string> e = p.Validate();
  for (const char* field :
       {"k_bearing_per_s:", "backoff_distance_m:", "c1_frames:", "timeouts.linking_s:",
        "mount.tilt_rad:", "camera.kx_px:", "tolerances.seu_px:", "calibration.flist[0].su_px:"}) {
    bool found = false;
    for (const std::string& s : e) found = found || s.rfind(field, 0) == 0;
    EXPECT_TRUE(found) << field;
  }
  EXPECT_EQ(e.size(), 8u);
  ChildTaskParams q = Params();
  q.mode = static_cast<DockingMode>(7);
  ASSERT_EQ(q.Validate().size(), 1u);
  EXPECT_EQ(q.Validate()[0].rfind("mode:", 0), 0u);
}

TEST(ChildTask, LinkingTurnsLeftByDefaultThenTowardTheLastSeenSide) {
  Harness h(Params());
  const ChildStep& first = h.Step(Lost());
  EXPECT_EQ(first.next.state, ChildState::kLinking);
  EXPECT_EQ(first.command.v_mps, 0.0);
  EXPECT_DOUBLE_EQ(first.command.omega_radps, h.p.link_turn_speed_radps);
  // Seen once on the right (one frame, no C1), then lost: turn right.
  h.Step(Features{true, 600, 150, 0.0, 50});
  EXPECT_EQ(h.s.state, ChildState::kLinking);
  EXPECT_LT(h.s.last_bearing_rad, 0.0);
  EXPECT_DOUBLE_EQ(h.Step(Lost()).command.omega_radps, -h.p.link_turn_speed_radps);
}

TEST(ChildTask, C1NeedsSuccessiveFrames) {
  Harness h(Params());
  h.Step(Far(h.p));
  h.Step(Lost());
  h.Step(Far(h.p));
  EXPECT_EQ(h.s.state, ChildState::kLinking);
  h.Step(Far(h.p));
  EXPECT_EQ(h.s.state, ChildState::kApproaching);
  EXPECT_STREQ(h.LastCause(), "C1: benchmark captured");
  EXPECT_GT(h.last.command.v_mps, 0.0);  // approaches at once
}

TEST(ChildTask, C2ThenC3ThenDirected) {
  Harness h(Params());
  h.Steps(Far(h.p), 2);
  h.Steps(Far(h.p), 20);
  EXPECT_EQ(h.s.state, ChildState::kApproaching);
  h.Step(Near(h.p));
  h.Step(Far(h.p));  // C2 interrupted
  h.Step(Near(h.p));
  EXPECT_EQ(h.s.state, ChildState::kApproaching);
  h.Step(Near(h.p));
  EXPECT_EQ(h.s.state, ChildState::kMatching);
  EXPECT_TRUE(StartsWith(h.LastCause(), "C2"));
  h.Step(AtEntry(h.p));
  EXPECT_EQ(h.s.state, ChildState::kMatching);
  h.Step(AtEntry(h.p));
  EXPECT_EQ(h.s.state, ChildState::kDirected);
  EXPECT_TRUE(StartsWith(h.LastCause(), "C3"));
  EXPECT_DOUBLE_EQ(h.last.command.v_mps, h.p.directed_speed_mps);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
}

void ExpectC4WithMoveOn(Harness& h, ChildState from) {
  ASSERT_EQ(h.s.state, from);
  const ChildCommand before = h.s.last_command;
  // Up to C4: hold the last command, but near the station never forward.
  const bool near_station =
      h.s.last_mother_distance_m < h.p.gains.gate_radius_m + h.p.near_station_margin_m;
  EXPECT_EQ(near_station, from == ChildState::kMatching);  // as these features place it
  const double held_v = near_station ? std::min(before.v_mps, 0.0) : before.v_mps;
  for (int i = 1; i < h.p.lost_frames_for_c4; ++i) {
    h.Step(Lost());
    EXPECT_EQ(h.s.state, from);
    EXPECT_FALSE(h.s.moving_on);
    EXPECT_EQ(h.last.command.v_mps, held_v);
    EXPECT_EQ(h.last.command.omega_radps, before.omega_radps);
  }
  h.Step(Lost());              // C4
  EXPECT_EQ(h.s.state, from);  // does not change its state immediately (experiment II)
  EXPECT_TRUE(h.s.moving_on);
  EXPECT_EQ(h.s.c4_events, 1);
  // Approaching moves on ahead; matching, near the station walls, moves back.
  const double direction = from == ChildState::kMatching ? -1.0 : 1.0;
  EXPECT_GE(direction * h.last.command.v_mps, h.p.c4_move_on_speed_mps);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  double moved = 0.0;
  while (h.s.state == from) {
    moved += direction * h.s.last_command.v_mps * kDt;
    EXPECT_GT(direction * h.s.last_command.v_mps, 0.0);
    h.Step(Lost());
    ASSERT_LT(moved, 1.0);
  }
  EXPECT_EQ(h.s.state, ChildState::kLinking);
  EXPECT_TRUE(StartsWith(h.LastCause(), "C4"));
  const double move_on_m =
      from == ChildState::kMatching ? h.p.c4_move_on_matching_m : h.p.c4_move_on_m;
  EXPECT_GT(move_on_m, 0.0);
  EXPECT_GE(moved + 1e-12, move_on_m);
  EXPECT_LT(moved, move_on_m + h.p.gains.approach_max_speed_mps * kDt + 1e-9);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_NE(h.last.command.omega_radps, 0.0);
}

TEST(ChildTask, C4FromApproachingMovesOnThenLinks) {
  Harness h(Params());
  h.Steps(Far(h.p), 5);
  ExpectC4WithMoveOn(h, ChildState::kApproaching);
  // Linking again, and C1 again.
  h.Steps(Far(h.p), 2);
  EXPECT_EQ(h.s.state, ChildState::kApproaching);
}

TEST(ChildTask, C4FromMatchingMovesOnThenLinks) {
  Harness h(Params());
  h.ToMatching();
  h.Steps(Near(h.p), 3);
  ExpectC4WithMoveOn(h, ChildState::kMatching);
}

TEST(ChildTask, RefoundDuringMoveOnResumes) {
  for (bool matching : {false, true}) {
    Harness h(Params());
    if (matching) {
      h.ToMatching();
    } else {
      h.Steps(Far(h.p), 3);
    }
    const ChildState from = h.s.state;
    h.Steps(Lost(), h.p.lost_frames_for_c4);
    ASSERT_TRUE(h.s.moving_on);
    h.Step(Lost());
    h.Step(matching ? Near(h.p) : Far(h.p));
    EXPECT_EQ(h.s.state, from);
    EXPECT_FALSE(h.s.moving_on);
    h.Steps(Lost(), h.p.lost_frames_for_c4 - 1);
    EXPECT_FALSE(h.s.moving_on);  // the lost count starts again
    EXPECT_EQ(h.s.state, from);
  }
}

TEST(ChildTask, MoveOnEndsAfterItsTimeEvenWithoutProgress) {
  ChildTaskParams p = Params();
  p.stall_window_s = 0.0;  // no collision check
  Harness h(p);
  h.odometry_scale = 0.0;
  h.Steps(Far(h.p), 3);
  h.Steps(Lost(), h.p.lost_frames_for_c4);
  ASSERT_TRUE(h.s.moving_on);
  const int steps = static_cast<int>(std::ceil(h.p.c4_move_on_max_s / kDt));
  h.Steps(Lost(), steps - 1);
  EXPECT_EQ(h.s.state, ChildState::kApproaching);
  h.Step(Lost());
  EXPECT_EQ(h.s.state, ChildState::kLinking);
}

TEST(ChildTask, LinkingTimeoutIsNotFoundOrLost) {
  Harness h(Params());
  EXPECT_TRUE(h.RunUntil(Lost(), ChildState::kFailed));
  EXPECT_EQ(h.s.failure, FailureCause::kNotFound);
  EXPECT_NEAR(h.s.total_time_s, h.p.timeouts.linking_s, kDt);
  EXPECT_TRUE(StartsWith(h.LastCause(), "timeout: linking"));

  Harness g(Params());
  g.Steps(Far(g.p), 3);
  EXPECT_TRUE(g.RunUntil(Lost(), ChildState::kFailed));
  EXPECT_EQ(g.s.failure, FailureCause::kLost);
  EXPECT_EQ(g.transitions.size(), 3u);  // C1, C4, timeout
}

TEST(ChildTask, ApproachingTimeout) {
  Harness h(Params());
  h.Steps(Far(h.p), 2);
  ASSERT_EQ(h.s.state, ChildState::kApproaching);
  EXPECT_TRUE(h.RunUntil(Far(h.p), ChildState::kFailed));
  EXPECT_EQ(h.s.failure, FailureCause::kTimeout);
  EXPECT_STREQ(h.LastCause(), "timeout: approaching");
  EXPECT_NEAR(h.s.total_time_s - 2 * kDt, h.p.timeouts.approaching_s, kDt + 1e-9);
}

TEST(ChildTask, MatchingTimeout) {
  ChildTaskParams p = Params();
  p.matching_stuck_s = 1000;  // no retry first
  Harness h(p);
  h.ToMatching();
  EXPECT_TRUE(h.RunUntil(Misaligned(h.p), ChildState::kFailed));
  EXPECT_EQ(h.s.failure, FailureCause::kTimeout);
  EXPECT_STREQ(h.LastCause(), "timeout: matching");
}

TEST(ChildTask, DirectedTimeoutWithoutThePlatform) {
  Harness h(Params());
  h.ToDirected();
  EXPECT_TRUE(h.RunUntil(Lost(), ChildState::kFailed));
  EXPECT_EQ(h.s.failure, FailureCause::kTimeout);
  EXPECT_STREQ(h.LastCause(), "timeout: directed");
}

TEST(ChildTask, TotalTimeout) {
  ChildTaskParams p = Params();
  p.timeouts.total_s = 5.0;
  Harness h(p);
  EXPECT_TRUE(h.RunUntil(Far(h.p), ChildState::kFailed));
  EXPECT_STREQ(h.LastCause(), "timeout: total");
  EXPECT_NEAR(h.s.total_time_s, 5.0, 1e-9);
}

TEST(ChildTask, DirectedDockedUndockingUndocked) {
  Harness h(Params());
  h.ToDirected();
  // Drives straight for directed_distance_m, then stops and waits.
  double driven = 0.0;
  while (h.last.command.v_mps > 0.0) {
    EXPECT_EQ(h.last.command.omega_radps, 0.0);
    driven += h.last.command.v_mps * kDt;
    h.Step(Lost());  // features lost on the platform: irrelevant now
    ASSERT_EQ(h.s.state, ChildState::kDirected);
  }
  EXPECT_NEAR(driven, h.p.directed_distance_m, h.p.directed_speed_mps * kDt + 1e-9);
  h.Steps(Lost(), 5);
  EXPECT_EQ(h.s.state, ChildState::kDirected);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  h.base.on_platform = true;
  h.Step(Lost());
  EXPECT_EQ(h.s.state, ChildState::kDirected);  // not raised yet
  h.base.platform_raised = true;
  h.Step(Lost());
  EXPECT_EQ(h.s.state, ChildState::kDocked);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  h.base.undock_request = true;
  h.Steps(Lost(), 10);
  EXPECT_EQ(h.s.state, ChildState::kDocked);  // platform still up
  h.base.platform_raised = false;
  h.base.platform_lowered = true;
  h.Step(Lost());
  EXPECT_EQ(h.s.state, ChildState::kUndocking);
  EXPECT_DOUBLE_EQ(h.last.command.v_mps, -h.p.undock_speed_mps);
  EXPECT_TRUE(h.RunUntil(Lost(), ChildState::kUndocked, 200));
  EXPECT_LE(h.s.distance_in_state_m, 0.0);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  std::vector<ChildState> path;
  for (const Transition& t : h.transitions) path.push_back(t.to);
  EXPECT_EQ(path, (std::vector<ChildState>{ChildState::kApproaching, ChildState::kMatching,
                                           ChildState::kDirected, ChildState::kDocked,
                                           ChildState::kUndocking, ChildState::kUndocked}));
}

TEST(ChildTask, UndockingTimeout) {
  Harness h(Params());
  h.ToDocked();
  h.base.undock_request = true;
  h.base.platform_lowered = true;
  h.Step(Lost());
  ASSERT_EQ(h.s.state, ChildState::kUndocking);
  ChildTaskParams p = h.p;
  p.stall_window_s = 0.0;
  h.p = p;
  h.odometry_scale = 0.0;  // wheels spin, nothing moves
  EXPECT_TRUE(h.RunUntil(Lost(), ChildState::kFailed));
  EXPECT_STREQ(h.LastCause(), "timeout: undocking");
}

TEST(ChildTask, RetriesThenMisaligned) {
  Harness h(Params());
  h.ToMatching();
  for (int retry = 1; retry <= h.p.max_retries; ++retry) {
    ASSERT_TRUE(h.RunUntil(Misaligned(h.p), ChildState::kBackingOff,
                           static_cast<int>(h.p.matching_stuck_s / kDt) + 2));
    EXPECT_EQ(h.s.retries, retry);
    EXPECT_TRUE(StartsWith(h.LastCause(), "retry"));
    EXPECT_DOUBLE_EQ(h.last.command.v_mps, -h.p.backoff_speed_mps);
    EXPECT_EQ(h.last.command.omega_radps, 0.0);
    double reversed = 0.0;
    while (h.s.state == ChildState::kBackingOff) {
      reversed -= h.s.last_command.v_mps * kDt;
      h.Step(Lost());
    }
    EXPECT_EQ(h.s.state, ChildState::kApproaching);
    EXPECT_NEAR(reversed, h.p.backoff_distance_m, h.p.backoff_speed_mps * kDt + 1e-9);
    h.Steps(Near(h.p), h.p.c2_frames);
    ASSERT_EQ(h.s.state, ChildState::kMatching);
  }
  ASSERT_TRUE(h.RunUntil(Misaligned(h.p), ChildState::kFailed));
  EXPECT_EQ(h.s.failure, FailureCause::kMisaligned);
  EXPECT_EQ(h.s.retries, h.p.max_retries);
}

TEST(ChildTask, CoordinatedMatchingWaitsWhileMisaligned) {
  Harness h(Params());
  h.ToMatching();
  Features f = Centred(h.p, 0.1, 0.9 * h.p.tolerances.seu_px);  // past the gate, misaligned
  h.Steps(f, 20);
  EXPECT_EQ(h.s.state, ChildState::kMatching);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_NEAR(h.s.close_unaligned_s, 20 * kDt, 1e-9);  // the retry clock runs
  // Before the gate it advances whatever kh.
  h.Step(Centred(h.p, 0.1, 0.5 * h.p.tolerances.seu_px));
  EXPECT_GT(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.s.close_unaligned_s, 0.0);
}

TEST(ChildTask, IndependentRepositionsWhenMisalignedAtTheGate) {
  Harness h(Params(DockingMode::kIndependent));
  h.ToMatching();
  const int steps = static_cast<int>(std::ceil(h.p.independent_backoff_confirm_s / kDt));
  h.Steps(Misaligned(h.p), steps - 1);
  EXPECT_EQ(h.s.state, ChildState::kMatching);
  h.Step(Misaligned(h.p));
  EXPECT_EQ(h.s.state, ChildState::kRepositioning);
  EXPECT_STREQ(h.LastCause(), "retry: misaligned at the gate, repositioning");
  EXPECT_EQ(h.s.retries, 1);
  // The waypoint is the pre-dock point on the entry axis, seen from where the child is:
  // ahead of it and beyond it (backwards along the axis), the heading there facing E.
  const geometry::PoseEstimate pose = geometry::EstimatePose(
      h.p.camera, h.p.mount, Misaligned(h.p).uh_px, Misaligned(h.p).vh_px, Misaligned(h.p).kh);
  ASSERT_TRUE(pose.valid);
  const OdometryPose goal = PreDockWaypoint(pose, h.p.gains.predock_distance_m);
  EXPECT_DOUBLE_EQ(h.s.reposition_goal.x_m, goal.x_m);
  EXPECT_LT(goal.x_m, 0.0);  // the pre-dock point lies behind a child at the gate
  // Straight back first (turning near a wall would sweep into it), then it turns on the
  // spot, drives, and turns to face E; all by odometry.
  EXPECT_DOUBLE_EQ(h.last.command.v_mps, -h.p.backoff_speed_mps);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  while (h.s.reposition_phase == RepositionPhase::kBackOff) h.Step(Lost());
  EXPECT_NEAR(-h.s.distance_in_state_m, h.p.gains.reposition_backoff_m,
              h.p.backoff_speed_mps * kDt);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_NE(h.last.command.omega_radps, 0.0);
  EXPECT_TRUE(h.RunUntil(Lost(), ChildState::kLinking));
  EXPECT_STREQ(h.LastCause(), "repositioned on the entry axis: finding the benchmark");
  EXPECT_NEAR(h.s.odometry.x_m, 0.0, 1e-12);  // reset on entering linking
  // Coordinated mode waits for the mother instead.
  Harness c(Params());
  c.ToMatching();
  c.Steps(Misaligned(c.p), steps + 5);
  EXPECT_EQ(c.s.state, ChildState::kMatching);
}

TEST(ChildTask, BackingOffTimeout) {
  ChildTaskParams p = Params();
  p.stall_window_s = 0.0;
  p.matching_stuck_s = 0.5;
  Harness h(p);
  h.ToMatching();
  ASSERT_TRUE(h.RunUntil(Misaligned(h.p), ChildState::kBackingOff));
  h.odometry_scale = 0.0;
  ASSERT_TRUE(h.RunUntil(Lost(), ChildState::kFailed));
  EXPECT_STREQ(h.LastCause(), "timeout: backing off");
  EXPECT_EQ(h.s.failure, FailureCause::kTimeout);
}

TEST(ChildTask, StallIsACollision) {
  Harness h(Params());
  h.Steps(Far(h.p), 2);
  h.odometry_scale = 0.0;
  ASSERT_TRUE(h.RunUntil(Far(h.p), ChildState::kFailed, 100));
  EXPECT_EQ(h.s.failure, FailureCause::kCollision);
  EXPECT_NEAR(h.s.total_time_s, 0.2 + h.p.stall_window_s, 2 * kDt);
}

TEST(ChildTask, StallOnThePlatformCountsAsArrived) {
  Harness h(Params());
  h.ToDirected();
  h.Steps(Lost(), 3);
  h.odometry_scale = 0.0;  // against the station's back
  h.base.on_platform = true;
  ASSERT_TRUE(h.RunUntil(Lost(), ChildState::kDirected, 1) || h.s.state == ChildState::kDirected);
  h.Steps(Lost(), static_cast<int>(h.p.stall_window_s / kDt) + 2);
  EXPECT_EQ(h.s.state, ChildState::kDirected);
  EXPECT_TRUE(h.s.directed_arrived);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  // Blocked before the platform: a collision.
  Harness g(Params());
  g.ToDirected();
  g.odometry_scale = 0.0;
  ASSERT_TRUE(g.RunUntil(Lost(), ChildState::kFailed, 100));
  EXPECT_EQ(g.s.failure, FailureCause::kCollision);
}

TEST(ChildTask, TerminalStatesCommandExactlyZero) {
  std::vector<Harness> terminal;
  {
    Harness h(Params());
    h.RunUntil(Lost(), ChildState::kFailed);
    terminal.push_back(h);
  }
  {
    Harness h(Params());
    h.ToDocked();
    terminal.push_back(h);
  }
  {
    Harness h(Params());
    h.ToDocked();
    h.base.undock_request = true;
    h.base.platform_lowered = true;
    h.RunUntil(Lost(), ChildState::kUndocked);
    terminal.push_back(h);
  }
  ASSERT_EQ(terminal.size(), 3u);
  for (Harness& h : terminal) {
    ASSERT_TRUE(IsTerminal(h.s.state));
    EXPECT_EQ(h.last.command.v_mps, 0.0);
    EXPECT_EQ(h.last.command.omega_radps, 0.0);
    const ChildState state = h.s.state;
    h.base.undock_request = false;  // so docked stays docked
    for (const Features& f : {Far(h.p), Near(h.p), AtEntry(h.p), Misaligned(h.p), Lost()}) {
      for (int i = 0; i < 50; ++i) {
        h.Step(f);
        EXPECT_EQ(h.s.state, state);
        EXPECT_EQ(h.last.command.v_mps, 0.0);
        EXPECT_EQ(h.last.command.omega_radps, 0.0);
      }
    }
  }
}

TEST(ChildTask, NonFiniteFeaturesCountAsLost) {
  Harness h(Params());
  h.Steps(Features{true, NAN, 150, 0, 50}, 5);
  EXPECT_EQ(h.s.state, ChildState::kLinking);
  EXPECT_EQ(h.s.found_streak, 0);
  EXPECT_FALSE(h.s.ever_found);
}

TEST(ChildTask, IndependentApproachAimsAtTheAxis) {
  // E ahead-right with the entry parallel to the heading: coordinated mode turns toward Ih,
  // independent mode turns further right, toward the axis.
  ChildTaskParams p = Params(DockingMode::kIndependent);
  const geometry::PredictedFeatures pf =
      geometry::PredictFeatures(p.camera, p.mount, {0.3, 1.5, M_PI / 2}, 0.12);
  const Features f{true, pf.uh_px, pf.vh_px, pf.kh, pf.su_px};
  Harness ind(p);
  ind.Steps(f, 2);
  ASSERT_EQ(ind.s.state, ChildState::kApproaching);
  Harness co(Params());
  co.Steps(f, 2);
  EXPECT_LT(co.last.command.omega_radps, 0.0);
  EXPECT_LT(ind.last.command.omega_radps, co.last.command.omega_radps);
}

// Team: the sweep, the grant, the standoff, the capsule.

TEST(ChildTaskTeam, LinkingClearsTheSweepWhenTheMotherReportsItBlockedAndSomethingIsNear) {
  Harness h(Params());
  h.base.sweep_blocked = true;
  h.base.obstacle_m = 0.2;                   // nearer than clear_range_m
  h.base.obstacle_bearing_rad = M_PI / 2.0;  // on its left
  h.base.clear_front_half_m = h.base.clear_rear_half_m = 0.2;
  h.Step(Lost());
  ASSERT_EQ(h.s.state, ChildState::kClearing);
  EXPECT_STREQ(h.LastCause(), "sweep blocked and an obstacle near: clearing");
  // Beside it: straight on (no turn), never into it.
  EXPECT_NE(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  // Clear: nothing within clear_range_m + the hysteresis.
  h.base.obstacle_m = h.p.clear_range_m + h.p.clear_hysteresis_m;
  h.Step(Lost());
  EXPECT_EQ(h.s.state, ChildState::kLinking);
  EXPECT_STREQ(h.LastCause(), "clear: nothing near");
}

TEST(ChildTaskTeam, TooNearToTurnClearsWhateverTheMotherSaysAndNeverTurns) {
  Harness h(Params());
  h.base.obstacle_m = 0.5 * h.p.turn_clearance_m;
  h.base.obstacle_bearing_rad = 0.0;  // ahead: back away
  h.Step(Lost());
  ASSERT_EQ(h.s.state, ChildState::kClearing);
  EXPECT_LT(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  // Boxed in ahead and behind: it stops.
  h.base.clear_behind_m = 0.01;
  h.Step(Lost());
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  // It never clears for ever: the timeout ends it, failed, zero velocity.
  ASSERT_TRUE(h.RunUntil(Lost(), ChildState::kFailed));
  EXPECT_EQ(h.s.failure, FailureCause::kTimeout);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
}

TEST(ChildTaskTeam, NotGrantedWaitsAtTheStandoffWithoutC4AndComesInWhenGranted) {
  Harness h(Params());
  h.base.granted = false;
  h.Steps(Far(h.p), h.p.c1_frames);  // C1 -> approaching
  h.Step(Far(h.p));
  ASSERT_EQ(h.s.state, ChildState::kWaiting);
  EXPECT_STREQ(h.LastCause(), "not granted: waiting at the standoff");
  // Far out: it closes in toward the standoff, facing Ih.
  EXPECT_GT(h.last.command.v_mps, 0.0);
  // Lost for far longer than C4's frames: it stands still and stays waiting.
  h.Steps(Lost(), 20 * h.p.lost_frames_for_c4);
  EXPECT_EQ(h.s.state, ChildState::kWaiting);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  // Granted while blind: it finds the benchmark first.
  h.base.granted = true;
  h.Step(Lost());
  EXPECT_EQ(h.s.state, ChildState::kLinking);
  EXPECT_STREQ(h.LastCause(), "granted: finding the benchmark");
}

TEST(ChildTaskTeam, WaitingFailsOnlyAfterItsTimeout) {
  ChildTaskParams p = Params();
  p.timeouts.waiting_s = 5.0;
  Harness h(p);
  h.base.granted = false;
  h.Steps(Far(h.p), h.p.c1_frames + 1);
  ASSERT_EQ(h.s.state, ChildState::kWaiting);
  ASSERT_TRUE(h.RunUntil(Lost(), ChildState::kFailed));
  EXPECT_STREQ(h.LastCause(), "timeout: waiting for the grant");
  EXPECT_EQ(h.s.failure, FailureCause::kTimeout);
}

TEST(ChildTaskTeam, AWaitingChildGivesWayToOneInFrontOfIt) {
  Harness h(Params());
  h.base.granted = false;
  h.base.in_team = true;
  h.Steps(Far(h.p), h.p.c1_frames + 1);
  ASSERT_EQ(h.s.state, ChildState::kWaiting);
  h.base.clear_front_half_m = 0.5 * h.p.team_yield_m;
  h.Step(Far(h.p));
  EXPECT_LT(h.last.command.v_mps, 0.0);
  // Approaching (granted) it does not drive into a robot in its front half.
  Harness g(Params());
  g.base.in_team = true;
  g.Steps(Far(g.p), g.p.c1_frames);
  ASSERT_EQ(g.s.state, ChildState::kApproaching);
  g.Step(Far(g.p));
  EXPECT_GT(g.last.command.v_mps, 0.0);
  g.base.clear_front_half_m = 0.5 * g.p.team_keep_clear_m;
  g.Step(Far(g.p));
  EXPECT_EQ(g.last.command.v_mps, 0.0);
}

TEST(ChildTaskTeam, HeldByTheStationItIsDockedAndBacksOutWhenReleased) {
  Harness h(Params());
  h.base.held = true;
  h.base.platform_lowered = false;
  h.Step(Lost());
  ASSERT_EQ(h.s.state, ChildState::kDocked);
  EXPECT_STREQ(h.LastCause(), "held by the station: docked");
  h.base.held = false;
  h.base.platform_lowered = true;
  h.base.undock_request = true;
  h.Step(Lost());
  EXPECT_EQ(h.s.state, ChildState::kUndocking);
  EXPECT_LT(h.last.command.v_mps, 0.0);
  ASSERT_TRUE(h.RunUntil(Lost(), ChildState::kUndocked));
  EXPECT_EQ(h.last.command.v_mps, 0.0);
}

// A team child held by the station, then released on the lowered platform.
void HoldThenRelease(Harness& h) {
  h.base.in_team = true;
  h.base.held = true;
  h.base.platform_lowered = false;
  h.Step(Lost());
  h.base.held = false;
  h.base.platform_lowered = true;
  h.base.undock_request = true;
}

// Released by the station, a team child backs out and parks to the side its ring sees
// clearer; the pose is from its own odometry, in its frame as it left the platform.
OdometryPose ReleaseAndPark(Harness& h) {
  HoldThenRelease(h);
  EXPECT_TRUE(h.RunUntil(Lost(), ChildState::kParking, 400));
  EXPECT_STREQ(h.LastCause(), "reversed off the platform: parking off the entry axis");
  OdometryPose parked;
  for (int i = 0; i < 2000 && h.s.state == ChildState::kParking; ++i) {
    parked = h.s.odometry;
    h.Step(Lost());
  }
  EXPECT_EQ(h.s.state, ChildState::kUndocked);
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  return parked;
}

TEST(ChildTaskTeam, ReleasedItParksOffTheEntryAxisOnItsClearerSide) {
  Harness left(Params());
  const OdometryPose l = ReleaseAndPark(left);
  EXPECT_STREQ(left.LastCause(), "undocked: parked clear of the entry corridor");
  // It stops within 2 cm of its place; the pose seen is the one a step before it stopped.
  const double within_m = 0.02 + left.p.gains.reposition_speed_mps * kDt + 1e-6;
  EXPECT_NEAR(l.x_m, 0.0, within_m);
  EXPECT_NEAR(l.y_m, left.p.park_lateral_m, within_m);  // a tie: left
  Harness right(Params());
  right.base.clear_left_m = 0.3;  // something on its left
  right.base.clear_right_m = 0.5;
  const OdometryPose r = ReleaseAndPark(right);
  EXPECT_NEAR(r.y_m, -right.p.park_lateral_m, within_m);
  // Alone it stays on the axis, as before.
  Harness alone(Params());
  alone.ToDocked();
  alone.base.undock_request = true;
  alone.base.platform_lowered = true;
  alone.base.platform_raised = false;
  ASSERT_TRUE(alone.RunUntil(Lost(), ChildState::kUndocked, 400));
  for (const Transition& t : alone.transitions) EXPECT_NE(t.to, ChildState::kParking);
}

// Released with a target pose (the mother's frame M), it backs out, drives straight to the
// target and turns to its heading; its true pose in M, integrated here from its own
// commands from the docked pose, ends at the target.
TEST(ChildTaskTeam, ReleasedWithATargetPoseItParksThere) {
  const ParkTarget targets[] = {{true, -1.2, 0.8, util::kPi / 2.0},
                                {true, -1.0, -1.1, -util::kPi / 4.0},
                                {true, 0.1, 1.3, 0.0},
                                {true, -2.5, 0.0, util::kPi}};
  for (const ParkTarget& target : targets) {
    Harness h(Params());
    HoldThenRelease(h);
    h.base.park_target = target;
    double x = h.p.docked_x_M_m, y = h.p.docked_y_M_m, yaw = 0.0;  // facing her +x
    int steps = 0;
    for (; steps < 20000 && h.s.state != ChildState::kUndocked; ++steps) {
      const ChildCommand c = h.s.last_command;  // what the harness's odometry integrates
      const double mid = yaw + 0.5 * c.omega_radps * kDt;
      x += c.v_mps * kDt * std::cos(mid);
      y += c.v_mps * kDt * std::sin(mid);
      yaw += c.omega_radps * kDt;
      h.Step(Lost());
      if (h.s.state == ChildState::kUndocking) h.base.park_target = ParkTarget{};  // latched
    }
    ASSERT_EQ(h.s.state, ChildState::kUndocked) << target.x_m << ", " << target.y_m;
    EXPECT_STREQ(h.LastCause(), "undocked: parked at its target pose");
    // The last step's command moved it too.
    const double within_m = 0.02 + h.p.gains.reposition_speed_mps * kDt + 1e-6;
    EXPECT_NEAR(x, target.x_m, within_m) << target.y_m;
    EXPECT_NEAR(y, target.y_m, within_m) << target.x_m;
    EXPECT_NEAR(util::WrapToPi(yaw - target.yaw_rad), 0.0, 0.03 + 0.1) << target.x_m;
    EXPECT_EQ(h.last.command.v_mps, 0.0);
    EXPECT_EQ(h.last.command.omega_radps, 0.0);
    bool through_parking = false;
    for (const Transition& t : h.transitions) through_parking |= t.to == ChildState::kParking;
    EXPECT_TRUE(through_parking);
  }
}

TEST(ChildTaskTeam, ParkingStopsShortOfAnythingInItsWay) {
  // Too near to turn on the spot: it stays on the axis.
  Harness h(Params());
  h.base.obstacle_m = 0.5 * h.p.turn_clearance_m;
  HoldThenRelease(h);
  ASSERT_TRUE(h.RunUntil(Lost(), ChildState::kUndocked, 400));
  EXPECT_STREQ(h.LastCause(), "undocked: too near an obstacle to turn, parked on the axis");
  // Something ahead once it has turned: it stops there.
  Harness g(Params());
  HoldThenRelease(g);
  ASSERT_TRUE(g.RunUntil(Lost(), ChildState::kParking, 400));
  for (int i = 0; i < 400 && g.s.reposition_phase != RepositionPhase::kDriveToGoal; ++i)
    g.Step(Lost());
  ASSERT_EQ(g.s.reposition_phase, RepositionPhase::kDriveToGoal);
  g.base.clear_ahead_m = 0.5 * g.p.team_keep_clear_m;
  g.Step(Lost());
  EXPECT_EQ(g.s.state, ChildState::kUndocked);
  EXPECT_STREQ(g.LastCause(), "undocked: parked short, something ahead");
  EXPECT_EQ(g.last.command.v_mps, 0.0);
}

TEST(ChildTaskTeam, HeldByARobotAheadItGoesRoundItOnItsClearerSide) {
  Harness h(Params());
  h.base.in_team = true;
  h.Steps(Far(h.p), h.p.c1_frames);
  ASSERT_EQ(h.s.state, ChildState::kApproaching);
  h.base.clear_front_half_m = 0.5 * h.p.team_keep_clear_m;  // a robot stands in its way
  h.base.clear_left_m = 0.3;
  h.base.clear_right_m = 0.6;
  const int held_frames = static_cast<int>(h.p.team_blocked_s / kDt);
  h.Steps(Far(h.p), held_frames - 2);
  EXPECT_EQ(h.s.state, ChildState::kApproaching) << "held, not yet blocked";
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  ASSERT_TRUE(h.RunUntil(Far(h.p), ChildState::kRepositioning, 10));
  EXPECT_STREQ(h.LastCause(), "blocked by a robot ahead: going round it");
  EXPECT_EQ(h.s.retries, 1);
  EXPECT_LT(h.s.reposition_goal.y_m, 0.0) << "its right is clearer";
  EXPECT_LT(h.last.command.v_mps, 0.0) << "first a little back";
  h.base.clear_front_half_m = 1e9;  // beside it now
  ASSERT_TRUE(h.RunUntil(Far(h.p), ChildState::kApproaching, 2000));
  EXPECT_STREQ(h.LastCause(), "went round: benchmark in view");
  // Held again and again: after max_retries it no longer goes round (the approach's
  // timeout ends it).
  ChildTaskParams p = Params();
  p.max_retries = 0;
  Harness g(p);
  g.base.in_team = true;
  g.base.clear_front_half_m = 0.5 * g.p.team_keep_clear_m;
  g.Steps(Far(g.p), g.p.c1_frames + 3 * held_frames);
  EXPECT_EQ(g.s.state, ChildState::kApproaching);
  // Alone, no bubble, no detour.
  Harness alone(Params());
  alone.base.clear_front_half_m = 0.5 * alone.p.team_keep_clear_m;
  alone.Steps(Far(alone.p), alone.p.c1_frames + 3 * held_frames);
  for (const Transition& t : alone.transitions) EXPECT_NE(t.to, ChildState::kRepositioning);
}

TEST(ChildTaskTeam, LinkingTimeoutPausesWhileTheMotherServesAnother) {
  Harness h(Params());
  h.base.granted = false;
  h.base.mother_busy = true;
  const int beyond = static_cast<int>(2 * h.p.timeouts.linking_s / kDt);
  h.Steps(Lost(), beyond);
  EXPECT_EQ(h.s.state, ChildState::kLinking);
  h.base.mother_busy = false;
  ASSERT_TRUE(h.RunUntil(Lost(), ChildState::kFailed, beyond));
  EXPECT_EQ(h.s.failure, FailureCause::kNotFound);
}

TEST(ChildTaskTeam, AloneNothingChanges) {
  // A child alone is always granted and never told the sweep is blocked: linking goes to
  // approaching on C1 as before.
  Harness h(Params());
  h.Steps(Far(h.p), h.p.c1_frames);
  EXPECT_EQ(h.s.state, ChildState::kApproaching);
  h.Steps(Far(h.p), 10);
  EXPECT_EQ(h.s.state, ChildState::kApproaching);
}

// --- What the ring sees at the station (the harsh profile's wheels and camera mounting) ---

TEST(ChildTaskRing, DirectedSteersBetweenTheWallsItSeesAndHoldsTheHeadingWithout) {
  Harness h(Params());
  h.ToDirected();
  // No walls in reach: the heading C3 was met at (here 0), so straight on.
  h.Step(Lost());
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  // Both walls 45 deg ahead, 1 cm more room on its right: it turns right (clockwise) at the
  // centring gain times half the difference, low-passed from zero (C3 has just put it on
  // the axis): the first reading counts dt / time constant of itself.
  h.base.clear_45_left_m = 0.02;
  h.base.clear_45_right_m = 0.04;
  h.Step(Lost());
  ASSERT_EQ(h.s.state, ChildState::kDirected);
  EXPECT_TRUE(h.s.walls_seen);
  const double weight = kDt / h.p.directed_wall_time_constant_s;
  ASSERT_LT(weight, 1.0);
  const double full_radps = -h.p.directed_centring_gain_per_m_s * 0.01;
  EXPECT_NEAR(h.last.command.omega_radps, weight * full_radps, 1e-12);
  // The same reading held: the filter's exponential approach to all of it.
  double expected_m = weight * 0.01;
  for (int i = 0; i < 10; ++i) {
    h.Step(Lost());
    ASSERT_EQ(h.s.state, ChildState::kDirected);
    expected_m += weight * (0.01 - expected_m);
  }
  EXPECT_NEAR(h.s.wall_offset_m, expected_m, 1e-12);
  EXPECT_NEAR(h.last.command.omega_radps, -h.p.directed_centring_gain_per_m_s * expected_m, 1e-12);
  EXPECT_LT(std::fabs(h.last.command.omega_radps - full_radps), 0.05 * std::fabs(full_radps));
  // Mirrored: left.
  Harness m(Params());
  m.ToDirected();
  m.base.clear_45_left_m = 0.04;
  m.base.clear_45_right_m = 0.02;
  m.Step(Lost());
  EXPECT_NEAR(m.last.command.omega_radps, -weight * full_radps, 1e-12);
  // A wall beyond directed_wall_range_m is not the station's: back to the heading.
  h.base.clear_45_right_m = h.p.directed_wall_range_m + 0.01;
  h.Step(Lost());
  EXPECT_FALSE(h.s.walls_seen);
  EXPECT_NEAR(h.last.command.omega_radps, -h.p.directed_heading_gain_per_s * h.s.odometry.yaw_rad,
              1e-12);
}

TEST(ChildTaskRing, DirectedCentringGainZeroKeepsThePapersBlindDrive) {
  ChildTaskParams p = Params();
  p.directed_centring_gain_per_m_s = 0.0;
  Harness h(p);
  h.ToDirected();
  h.base.clear_45_left_m = 0.01;
  h.base.clear_45_right_m = 0.04;
  h.Steps(Lost(), 3);
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
}

TEST(ChildTaskRing, DirectedStopsWhereItsRingSeesTheRearFaceBeforeOdometrySaysSo) {
  Harness h(Params());
  h.ToDirected();
  // The face 10 cm ahead now: it must stop within directed_front_clearance_m of it, well
  // before directed_distance_m of odometry.
  const double face_m = 0.10;
  ASSERT_LT(face_m, h.p.directed_distance_m);
  for (int i = 0; i < 200 && h.last.command.v_mps > 0.0; ++i) {
    // Where it will be once this step's odometry is in.
    h.base.clear_front_m = face_m - (h.s.distance_in_state_m + h.s.last_command.v_mps * kDt);
    h.Step(Lost());
  }
  EXPECT_EQ(h.last.command.v_mps, 0.0);
  EXPECT_EQ(h.s.state, ChildState::kDirected);
  EXPECT_TRUE(h.s.directed_arrived);
  const double left_m = face_m - h.s.distance_in_state_m;
  EXPECT_GE(left_m, h.p.directed_front_clearance_m - h.p.directed_speed_mps * kDt - 1e-9);
  EXPECT_LE(left_m, h.p.directed_front_clearance_m + 1e-9);
  EXPECT_LT(h.s.distance_in_state_m, h.p.directed_distance_m);
}

TEST(ChildTaskRing, AlignedCameraButBodyOffTheAxisAtTheEntranceRetriesAndLearnsTheMounting) {
  Harness h(Params());
  h.p.entry_spare_m = 0.01;  // 1 cm each side, as the default station
  h.ToMatching();
  // The walls' ends 22.5 deg ahead while it comes in aligned: 4 cm more room on its right,
  // so its body stands left of the axis by entry_lateral_gain x 2 cm (once the low-pass has
  // risen), beyond the spare less the margin.
  h.base.clear_22_left_m = 0.03;
  h.base.clear_22_right_m = 0.07;
  ASSERT_GT(h.p.entry_lateral_gain * 0.02, h.p.entry_spare_m - h.p.entry_margin_m);
  ASSERT_TRUE(h.RunUntil(Near(h.p), ChildState::kBackingOff, 50));
  EXPECT_TRUE(StartsWith(h.LastCause(), "retry: off the axis at the entrance"));
  EXPECT_EQ(h.s.retries, 1);
  // Its camera saw the axis head-on, so the whole offset is the mounting's: the camera must
  // stand to the right by offset / (range + camera_forward_m).
  EXPECT_GT(h.s.entry_bias_rad, 0.0);
  EXPECT_LT(h.s.entry_bias_rad, 0.2);
}

TEST(ChildTaskRing, CentredAtTheEntranceGoesThroughOnC3) {
  Harness h(Params());
  h.ToMatching();
  h.base.clear_22_left_m = 0.03;
  h.base.clear_22_right_m = 0.032;  // 1 mm: within the spare
  h.Steps(AtEntry(h.p), h.p.c3_frames);
  EXPECT_EQ(h.s.state, ChildState::kDirected);
  EXPECT_EQ(h.s.entry_bias_rad, 0.0);
}

TEST(ChildTaskRing, RangeFromSuIsTheCriterionDistanceAtSeuAndInverseInSu) {
  const ChildTaskParams p = Params();
  const double de_m = p.calibration.criterion_distance_m;
  EXPECT_NEAR(RangeFromSuM(p, p.tolerances.seu_px), de_m, 1e-12);
  // Farther at half the length: the depth along the optical axis doubles, which is
  // 2 de + h tan(tilt) along the floor.
  EXPECT_NEAR(RangeFromSuM(p, p.tolerances.seu_px / 2.0),
              2.0 * de_m + p.mount.benchmark_height_m * std::tan(p.mount.tilt_rad), 1e-12);
  // Against the projection: a head-on benchmark at 0.8 m is imaged at su, which gives it back.
  const double length_m = 0.12;
  const geometry::PredictedFeatures at =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, 0.8, M_PI / 2}, length_m);
  ChildTaskParams q = p;
  q.tolerances.seu_px =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, de_m, M_PI / 2}, length_m).su_px;
  EXPECT_NEAR(RangeFromSuM(q, at.su_px), 0.8, 0.01);
  for (double bad : {0.0, -5.0, double(NAN), -double(INFINITY)})
    EXPECT_EQ(RangeFromSuM(p, bad), 0.0) << bad;
}

TEST(ChildTaskRing, BodyAlignedFeaturesAlignTheBodyWhereTheCameraIsOffItsCentre) {
  const ChildTaskParams p = Params();
  const Features f = AtEntry(p);
  // No bias, or features not usable: unchanged.
  const Features same = BodyAlignedFeatures(p, 0.0, f);
  EXPECT_EQ(same.kh, f.kh);
  EXPECT_EQ(same.uh_px, f.uh_px);
  EXPECT_EQ(BodyAlignedFeatures(p, 0.05, Lost()).found, false);
  // The camera standing 0.05 rad round to the right sees kh_off when the body is aligned:
  // shifted, those features read as aligned (the head-on kh).
  const double ye_m = RangeFromSuM(p, f.su_px);
  const double head_on =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, ye_m, M_PI / 2}, 0.1).kh;
  const double off =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, ye_m, M_PI / 2 - 0.05}, 0.1).kh;
  ASSERT_GT(std::fabs(off - head_on), 1e-3);
  Features seen = f;
  seen.kh = off;
  EXPECT_NEAR(BodyAlignedFeatures(p, 0.05, seen).kh, head_on, 1e-12);
  // Only kh moves.
  EXPECT_EQ(BodyAlignedFeatures(p, 0.05, seen).su_px, f.su_px);
  EXPECT_EQ(BodyAlignedFeatures(p, 0.05, seen).uh_px, f.uh_px);
}

TEST(ChildTaskRing, CameraEntryAngleReadsTheAngleItWasImagedAt) {
  ChildTaskParams p = Params();
  const double length_m = 0.12, de_m = p.calibration.criterion_distance_m;
  p.tolerances.seu_px =
      geometry::PredictFeatures(p.camera, p.mount, {0.0, de_m, M_PI / 2}, length_m).su_px;
  for (double angle_rad : {-0.15, -0.05, 0.0, 0.05, 0.15}) {
    const geometry::PredictedFeatures g =
        geometry::PredictFeatures(p.camera, p.mount, {0.0, 0.5, M_PI / 2 + angle_rad}, length_m);
    ASSERT_TRUE(g.in_view);
    const Features f{true, g.uh_px, g.vh_px, g.kh, g.su_px};
    EXPECT_NEAR(CameraEntryAngleRad(p, f), angle_rad, 0.02) << angle_rad;
  }
  EXPECT_EQ(CameraEntryAngleRad(p, Lost()), 0.0);
}

}  // namespace
}  // namespace mdock::control
