#include "mdock/transport/goal_state.hpp"

#include <cstdio>

namespace mdock::transport {

const char* ToString(GoalStatus s) {
  switch (s) {
    case GoalStatus::kUnknown: return "unknown";
    case GoalStatus::kAccepted: return "accepted";
    case GoalStatus::kExecuting: return "executing";
    case GoalStatus::kCanceling: return "canceling";
    case GoalStatus::kSucceeded: return "succeeded";
    case GoalStatus::kCanceled: return "canceled";
    case GoalStatus::kAborted: return "aborted";
  }
  return "unknown";
}

bool IsTerminal(GoalStatus s) {
  return s == GoalStatus::kSucceeded || s == GoalStatus::kCanceled || s == GoalStatus::kAborted;
}

bool IsActive(GoalStatus s) {
  return s == GoalStatus::kAccepted || s == GoalStatus::kExecuting || s == GoalStatus::kCanceling;
}

const char* ToString(GoalEvent e) {
  switch (e) {
    case GoalEvent::kExecute: return "execute";
    case GoalEvent::kCancelRequest: return "cancel_goal";
    case GoalEvent::kSucceed: return "succeed";
    case GoalEvent::kAbort: return "abort";
    case GoalEvent::kCanceled: return "canceled";
  }
  return "?";
}

std::optional<GoalStatus> NextGoalStatus(GoalStatus s, GoalEvent e) {
  switch (s) {
    case GoalStatus::kAccepted:
      if (e == GoalEvent::kExecute) return GoalStatus::kExecuting;
      if (e == GoalEvent::kCancelRequest) return GoalStatus::kCanceling;
      return std::nullopt;
    case GoalStatus::kExecuting:
      if (e == GoalEvent::kCancelRequest) return GoalStatus::kCanceling;
      if (e == GoalEvent::kSucceed) return GoalStatus::kSucceeded;
      if (e == GoalEvent::kAbort) return GoalStatus::kAborted;
      return std::nullopt;
    case GoalStatus::kCanceling:
      if (e == GoalEvent::kCanceled) return GoalStatus::kCanceled;
      if (e == GoalEvent::kSucceed) return GoalStatus::kSucceeded;
      if (e == GoalEvent::kAbort) return GoalStatus::kAborted;
      return std::nullopt;
    default: return std::nullopt;  // terminal or unknown: nothing moves it
  }
}

std::string ToString(const GoalId& id) {
  std::string out;
  char hex[3];
  for (std::uint8_t b : id) {
    std::snprintf(hex, sizeof hex, "%02x", b);
    out += hex;
  }
  return out;
}

std::int64_t StampNs(std::int32_t sec, std::uint32_t nanosec) {
  return static_cast<std::int64_t>(sec) * 1000000000LL + static_cast<std::int64_t>(nanosec);
}

bool CancelRequestCovers(const GoalId& request_id, std::int64_t request_stamp_ns,
                         const GoalId& goal_id, std::int64_t goal_stamp_ns) {
  const GoalId zero{};
  const bool by_id = request_id != zero;
  const bool by_stamp = request_stamp_ns != 0;
  if (!by_id && !by_stamp) return true;
  if (by_id && request_id == goal_id) return true;
  return by_stamp && goal_stamp_ns <= request_stamp_ns;
}

}  // namespace mdock::transport
