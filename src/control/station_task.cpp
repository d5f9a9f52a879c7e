#include "mdock/control/station_task.hpp"

#include <algorithm>
#include <cmath>

#include "mdock/control/child_control_law.hpp"
#include "mdock/geometry/pose_from_features.hpp"
#include "mdock/util/angles.hpp"

#include "mdock/util/range_check.hpp"
#include "thresholds.hpp"

namespace mdock::control {

const char* ToString(StationState s) {
  switch (s) {
    case StationState::kIdle: return "idle";
    case StationState::kFetching: return "fetching";
    case StationState::kLowering: return "lowering";
    case StationState::kReleasing: return "releasing";
    case StationState::kTurning: return "turning";
    case StationState::kQueueing: return "queueing";
    case StationState::kServing: return "serving";
    case StationState::kStowing: return "stowing";
    case StationState::kReturning: return "returning";
    case StationState::kDone: return "done";
  }
  return "unknown";
}

const char* ToString(GrantPolicy p) {
  switch (p) {
    case GrantPolicy::kFifo: return "fifo";
    case GrantPolicy::kNearest: return "nearest";
    case GrantPolicy::kPriority: return "priority";
  }
  return "unknown";
}

bool GrantPolicyFromString(const std::string& name, GrantPolicy* p) {
  for (GrantPolicy g : {GrantPolicy::kFifo, GrantPolicy::kNearest, GrantPolicy::kPriority}) {
    if (name == ToString(g)) {
      *p = g;
      return true;
    }
  }
  return false;
}

const char* ToString(ChildJob j) {
  switch (j) {
    case ChildJob::kNone: return "none";
    case ChildJob::kToRetrieve: return "to_retrieve";
    case ChildJob::kStowed: return "stowed";
    case ChildJob::kToDeploy: return "to_deploy";
    case ChildJob::kDeployed: return "deployed";
    case ChildJob::kFailed: return "failed";
  }
  return "unknown";
}

std::vector<std::string> StationParams::Validate() const {
  std::vector<std::string> e;
  using util::Bound;
  using util::CheckRange;
  for (const std::string& problem : mother.Validate()) e.push_back("mother." + problem);
  CheckRange(e, "capsules", capsules, 1, kMaxCapsules);
  CheckRange(e, "max_retries", max_retries, 0, 100);
  CheckRange(e, "serve_s", serve_s, 0.0, 1e5, Bound::kOpen);
  CheckRange(e, "lost_s", lost_s, 0.0, 1e5, Bound::kOpen);
  CheckRange(e, "grant_heard_s", grant_heard_s, 0.0, 1e5, Bound::kOpen);
  CheckRange(e, "fetch_s", fetch_s, 0.0, 1e5, Bound::kOpen);
  CheckRange(e, "release_s", release_s, 0.0, 1e5, Bound::kOpen);
  CheckRange(e, "turn_rad", turn_rad, 0.0, 10.0);
  CheckRange(e, "turn_omega_radps", turn_omega_radps, 0.0, 10.0, Bound::kOpen);
  CheckRange(e, "turn_s", turn_s, 0.0, 1e5, Bound::kOpen);
  CheckRange(e, "turn_to_gain_per_s", turn_to_gain_per_s, 0.0, 100.0);
  CheckRange(e, "turn_to_max_radps", turn_to_max_radps, 0.0, 10.0);
  CheckRange(e, "turn_to_give_up_s", turn_to_give_up_s, 0.0, 1e5);
  CheckRange(e, "mother_centre_behind_ih_m", mother_centre_behind_ih_m, 0.0, 10.0);
  CheckRange(e, "corridor_half_width_m", corridor_half_width_m, 0.0, 10.0);
  CheckRange(e, "corridor_fresh_s", corridor_fresh_s, 0.0, 1e5);
  return e;
}

bool ChildAsksToDock(ChildState s) {
  return s == ChildState::kApproaching || s == ChildState::kMatching || s == ChildState::kWaiting ||
         s == ChildState::kBackingOff || s == ChildState::kRepositioning;
}

StationTaskState StartMission(const StationParams& p, const StationMission& mission,
                              const std::array<int, kMaxTeamChildren>& stowed,
                              std::vector<std::string>* problems) {
  StationTaskState s;
  s.policy = mission.policy;
  std::vector<std::string> e;
  const std::uint32_t valid_ids = (1u << kMaxTeamChildren) - 1u;
  if ((mission.retrieve_mask | mission.deploy_mask) & ~valid_ids) {
    e.push_back("mission: child ids must be in 1.." + std::to_string(kMaxTeamChildren));
  }
  int free_capsules = p.capsules;
  for (int i = 0; i < kMaxTeamChildren; ++i) {
    const int k = stowed[i];
    if (k >= p.capsules) {
      e.push_back("child " + std::to_string(i + 1) + ": capsule " + std::to_string(k + 1) +
                  " does not exist (the mother has " + std::to_string(p.capsules) + ")");
      continue;
    }
    if (k < 0) continue;
    if (s.capsule_child[k] != 0) {
      e.push_back("capsule " + std::to_string(k + 1) + ": holds child " +
                  std::to_string(s.capsule_child[k]) + " already, not also child " +
                  std::to_string(i + 1));
      continue;
    }
    s.capsule_child[k] = static_cast<std::uint32_t>(i + 1);
    s.children[i].capsule = k;
    s.children[i].job = ChildJob::kStowed;
    --free_capsules;
  }
  int to_retrieve = 0;
  for (int i = 0; i < kMaxTeamChildren; ++i) {
    const std::uint32_t bit = 1u << i;
    const bool retrieve = mission.retrieve_mask & bit, deploy = mission.deploy_mask & bit;
    const std::string name = "child " + std::to_string(i + 1);
    ChildRecord& c = s.children[i];
    if (retrieve && deploy) {
      e.push_back(name + ": cannot be both deployed and retrieved in one mission");
    } else if (deploy && c.capsule < 0) {
      e.push_back(name + ": deploy refused, no capsule holds it (capsule empty)");
    } else if (retrieve && c.capsule >= 0) {
      e.push_back(name + ": retrieve refused, it is stowed in capsule " +
                  std::to_string(c.capsule + 1) + " already");
    } else if (deploy) {
      c.job = ChildJob::kToDeploy;
      c.park = mission.park[i];
    } else if (retrieve) {
      c.job = ChildJob::kToRetrieve;
      ++to_retrieve;
    }
  }
  // Deploys free their capsules before any retrieve.
  for (const ChildRecord& c : s.children) {
    if (c.job == ChildJob::kToDeploy) ++free_capsules;
  }
  if (to_retrieve > free_capsules) {
    e.push_back("mission: " + std::to_string(to_retrieve) + " children to retrieve but " +
                std::to_string(free_capsules) + " capsules free (capsules full)");
  }
  if (problems) *problems = e;
  return s;
}

namespace {

using detail::Elapsed;

bool Grantable(const StationParams& p, const StationTaskState& s, int i) {
  const ChildRecord& c = s.children[i];
  return c.job == ChildJob::kToRetrieve && c.requested_at_s >= 0.0 &&
         s.time_s - c.last_heard_s <= p.grant_heard_s;
}

// a before b in the queue: earlier request, then lower id.
bool QueuedBefore(const ChildRecord& a, int ia, const ChildRecord& b, int ib) {
  if (a.requested_at_s != b.requested_at_s) return a.requested_at_s < b.requested_at_s;
  return ia < ib;
}

}  // namespace

std::uint32_t ChooseNextChild(const StationParams& p, const StationTaskState& s) {
  int best = -1;
  for (int i = 0; i < kMaxTeamChildren; ++i) {
    if (!Grantable(p, s, i)) continue;
    if (best < 0) {
      best = i;
      continue;
    }
    const ChildRecord& c = s.children[i];
    const ChildRecord& b = s.children[best];
    bool better = QueuedBefore(c, i, b, best);
    if (s.policy == GrantPolicy::kNearest) {
      const double su_c = c.last.features.found ? c.last.features.su_px : 0.0;
      const double su_b = b.last.features.found ? b.last.features.su_px : 0.0;
      if (su_c != su_b) better = su_c > su_b;
    } else if (s.policy == GrantPolicy::kPriority && c.last.priority != b.last.priority) {
      better = c.last.priority > b.last.priority;
    }
    if (better) best = i;
  }
  return best < 0 ? 0u : static_cast<std::uint32_t>(best + 1);
}

namespace {

void Enter(StationStep& step, StationState to, const char* cause) {
  StationTaskState& n = step.next;
  step.transitioned = true;
  step.transition = StationTransition{n.state, to, n.current, cause};
  n.state = to;
  n.time_in_state_s = 0.0;
}

void Finish(StationTaskState& n, int i, ChildJob job, FailureCause failure) {
  ChildRecord& c = n.children[i];
  c.job = job;
  c.failure = failure;
  c.finished_s = n.time_s;
  c.requested_at_s = -1.0;
}

// Where a child that sees the benchmark stands: the turn that points her entry axis at it
// is its angle off the axis seen from E (eqs. 1-6 inverted from its features).
void RememberBearing(const StationParams& p, const StationInputs& in, ChildRecord& c) {
  const Features& f = c.last.features;
  // Without a heading of her own there is no bearing to remember.
  if (!FeaturesUsable(f) || !std::isfinite(in.yaw_rad)) return;
  const geometry::PoseEstimate pose =
      geometry::EstimatePose(p.camera, p.mount, f.uh_px, f.vh_px, f.kh);
  if (!pose.valid) return;
  c.bearing_known = true;
  c.entry_yaw_rad = util::WrapToPi(in.yaw_rad + OffAxisAngleRad(pose));
  // The mother's centre lies mother_centre_behind_ih_m behind E along V_E, in {R}.
  const double d = p.mother_centre_behind_ih_m;
  c.centre_distance_m = std::hypot(pose.xe_m + d * std::cos(pose.alpha_rad),
                                   pose.ye_m + d * std::sin(pose.alpha_rad));
  c.bearing_seen_s = c.last_heard_s;
}

// A child asking to dock that stands in the served child's way: nearer to her, within the
// corridor's half width of the line from her centre to the served child. 0 none.
std::uint32_t ChildInCorridor(const StationParams& p, const StationTaskState& n) {
  const ChildRecord& served = n.children[n.current - 1];
  if (!served.bearing_known) return 0;
  std::uint32_t blocking = 0;
  double nearest_m = served.centre_distance_m - 0.1;
  for (int j = 0; j < kMaxTeamChildren; ++j) {
    const ChildRecord& c = n.children[j];
    if (static_cast<std::uint32_t>(j + 1) == n.current || c.job != ChildJob::kToRetrieve ||
        c.requested_at_s < 0.0 || !c.bearing_known || c.centre_distance_m >= nearest_m) {
      continue;
    }
    // A waiting child that has lost the benchmark stands still: its last estimate holds.
    if (c.last.child_state != ChildState::kWaiting &&
        n.time_s - c.bearing_seen_s > p.corridor_fresh_s) {
      continue;
    }
    const double off_rad = util::WrapToPi(c.entry_yaw_rad - served.entry_yaw_rad);
    if (std::fabs(off_rad) < util::kPi / 2.0 &&
        std::fabs(c.centre_distance_m * std::sin(off_rad)) < p.corridor_half_width_m) {
      blocking = static_cast<std::uint32_t>(j + 1);
      nearest_m = c.centre_distance_m;
    }
  }
  return blocking;
}

// The children's messages: the latest of each, its request's place in the queue, its
// waiting time, a reported failure, and silence.
void HearChildren(const StationParams& p, const StationInputs& in, StationTaskState& n) {
  for (int i = 0; i < kMaxTeamChildren; ++i) {
    ChildRecord& c = n.children[i];
    const StationLink& link = in.links[i];
    if (link.arrived && (!c.heard || SeqNewer(link.message.seq, c.last_seq))) {
      c.heard = true;
      c.last_seq = link.message.seq;
      c.last = link.message;
      c.last_heard_s = n.time_s;
      RememberBearing(p, in, c);
    }
    if (c.job != ChildJob::kToRetrieve) continue;
    const bool served = n.state == StationState::kServing && n.current == std::uint32_t(i + 1);
    if (c.heard && c.last.child_state == ChildState::kFailed && !served) {
      Finish(n, i, ChildJob::kFailed, FailureCause::kChildFailed);
      continue;
    }
    const bool asks = c.heard && ChildAsksToDock(c.last.child_state);
    if (asks && c.requested_at_s < 0.0) c.requested_at_s = n.time_s;
    if (c.requested_at_s >= 0.0 && !served) c.wait_s += in.dt_s;
    // Silent after it spoke: lost (one that never spoke may not have started yet).
    if (c.heard && !served && Elapsed(n.time_s - c.last_heard_s, p.lost_s)) {
      Finish(n, i, ChildJob::kFailed, FailureCause::kLost);
    }
  }
}

int FirstEmptyCapsule(const StationParams& p, const StationTaskState& n) {
  for (int k = 0; k < p.capsules; ++k) {
    if (n.capsule_child[k] == 0) return k;
  }
  return -1;
}

// A target in M0 in her frame now, she having turned turned_rad since M0.
ParkTarget ParkTargetNow(const ParkTarget& t_M0, double turned_rad) {
  if (!t_M0.given) return t_M0;
  const double c = std::cos(turned_rad), s = std::sin(turned_rad);
  return {true, c * t_M0.x_m + s * t_M0.y_m, -s * t_M0.x_m + c * t_M0.y_m,
          util::WrapToPi(t_M0.yaw_rad - turned_rad)};
}

// Idle: the next job. Deploys first (they free capsules), then the retrieves.
void StepIdle(StationStep& step) {
  StationTaskState& n = step.next;
  for (int i = 0; i < kMaxTeamChildren; ++i) {
    if (n.children[i].job == ChildJob::kToDeploy) {
      n.current = static_cast<std::uint32_t>(i + 1);
      n.target_capsule = n.children[i].capsule;
      Enter(step, StationState::kFetching, "deploy: fetching the child from its capsule");
      return;
    }
  }
  for (const ChildRecord& c : n.children) {
    if (c.job == ChildJob::kToRetrieve) {
      n.current = 0;
      Enter(step, StationState::kQueueing, "retrieve: waiting for a request");
      return;
    }
  }
  n.current = 0;
  Enter(step, StationState::kDone, "mission complete");
}

// The serve did not end in the capsule: the child goes back in the queue, or fails after
// max_retries. The platform comes down first.
void EndServe(const StationParams& p, StationStep& step, FailureCause failure, const char* cause) {
  StationTaskState& n = step.next;
  const int i = static_cast<int>(n.current) - 1;
  ChildRecord& c = n.children[i];
  if (failure == FailureCause::kChildFailed || c.serves > p.max_retries) {
    Finish(n, i, ChildJob::kFailed, failure);
  } else {
    c.requested_at_s = -1.0;  // to the back of the queue when it asks again
  }
  Enter(step, StationState::kReturning, cause);
}

void StepServing(const StationParams& p, const StationInputs& in, StationStep& step) {
  StationTaskState& n = step.next;
  const int i = static_cast<int>(n.current) - 1;
  const StationLink& link = in.links[i];
  MotherInputs m;
  m.new_message = link.arrived;
  m.message = link.message;
  m.message_age_s = link.age_s;
  m.dt_s = in.dt_s;
  m.child_on_platform = in.child_on_platform;
  m.platform_raised = in.platform_raised;
  m.platform_lowered = in.platform_lowered;
  const MotherStep ms = StepMother(p.mother, n.mother, m);
  n.mother = ms.next;
  step.mother_transitioned = ms.transitioned;
  step.mother_transition = ms.transition;
  step.command.omega_radps = ms.command.omega_radps;
  // Still unseen by the child she granted: turn straight back to where it was seen, rather
  // than sweeping slowly round as linking does; at it, wait a while before sweeping.
  const ChildRecord& r = n.children[i];
  if (n.mother.state == MotherState::kLinking && r.bearing_known && !n.bearing_given_up &&
      p.mother.mode == DockingMode::kCoordinated) {
    const double error_rad = util::WrapToPi(r.entry_yaw_rad - in.yaw_rad);
    const double omega =
        std::clamp(p.turn_to_gain_per_s * error_rad, -p.turn_to_max_radps, p.turn_to_max_radps);
    n.at_bearing_s = std::fabs(error_rad) < 0.05 ? n.at_bearing_s + in.dt_s : 0.0;
    if (Elapsed(n.at_bearing_s, p.turn_to_give_up_s)) n.bearing_given_up = true;
    // No heading this step (a NaN yaw): hold still rather than turn by a NaN.
    step.command.omega_radps = std::isnan(error_rad) || std::fabs(error_rad) < 0.02 ? 0.0 : omega;
  }
  step.command.platform = ms.command.platform;
  step.command.platform_capsule = n.target_capsule;
  const bool outside =
      n.mother.state == MotherState::kLinking || n.mother.state == MotherState::kAligning;
  const std::uint32_t blocking = outside ? ChildInCorridor(p, n) : 0;
  if (blocking != 0) {
    // Not a retry of the served child: it keeps its place in the queue.
    --n.children[i].serves;
    ++n.children[blocking - 1].serves;
    step.command.omega_radps = 0.0;
    Enter(step, StationState::kServing, "pre-empted: another child stands in the entry corridor");
    n.current = blocking;
    n.mother = MotherTaskState{};
    n.at_bearing_s = 0.0;
    n.bearing_given_up = false;
    step.transition.child_id = blocking;
  } else if (n.mother.state == MotherState::kHolding) {
    Enter(step, StationState::kStowing, "child docked, platform at its capsule: stowing");
  } else if (n.mother.state == MotherState::kFailed) {
    const bool child_failed = n.mother.failure == FailureCause::kChildFailed;
    EndServe(p, step, child_failed ? FailureCause::kChildFailed : FailureCause::kTimeout,
             child_failed ? "served child failed" : "serve failed: the mother's machine timed out");
  } else if (Elapsed(n.time_in_state_s, p.serve_s)) {
    EndServe(p, step, FailureCause::kTimeout, "serve timed out: next child");
  }
}

// Deploy's platform work and the release.
void StepDeploy(const StationParams& p, const StationInputs& in, StationStep& step) {
  StationTaskState& n = step.next;
  const int i = static_cast<int>(n.current) - 1;
  StationCommand& c = step.command;
  switch (n.state) {
    case StationState::kFetching:
      c.platform = PlatformCommand::kRaise;
      c.platform_capsule = n.target_capsule;
      if (in.platform_raised) {
        c.transfer = CapsuleTransfer::kCapsuleToPlatform;
        c.transfer_capsule = n.target_capsule;
        n.capsule_child[n.target_capsule] = 0;
        n.children[i].capsule = -1;
        Enter(step, StationState::kLowering, "deploy: child on the platform, lowering");
      } else if (Elapsed(n.time_in_state_s, p.fetch_s)) {
        Finish(n, i, ChildJob::kFailed, FailureCause::kTimeout);
        Enter(step, StationState::kReturning, "deploy: timeout fetching");
      }
      break;
    case StationState::kLowering:
      c.platform = PlatformCommand::kLower;
      if (in.platform_lowered) {
        Enter(step, StationState::kReleasing, "deploy: platform lowered, releasing the child");
      } else if (Elapsed(n.time_in_state_s, p.fetch_s)) {
        Finish(n, i, ChildJob::kFailed, FailureCause::kTimeout);
        Enter(step, StationState::kReturning, "deploy: timeout lowering");
      }
      break;
    case StationState::kReleasing: {
      c.release_child_id = n.current;
      const ChildRecord& r = n.children[i];
      c.release_park = ParkTargetNow(r.park, in.yaw_rad - n.start_yaw_rad);
      const bool heard_now = in.links[i].arrived;
      if (heard_now && r.last.child_state == ChildState::kUndocked) {
        Finish(n, i, ChildJob::kDeployed, FailureCause::kNone);
        n.turned_rad = 0.0;
        Enter(step, StationState::kTurning, "deploy: child backed out, turning the entry away");
      } else if (heard_now && r.last.child_state == ChildState::kFailed) {
        Finish(n, i, ChildJob::kFailed, FailureCause::kChildFailed);
        Enter(step, StationState::kIdle, "deploy: child failed backing out");
      } else if (Elapsed(n.time_in_state_s, p.release_s) &&
                 r.last.child_state != ChildState::kParking) {  // off, on its way: its timeout
        Finish(n, i, ChildJob::kFailed, FailureCause::kTimeout);
        Enter(step, StationState::kIdle, "deploy: timeout releasing");
      }
      break;
    }
    default: break;
  }
}

}  // namespace

StationStep StepStation(const StationParams& p, const StationTaskState& s,
                        const StationInputs& in) {
  StationStep step;
  step.next = s;
  StationTaskState& n = step.next;
  n.time_s += in.dt_s;
  n.time_in_state_s += in.dt_s;
  if (!n.start_yaw_known) {
    n.start_yaw_known = true;
    n.start_yaw_rad = in.yaw_rad;
  }
  HearChildren(p, in, n);
  StationCommand& c = step.command;
  switch (s.state) {
    case StationState::kIdle: StepIdle(step); break;
    case StationState::kFetching:
    case StationState::kLowering:
    case StationState::kReleasing: StepDeploy(p, in, step); break;
    case StationState::kTurning:
      // The next released child backs out where this one is not.
      c.omega_radps = p.turn_omega_radps;
      n.turned_rad += std::fabs(in.dt_s * p.turn_omega_radps);
      if (n.turned_rad >= p.turn_rad || Elapsed(n.time_in_state_s, p.turn_s)) {
        c.omega_radps = 0.0;
        Enter(step, StationState::kIdle, "turned the entry away");
      }
      break;
    case StationState::kQueueing: {
      // As her linking state: turn slowly so that the children find the benchmark.
      const std::uint32_t next = ChooseNextChild(p, n);
      bool left = false;
      for (const ChildRecord& r : n.children) left = left || r.job == ChildJob::kToRetrieve;
      if (!left) {
        Enter(step, StationState::kIdle, "no child left to retrieve");
      } else if (next != 0) {
        n.current = next;
        n.target_capsule = FirstEmptyCapsule(p, n);
        n.mother = MotherTaskState{};
        n.at_bearing_s = 0.0;
        n.bearing_given_up = false;
        ++n.children[next - 1].serves;
        Enter(step, StationState::kServing, "granted by the policy");
      } else if (p.mother.mode == DockingMode::kCoordinated) {
        c.omega_radps = p.mother.link_omega_radps;
      }
      break;
    }
    case StationState::kServing: StepServing(p, in, step); break;
    case StationState::kStowing: {
      const int i = static_cast<int>(n.current) - 1;
      c.transfer = CapsuleTransfer::kPlatformToCapsule;
      c.transfer_capsule = n.target_capsule;
      n.capsule_child[n.target_capsule] = n.current;
      n.children[i].capsule = n.target_capsule;
      Finish(n, i, ChildJob::kStowed, FailureCause::kNone);
      Enter(step, StationState::kReturning, "child stowed: platform down");
      break;
    }
    case StationState::kReturning:
      c.platform = PlatformCommand::kLower;
      if (in.platform_lowered) {
        Enter(step, StationState::kIdle, "platform lowered");
        n.current = 0;
      } else if (Elapsed(n.time_in_state_s, p.fetch_s)) {
        Enter(step, StationState::kDone, "timeout: the platform does not come down");
      }
      break;
    case StationState::kDone: break;
  }
  if (n.state == StationState::kServing) c.served_child_id = n.current;
  if (n.state == StationState::kDone) c = StationCommand{};
  return step;
}

std::string StationStateName(const StationTaskState& station) {
  std::string state = ToString(station.state);
  if (station.state == StationState::kServing) {
    state += " " + std::to_string(station.current) + ": " + ToString(station.mother.state);
  }
  return state;
}

}  // namespace mdock::control
