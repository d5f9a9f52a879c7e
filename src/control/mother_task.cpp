#include "mdock/control/mother_task.hpp"

#include <cmath>

#include "mdock/util/range_check.hpp"
#include "thresholds.hpp"

namespace mdock::control {

const char* ToString(MotherState s) {
  switch (s) {
    case MotherState::kLinking: return "linking";
    case MotherState::kAligning: return "aligning";
    case MotherState::kDirecting: return "directing";
    case MotherState::kLifting: return "lifting";
    case MotherState::kHolding: return "holding";
    case MotherState::kLowering: return "lowering";
    case MotherState::kIdle: return "idle";
    case MotherState::kFailed: return "failed";
  }
  return "unknown";
}

int PaperMState(MotherState s) {
  switch (s) {
    case MotherState::kLinking: return 1;
    case MotherState::kAligning: return 2;
    case MotherState::kDirecting: return 3;
    default: return 0;
  }
}

const char* ToString(PlatformCommand c) {
  switch (c) {
    case PlatformCommand::kHold: return "hold";
    case PlatformCommand::kRaise: return "raise";
    case PlatformCommand::kLower: return "lower";
  }
  return "unknown";
}

std::vector<std::string> MotherTaskParams::Validate() const {
  std::vector<std::string> e;
  using util::Bound;
  using util::CheckRange;
  if (mode != DockingMode::kCoordinated && mode != DockingMode::kIndependent) {
    e.push_back("mode: must be coordinated or independent, got " +
                std::to_string(static_cast<int>(mode)));
  }
  // What follows from the calibration and the bodies.
  CheckRange(e, "seu_px", seu_px, 0.0, 1e6, Bound::kOpen);
  CheckRange(e, "hold_su_ratio", hold_su_ratio, 0.0, 2.0);
  // The tuning.
  for (std::string& p : util::ValidateFields(*this)) e.push_back(std::move(p));
  return e;
}

bool SeqNewer(std::uint32_t a, std::uint32_t b) {
  return a != b && static_cast<std::uint32_t>(a - b) < 0x80000000u;
}

bool ChildCapturedBenchmark(ChildState s) {
  return s == ChildState::kApproaching || s == ChildState::kMatching ||
         s == ChildState::kDirected || s == ChildState::kBackingOff ||
         s == ChildState::kRepositioning || s == ChildState::kWaiting || s == ChildState::kDocked;
}

bool ChildDirected(ChildState s) { return s == ChildState::kDirected || s == ChildState::kDocked; }

namespace {

using detail::Elapsed;

void Enter(MotherStep& step, MotherState to, const char* cause) {
  step.transitioned = true;
  step.transition = MotherTransition{step.next.state, to, cause};
  step.next.state = to;
  step.next.time_in_state_s = 0.0;
  step.next.on_platform_s = 0.0;
}

void Fail(MotherStep& step, FailureCause cause, const char* text) {
  Enter(step, MotherState::kFailed, text);
  step.next.failure = cause;
}

// The turn a newly accepted message asks for: none while the child is linking or has lost
// the benchmark (the mother keeps aligning but holds still), or is driving in.
double AlignOmegaFor(const MotherTaskParams& p, const FeatureMessage& m) {
  if (p.mode != DockingMode::kCoordinated || !FeaturesUsable(m.features)) return 0.0;
  const ChildState c = m.child_state;
  if (c != ChildState::kApproaching && c != ChildState::kMatching && c != ChildState::kBackingOff) {
    return 0.0;
  }
  if (p.hold_su_ratio > 0.0 && m.features.su_px >= p.hold_su_ratio * p.seu_px) return 0.0;
  return AlignOmega(p.gains, m.features.kh, m.features.su_px, p.seu_px);
}

// Never act twice on one message, nor on one older than what was already acted on. True
// when this step's message is accepted.
bool AcceptMessage(const MotherTaskParams& p, const MotherTaskState& s, const MotherInputs& in,
                   MotherTaskState& n) {
  if (!in.new_message) return false;
  if (s.have_message && !SeqNewer(in.message.seq, s.last_seq)) {
    ++n.rejected;
    return false;
  }
  n.have_message = true;
  n.last_seq = in.message.seq;
  n.last_message = in.message;
  n.message_age_s = in.message_age_s;
  n.align_omega_radps = AlignOmegaFor(p, in.message);
  ++n.accepted;
  return true;
}

// Linking and aligning: C1 and C3 as the child reports them, the platform's sensor, the
// timeouts, and turning again when the child has been linking too long.
void StepLinkingOrAligning(const MotherTaskParams& p, const MotherTaskState& s,
                           const MotherInputs& in, bool accepted, MotherStep& step) {
  MotherTaskState& n = step.next;
  const ChildState child = n.last_message.child_state;
  if (in.child_on_platform) {
    Enter(step, MotherState::kDirecting, "platform sensor: child on the platform");
  } else if (accepted && ChildDirected(child)) {
    Enter(step, MotherState::kDirecting, "C3: child directed");
  } else if (s.state == MotherState::kLinking && accepted && ChildCapturedBenchmark(child)) {
    Enter(step, MotherState::kAligning, "C1: child captured the benchmark");
  } else if (s.state == MotherState::kLinking && Elapsed(n.time_in_state_s, p.timeouts.linking_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: linking");
  } else if (s.state == MotherState::kAligning && p.mode == DockingMode::kCoordinated &&
             p.relink_s > 0.0 && Elapsed(n.child_linking_s, p.relink_s)) {
    // The child has turned round more than once without finding the benchmark: from
    // here her station faces away from it. Turn again, as when linking.
    Enter(step, MotherState::kLinking, "child re-linking too long: turning again");
  } else if (s.state == MotherState::kAligning &&
             Elapsed(n.time_in_state_s, p.timeouts.aligning_s)) {
    Fail(step, FailureCause::kTimeout, "timeout: aligning");
  }
  if (step.transitioned && step.next.state == MotherState::kDirecting) {
    n.on_platform_s = in.child_on_platform ? in.dt_s : 0.0;
  }
}

// Directing, lifting, holding and lowering: the platform's sequence.
void StepPlatform(const MotherTaskParams& p, const MotherTaskState& s, const MotherInputs& in,
                  MotherStep& step) {
  const MotherTaskState& n = step.next;
  switch (s.state) {
    case MotherState::kDirecting:
      if (Elapsed(n.on_platform_s, p.lift_delay_s) && in.child_on_platform) {
        Enter(step, MotherState::kLifting, "child on the platform: lifting");
      } else if (Elapsed(n.time_in_state_s, p.timeouts.directing_s)) {
        Fail(step, FailureCause::kTimeout, "timeout: directing");
      }
      break;
    case MotherState::kLifting:
      if (in.platform_raised) {
        Enter(step, MotherState::kHolding, "platform raised");
      } else if (Elapsed(n.time_in_state_s, p.timeouts.lifting_s)) {
        Fail(step, FailureCause::kTimeout, "timeout: lifting");
      }
      break;
    case MotherState::kHolding:
      if (in.undock_request) Enter(step, MotherState::kLowering, "undock requested");
      break;
    case MotherState::kLowering:
      if (in.platform_lowered) {
        Enter(step, MotherState::kIdle, "platform lowered");
      } else if (Elapsed(n.time_in_state_s, p.timeouts.lowering_s)) {
        Fail(step, FailureCause::kTimeout, "timeout: lowering");
      }
      break;
    default: break;
  }
}

// What the state asks of her base and her platform: the linking turn, the alignment turn
// by fresh features, raising or lowering.
MotherCommand CommandFor(const MotherTaskParams& p, const MotherTaskState& n) {
  MotherCommand c;
  const bool fresh = n.have_message && n.message_age_s <= p.feature_timeout_s;
  switch (n.state) {
    case MotherState::kLinking:
      c.omega_radps = p.mode == DockingMode::kCoordinated ? p.link_omega_radps : 0.0;
      break;
    case MotherState::kAligning:
      c.omega_radps = p.mode == DockingMode::kCoordinated && fresh ? n.align_omega_radps : 0.0;
      break;
    case MotherState::kLifting: c.platform = PlatformCommand::kRaise; break;
    case MotherState::kLowering: c.platform = PlatformCommand::kLower; break;
    default: break;
  }
  return c;
}

}  // namespace

MotherStep StepMother(const MotherTaskParams& p, const MotherTaskState& s,
                      const MotherInputs& raw) {
  // A non-finite step time is no time: it would stay in every timer (a NaN never times out).
  MotherInputs in = raw;
  if (!std::isfinite(in.dt_s)) in.dt_s = 0.0;
  MotherStep step;
  step.next = s;
  MotherTaskState& n = step.next;
  n.total_time_s += in.dt_s;
  n.time_in_state_s += in.dt_s;
  n.message_age_s += in.dt_s;
  const bool accepted = AcceptMessage(p, s, in, n);
  const ChildState child = n.last_message.child_state;
  n.on_platform_s = in.child_on_platform ? n.on_platform_s + in.dt_s : 0.0;
  n.child_linking_s =
      n.have_message && child == ChildState::kLinking ? n.child_linking_s + in.dt_s : 0.0;

  const bool active = s.state == MotherState::kLinking || s.state == MotherState::kAligning ||
                      s.state == MotherState::kDirecting;
  if (active && accepted && child == ChildState::kFailed) {
    Fail(step, FailureCause::kChildFailed, "child failed");
  } else if (s.state == MotherState::kLinking || s.state == MotherState::kAligning) {
    StepLinkingOrAligning(p, s, in, accepted, step);
  } else {
    StepPlatform(p, s, in, step);
  }
  step.command = CommandFor(p, n);
  return step;
}

}  // namespace mdock::control
