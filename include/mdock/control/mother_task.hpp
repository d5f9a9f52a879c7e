// The mother's task machine (section 3.3, Fig. 5) as a pure function
// (params, state, inputs) -> (next state, command), driven by the feature messages the
// child sends over a lossy link and by the platform's own sensors.
//
//   linking --C1 (child captured the benchmark)--> aligning --C3 (child directed)--> directing
//   directing --child on the platform for lift_delay_s--> lifting --raised--> holding
//   holding --undock request--> lowering --lowered--> idle
// Timeouts and a failed child end in failed. Independent mode runs the same machine but
// never turns (omega = 0 always).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/child_task.hpp"
#include "mdock/control/features.hpp"
#include "mdock/control/mother_control_law.hpp"
#include "mdock/util/fields.hpp"

namespace mdock::control {

enum class MotherState {
  kLinking,
  kAligning,
  kDirecting,
  kLifting,
  kHolding,
  kLowering,
  kIdle,
  kFailed
};
const char* ToString(MotherState s);
// Fig. 14's m_state: 1..3 for linking, aligning, directing; 0 otherwise.
int PaperMState(MotherState s);

enum class PlatformCommand { kHold, kRaise, kLower };
const char* ToString(PlatformCommand c);

// What the child sends each frame: its features and its task state.
struct FeatureMessage {
  std::uint32_t seq = 0;        // increases by one per message (wraps around)
  double capture_time_s = 0.0;  // when the frame was captured, child clock
  Features features;
  ChildState child_state = ChildState::kLinking;
  // In a team: who speaks (0: a child alone), and its request's priority (higher first
  // under the `priority` policy). A child past linking asks to dock.
  std::uint32_t child_id = 0;
  std::int32_t priority = 0;
  FailureCause failure = FailureCause::kNone;  // why it failed (child_state failed)
};

// What the mother tells every child, each step: whom she serves, and whether her turn is
// held by a robot inside her sweep.
struct MotherStatus {
  std::uint32_t seq = 0;
  double stamp_s = 0.0;  // her clock
  MotherState state = MotherState::kLinking;
  std::uint32_t served_child_id = 0;   // granted; 0 none
  std::uint32_t release_child_id = 0;  // lowered on the platform: it may back out
  ParkTarget release_park;             // ... to park there (in her frame), if given
  bool sweep_blocked = false;
  std::uint8_t station_state = 0;  // a team's StationState (station_task.hpp); 0 alone
  bool halted = false;  // her mission was canceled: every child holds still until the next
};

struct MotherInputs {
  FeatureMessage message;      // the latest message the link delivered
  bool new_message = false;    // message arrived during this step (it may still be old)
  double message_age_s = 0.0;  // now - message.capture_time_s
  double dt_s = 0.0;
  bool child_on_platform = false;  // platform sensor
  bool platform_raised = false;
  bool platform_lowered = false;
  bool undock_request = false;
};

struct MotherCommand {
  double omega_radps = 0.0;  // counter-clockwise positive, seen from above
  PlatformCommand platform = PlatformCommand::kHold;
};

struct MotherTimeouts {
  double linking_s = 75.0;    // longer than the child's linking timeout
  double aligning_s = 240.0;  // generous: the child may re-link and retry meanwhile
  double directing_s = 30.0;
  double lifting_s = 15.0;
  double lowering_s = 15.0;
};

struct MotherTaskParams {
  DockingMode mode = DockingMode::kCoordinated;
  MotherGains gains;
  double seu_px = 203.0;           // eq. 7's su criterion, to normalise kh
  double link_omega_radps = 0.15;  // linking: slower than the child's 0.6 rad/s
  double feature_timeout_s = 0.3;  // older features are stale: stop turning
  double lift_delay_s = 0.5;       // child on the platform this long before lifting
  // Hold still once su >= hold_su_ratio * seu: the child has passed its gate (aligned) and
  // its front is near or between the station walls, which her turn would sweep into it.
  // 0 turns the hold off.
  double hold_su_ratio = 0.0;
  // She stays aligning, still, while the child re-links (experiment II), but goes back to
  // linking when it has been linking this long (more than a turn of the child): the
  // benchmark may be out of its sight from there. 0 never.
  double relink_s = 15.0;
  MotherTimeouts timeouts;

  // The tuning, as the YAML's control.mother has it (the gains flattened into it). seu and
  // where she holds still follow from the calibration and the bodies
  // (robot::MotherTaskParamsFor).
  template <class Archive>
  void Serialize(Archive& a) {
    using util::Bound;
    using util::In;
    constexpr Bound kOpen = Bound::kOpen;
    a.Field("k_align_radps", gains.k_align_radps, In(0.0, 100.0, kOpen));
    a.Field("max_omega_radps", gains.max_omega_radps, In(0.0, 100.0, kOpen));
    a.Field("min_omega_radps", gains.min_omega_radps, In(0.0, gains.max_omega_radps));
    a.Field("dead_band", gains.dead_band, In(0.0, 10.0));
    a.Field("max_su_scale", gains.max_su_scale, In(0.0, 1000.0, kOpen));
    a.Field("link_omega_radps", link_omega_radps, In(0.0, 100.0));
    a.Field("feature_timeout_s", feature_timeout_s, In(0.0, 60.0, kOpen));
    a.Field("lift_delay_s", lift_delay_s, In(0.0, 60.0));
    a.Field("relink_s", relink_s, In(0.0, 1e5));
    a.Section("timeouts", [this](auto& t) {
      const util::Range positive = In(0.0, 1e5, kOpen);
      t.Field("linking_s", timeouts.linking_s, positive);
      t.Field("aligning_s", timeouts.aligning_s, positive);
      t.Field("directing_s", timeouts.directing_s, positive);
      t.Field("lifting_s", timeouts.lifting_s, positive);
      t.Field("lowering_s", timeouts.lowering_s, positive);
    });
  }

  // One line per bad field, the tuning named as in the YAML; empty when usable.
  std::vector<std::string> Validate() const;
};

struct MotherTaskState {
  MotherState state = MotherState::kLinking;
  double time_in_state_s = 0.0;
  double total_time_s = 0.0;
  bool have_message = false;       // a message has been accepted
  std::uint32_t last_seq = 0;      // seq of the last accepted message
  FeatureMessage last_message;     // the last accepted message
  double message_age_s = 1e9;      // its age now
  double align_omega_radps = 0.0;  // computed from the last accepted message
  double on_platform_s = 0.0;      // child on the platform continuously
  double child_linking_s = 0.0;    // the child has reported linking continuously this long
  int accepted = 0;                // messages accepted
  int rejected = 0;                // duplicate or late messages ignored
  FailureCause failure = FailureCause::kNone;
};

struct MotherTransition {
  MotherState from = MotherState::kLinking;
  MotherState to = MotherState::kLinking;
  const char* cause = "";
};

struct MotherStep {
  MotherTaskState next;
  MotherCommand command;
  bool transitioned = false;
  MotherTransition transition;
};

// Serial-number order (RFC 1982) on 32-bit sequence numbers: a is newer than b.
bool SeqNewer(std::uint32_t a, std::uint32_t b);

// C1 as the mother sees it: the child reports a state past linking.
bool ChildCapturedBenchmark(ChildState s);
// C3 as the mother sees it: the child reports directed (or already docked).
bool ChildDirected(ChildState s);

MotherStep StepMother(const MotherTaskParams& p, const MotherTaskState& s, const MotherInputs& in);

}  // namespace mdock::control
