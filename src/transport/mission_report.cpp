#include "mdock/transport/mission_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mdock::transport {

const char* ToString(MissionError e) {
  switch (e) {
    case MissionError::kNone: return "none";
    case MissionError::kUnknownChild: return "unknown_child";
    case MissionError::kNotFound: return "not_found";
    case MissionError::kLost: return "lost";
    case MissionError::kTimeout: return "timeout";
    case MissionError::kCollision: return "collision";
    case MissionError::kMisaligned: return "misaligned";
    case MissionError::kCapsuleFull: return "capsule_full";
    case MissionError::kCapsuleEmpty: return "capsule_empty";
    case MissionError::kPreempted: return "preempted";
    case MissionError::kLinkLost: return "link_lost";
    case MissionError::kCanceled: return "canceled";
    case MissionError::kBusy: return "busy";
    case MissionError::kInvalidGoal: return "invalid_goal";
    case MissionError::kNoPlatform: return "no_platform";
    case MissionError::kUnknown: return "unknown";
  }
  return "unknown";
}

namespace {

MissionError ErrorForChildCause(control::FailureCause c) {
  switch (c) {
    case control::FailureCause::kNotFound: return MissionError::kNotFound;
    case control::FailureCause::kLost: return MissionError::kLost;
    case control::FailureCause::kTimeout: return MissionError::kTimeout;
    case control::FailureCause::kCollision: return MissionError::kCollision;
    case control::FailureCause::kMisaligned: return MissionError::kMisaligned;
    default: return MissionError::kUnknown;
  }
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

void FillEstimate(const ChildObservations::One& o, ChildOutcome* out) {
  out->final_dxe_m = o.directed_estimate ? o.dxe_m : kNaN;
  out->final_dalpha_rad = o.directed_estimate ? o.dalpha_rad : kNaN;
}

}  // namespace

MissionError ErrorForFailure(control::FailureCause station_cause,
                             control::FailureCause child_cause) {
  switch (station_cause) {
    case control::FailureCause::kNone: return MissionError::kNone;
    // Her station marks a child silent for lost_s as lost: the link, not the benchmark.
    case control::FailureCause::kLost: return MissionError::kLinkLost;
    case control::FailureCause::kChildFailed: return ErrorForChildCause(child_cause);
    default: return ErrorForChildCause(station_cause);
  }
}

std::vector<std::uint32_t> MissionChildren(const control::StationMission& mission) {
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < control::kMaxTeamChildren; ++i) {
    if ((mission.retrieve_mask | mission.deploy_mask) & (1u << i))
      ids.push_back(static_cast<std::uint32_t>(i + 1));
  }
  return ids;
}

std::array<int, control::kMaxTeamChildren> QueuePositions(const control::StationTaskState& st) {
  std::array<int, control::kMaxTeamChildren> pos;
  pos.fill(-1);
  std::vector<int> asking;
  for (int i = 0; i < control::kMaxTeamChildren; ++i) {
    if (st.current == static_cast<std::uint32_t>(i + 1) &&
        st.state == control::StationState::kServing) {
      pos[i] = 0;
    } else if (st.children[i].requested_at_s >= 0.0) {
      asking.push_back(i);
    }
  }
  std::stable_sort(asking.begin(), asking.end(), [&st](int a, int b) {
    return st.children[a].requested_at_s < st.children[b].requested_at_s;
  });
  for (std::size_t k = 0; k < asking.size(); ++k) pos[asking[k]] = static_cast<int>(k + 1);
  return pos;
}

MissionFeedback FeedbackFromStation(const control::StationTaskState& st,
                                    const control::StationMission& mission,
                                    const ChildObservations& seen, const std::string& state_name,
                                    std::uint32_t mission_id) {
  MissionFeedback f;
  f.station_state = state_name;
  f.elapsed_s = st.time_s;
  f.mission_id = mission_id;
  const auto queue = QueuePositions(st);
  for (std::uint32_t id : MissionChildren(mission)) {
    const control::ChildRecord& r = st.children[id - 1];
    const ChildObservations::One& o = seen.child[id - 1];
    ChildProgress p;
    p.child_id = id;
    p.job = control::ToString(r.job);
    p.task_state = o.heard ? control::ToString(o.last.child_state) : "";
    p.queue_position = queue[id - 1];
    p.capsule = r.capsule;
    p.elapsed_s = st.time_s;
    p.retries = std::max(0, r.serves - 1);
    p.features_age_s = o.heard ? o.age_s : -1.0;
    f.children.push_back(p);
  }
  return f;
}

