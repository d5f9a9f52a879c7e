// What a mission's action goal reports: the numbered error codes (in the spirit of Nav2's
// docking server: 0 none, 9xx), the feedback (per child its job, task state, queue
// position, capsule, retries, the features' age) and the result (per child success, code,
// time, the mother's estimate of its final offset). Built from the mother's own records
// (her station task, the children's features), never from the simulator's truth. Pure.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/child_task.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/control/station_task.hpp"

namespace mdock::transport {

// The README's table "Action error codes".
enum class MissionError : std::uint16_t {
  kNone = 0,
  kUnknownChild = 901,  // not 1..8, or no such child on the network
  kNotFound = 902,      // it never found the benchmark
  kLost = 903,          // it lost the benchmark for good
  kTimeout = 904,       // a serve, fetch, release or the child's own task timed out
  kCollision = 905,     // a contact (the child's ring or bumper stopped it)
  kMisaligned = 906,    // it reached the platform off the entry axis
  kCapsuleFull = 907,   // more to retrieve than empty capsules
  kCapsuleEmpty = 908,  // to deploy a child that is in no capsule
  kPreempted = 909,     // another mission took over, or the mother stopped
  kLinkLost = 910,      // the child fell silent
  kCanceled = 911,      // the goal was canceled
  kBusy = 912,          // another goal runs (the new goal is rejected)
  kInvalidGoal = 913,   // a bad policy, a repeated id, no ids, target poses, ...
  kNoPlatform = 914,    // no platform reading heard: her capsules are unknown
  kUnknown = 999,
};
// "none", "unknown_child", "not_found", ... (snake case of the names above).
const char* ToString(MissionError e);
// The code of a child's failure, as the mother records it (her station's cause, or the
// child's own when it reported failed).
MissionError ErrorForFailure(control::FailureCause station_cause,
                             control::FailureCause child_cause);

struct ChildProgress {
  std::uint32_t child_id = 0;
  std::string job;         // control::ChildJob's name
  std::string task_state;  // from its latest features; "" not heard
  int queue_position = -1;
  int capsule = -1;
  double elapsed_s = 0.0;
  int retries = 0;
  double features_age_s = -1.0;
};

struct MissionFeedback {
  std::string station_state;
  double elapsed_s = 0.0;
  std::uint32_t mission_id = 0;
  std::vector<ChildProgress> children;
};

struct ChildOutcome {
  std::uint32_t child_id = 0;
  bool success = false;
  MissionError code = MissionError::kNone;
  std::string error_msg;
  std::string job;
  int capsule = -1;
  double time_s = -1.0;
  int retries = 0;
  double final_dxe_m = 0.0;  // NaN unknown
  double final_dalpha_rad = 0.0;
};

struct MissionResult {
  MissionError code = MissionError::kNone;
  std::string message;
  std::vector<ChildOutcome> children;
  double time_s = 0.0;
  std::uint32_t mission_id = 0;
};

// What the mother knows of each child (index id - 1) beside her station's records: its
// latest features and when they arrived, and her estimate of its pose at its latest entry
// into directed (eqs. 1-6 inverted).
struct ChildObservations {
  struct One {
    bool heard = false;
    control::FeatureMessage last;
    double age_s = -1.0;
    bool directed_estimate = false;
    double dxe_m = 0.0;
    double dalpha_rad = 0.0;
  };
  std::array<One, control::kMaxTeamChildren> child{};
};

// The children of a mission (bit i - 1 of mask: id i).
std::vector<std::uint32_t> MissionChildren(const control::StationMission& mission);

// The queue: 0 for the served child, 1.. for those asking in the order she grants by fifo
// (their requests' times), -1 for the rest.
std::array<int, control::kMaxTeamChildren> QueuePositions(const control::StationTaskState& st);

MissionFeedback FeedbackFromStation(const control::StationTaskState& st,
                                    const control::StationMission& mission,
                                    const ChildObservations& seen, const std::string& state_name,
                                    std::uint32_t mission_id);

// The result when her station is done, or (ended != kNone) when the goal ends early
// (canceled, preempted): the children not yet done end with that code.
MissionResult ResultFromStation(const control::StationTaskState& st,
                                const control::StationMission& mission,
                                const ChildObservations& seen, std::uint32_t mission_id,
                                MissionError ended = MissionError::kNone);

// A child alone (Dock of child 0): her single-child machine's docking, index 0 of seen.
// Success is her holding the child on the raised platform.
MissionResult ResultFromDocking(const control::MotherTaskState& mother,
                                const ChildObservations& seen, std::uint32_t mission_id,
                                MissionError ended = MissionError::kNone);
MissionFeedback FeedbackFromDocking(const control::MotherTaskState& mother,
                                    const ChildObservations& seen, std::uint32_t mission_id);

// A result for a goal refused before it began: no children ran; code and message say why.
MissionResult RefusedResult(MissionError code, const std::string& message);

}  // namespace mdock::transport
