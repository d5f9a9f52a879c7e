// An action goal's life as ROS 2 defines it (design article "Actions"; rcl_action's
// goal_state_machine.c): the states and the events that move a goal between them, and
// which goals a CancelGoal request covers. Pure: the action server (action_server.hpp)
// keeps its goals with these.
//
//   accepted --execute--> executing --succeed/abort--> succeeded / aborted
//   accepted, executing --cancel request--> canceling --canceled/succeed/abort-->
//   canceled / succeeded / aborted
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace mdock::transport {

// action_msgs/msg/GoalStatus's numbers.
enum class GoalStatus : std::int8_t {
  kUnknown = 0,
  kAccepted = 1,
  kExecuting = 2,
  kCanceling = 3,
  kSucceeded = 4,
  kCanceled = 5,
  kAborted = 6,
};
// "unknown", "accepted", "executing", "canceling", "succeeded", "canceled", "aborted".
const char* ToString(GoalStatus s);
bool IsTerminal(GoalStatus s);
bool IsActive(GoalStatus s);  // accepted, executing or canceling

enum class GoalEvent { kExecute, kCancelRequest, kSucceed, kAbort, kCanceled };
const char* ToString(GoalEvent e);

// The state after event e in state s, or nothing when e is not allowed there.
std::optional<GoalStatus> NextGoalStatus(GoalStatus s, GoalEvent e);

using GoalId = std::array<std::uint8_t, 16>;  // unique_identifier_msgs/UUID
std::string ToString(const GoalId& id);       // 32 hex digits, as rclpy prints a goal id

// builtin_interfaces/Time as nanoseconds since the epoch.
std::int64_t StampNs(std::int32_t sec, std::uint32_t nanosec);

// action_msgs/srv/CancelGoal: whether a request for (request_id, request_stamp_ns) covers
// the goal (goal_id, accepted at goal_stamp_ns). Zero id and zero stamp: every goal; zero
// id, a stamp: the goals accepted at or before it; an id and zero stamp: that goal; both:
// that goal and those at or before the stamp.
bool CancelRequestCovers(const GoalId& request_id, std::int64_t request_stamp_ns,
                         const GoalId& goal_id, std::int64_t goal_stamp_ns);

// CancelGoal's return codes.
enum class CancelReturn : std::int8_t {
  kNone = 0,
  kRejected = 1,
  kUnknownGoalId = 2,
  kGoalTerminated = 3,
};

}  // namespace mdock::transport