MissionResult ResultFromStation(const control::StationTaskState& st,
                                const control::StationMission& mission,
                                const ChildObservations& seen, std::uint32_t mission_id,
                                MissionError ended) {
  MissionResult res;
  res.time_s = st.time_s;
  res.mission_id = mission_id;
  MissionError first_failure = MissionError::kNone;
  for (std::uint32_t id : MissionChildren(mission)) {
    const control::ChildRecord& r = st.children[id - 1];
    const ChildObservations::One& o = seen.child[id - 1];
    ChildOutcome c;
    c.child_id = id;
    const bool retrieve = (mission.retrieve_mask >> (id - 1)) & 1u;
    c.success =
        retrieve ? r.job == control::ChildJob::kStowed : r.job == control::ChildJob::kDeployed;
    c.job = control::ToString(r.job);
    c.capsule = r.capsule;
    c.time_s = r.finished_s;
    c.retries = std::max(0, r.serves - 1);
    FillEstimate(o, &c);
    if (!c.success) {
      if (r.job == control::ChildJob::kFailed) {
        c.code = ErrorForFailure(r.failure, o.last.failure);
        c.error_msg = std::string("failed: ") + control::ToString(r.failure) +
                      (r.failure == control::FailureCause::kChildFailed
                           ? std::string(" (") + control::ToString(o.last.failure) + ")"
                           : std::string());
      } else {
        c.code = ended != MissionError::kNone ? ended : MissionError::kUnknown;
        c.error_msg = std::string("not done (") + ToString(c.code) + ")";
      }
      if (first_failure == MissionError::kNone) first_failure = c.code;
    }
    res.children.push_back(c);
  }
  res.code = ended != MissionError::kNone ? ended : first_failure;
  res.message = res.code == MissionError::kNone ? "" : ToString(res.code);
  return res;
}

MissionResult ResultFromDocking(const control::MotherTaskState& mother,
                                const ChildObservations& seen, std::uint32_t mission_id,
                                MissionError ended) {
  MissionResult res;
  res.time_s = mother.total_time_s;
  res.mission_id = mission_id;
  const ChildObservations::One& o = seen.child[0];
  ChildOutcome c;
  c.child_id = 0;
  c.success = ended == MissionError::kNone && mother.state == control::MotherState::kHolding;
  c.job = control::ToString(mother.state);
  const bool ended_here = c.success || mother.state == control::MotherState::kFailed;
  c.time_s = ended_here ? mother.total_time_s : -1.0;
  FillEstimate(o, &c);
  if (!c.success) {
    c.code = ended != MissionError::kNone ? ended : ErrorForFailure(mother.failure, o.last.failure);
    c.error_msg = std::string("docking ended in ") + control::ToString(mother.state) + " (" +
                  ToString(c.code) + ")";
  }
  res.code = c.code;
  res.message = c.code == MissionError::kNone ? "" : ToString(c.code);
  res.children.push_back(c);
  return res;
}

MissionFeedback FeedbackFromDocking(const control::MotherTaskState& mother,
                                    const ChildObservations& seen, std::uint32_t mission_id) {
  MissionFeedback f;
  f.station_state = control::ToString(mother.state);
  f.elapsed_s = mother.total_time_s;
  f.mission_id = mission_id;
  const ChildObservations::One& o = seen.child[0];
  ChildProgress p;
  p.child_id = 0;
  p.job = "to_dock";
  p.task_state = o.heard ? control::ToString(o.last.child_state) : "";
  p.queue_position = 0;
  p.elapsed_s = mother.total_time_s;
  p.features_age_s = o.heard ? o.age_s : -1.0;
  f.children.push_back(p);
  return f;
}

MissionResult RefusedResult(MissionError code, const std::string& message) {
  MissionResult res;
  res.code = code;
  res.message = message;
  return res;
}

}  // namespace mdock::transport
