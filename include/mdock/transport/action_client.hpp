// A ROS 2 action client on rmw_cyclonedds's wire for one of mdock's actions, as `mdock
// request` and `mdock world` use it: it sends a goal, asks for its result, cancels it and
// takes its feedback and status. Its requests carry its request writer's instance handle
// and a sequence number from 1 in the 16-byte header (rmw_cyclonedds's rmw_send_request);
// it keeps only the replies with its own handle. Its endpoints carry "clientid=<id>;".
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "mdock/transport/action_server.hpp"
#include "mdock/transport/action_types.hpp"
#include "mdock/transport/action_wire.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/goal_state.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/util/clocks.hpp"

namespace mdock::transport {

namespace detail {
GoalId RandomGoalId();
}  // namespace detail

template <class A>
class ActionClient {
 public:
  using Goal = typename A::Goal;

  ActionClient(const Participant& p, const std::string& ros_action)
      : names_(ActionTopics(ros_action)),
        user_data_("clientid=" + p.NextServiceClientId() + ";"),
        goal_out_(p, names_.send_goal_request, QosProfile::kReliable10, user_data_, true),
        goal_in_(p, names_.send_goal_reply, QosProfile::kReliable10, user_data_, true),
        cancel_out_(p, names_.cancel_request, QosProfile::kReliable10, user_data_, true),
        cancel_in_(p, names_.cancel_reply, QosProfile::kReliable10, user_data_, true),
        result_out_(p, names_.get_result_request, QosProfile::kReliable10, user_data_, true),
        result_in_(p, names_.get_result_reply, QosProfile::kReliable10, user_data_, true),
        feedback_in_(p, names_.feedback, QosProfile::kReliable10, "", true),
        status_in_(p, names_.status, QosProfile::kActionStatus, "", true) {}

  // Every service has its request reader and reply writer, and the feedback and status
  // topics a writer (rcl_action_server_is_available's test).
  bool ServerAvailable() const {
    return goal_out_.MatchedReaders() > 0 && goal_in_.MatchedWriters() > 0 &&
           cancel_out_.MatchedReaders() > 0 && cancel_in_.MatchedWriters() > 0 &&
           result_out_.MatchedReaders() > 0 && result_in_.MatchedWriters() > 0 &&
           feedback_in_.MatchedWriters() > 0 && status_in_.MatchedWriters() > 0;
  }

  bool WaitForServer(double timeout_s) const {
    const double until = util::SteadySeconds() + timeout_s;
    while (!ServerAvailable()) {
      if (util::SteadySeconds() > until) return false;
      SleepSeconds(0.02);
    }
    return true;
  }

  // Sends the goal and waits for the answer: accepted or not, nothing on timeout.
  std::optional<bool> SendGoal(const GoalId& id, const Goal& goal, double timeout_s) {
    typename A::SendGoalRequest req{};
    const std::int64_t seq = Header(&req);
    detail::GoalIdToWire(id, req.goal_id.uuid);
    req.goal = goal;
    goal_out_.Write(req);
    const double until = util::SteadySeconds() + timeout_s;
    while (util::SteadySeconds() < until) {
      goal_in_.Wait(DDS_MSECS(20));
      while (goal_in_.Take(goal_reply_.get())) {
        if (Mine(*goal_reply_, seq)) return goal_reply_->accepted;
      }
    }
    return std::nullopt;
  }

  // Asks for the goal's result; it is answered when the goal ends (TakeResult).
  void RequestResult(const GoalId& id) {
    typename A::GetResultRequest req{};
    result_seq_ = Header(&req);
    detail::GoalIdToWire(id, req.goal_id.uuid);
    result_out_.Write(req);
  }

  bool TakeResult(GoalStatus* status, MissionResult* result) {
    while (result_in_.Take(result_reply_.get())) {
      if (!Mine(*result_reply_, result_seq_)) continue;
      *status = static_cast<GoalStatus>(result_reply_->status);
      *result = MissionResultFromWire(result_reply_->result);
      return true;
    }
    return false;
  }

  // Asks to cancel the goal and waits for the answer (nothing on timeout).
  std::optional<CancelReturn> Cancel(const GoalId& id, double timeout_s) {
    wire::CancelRequest req{};
    const std::int64_t seq = Header(&req);
    detail::GoalIdToWire(id, req.goal_info.goal_id.uuid);
    cancel_out_.Write(req);
    const double until = util::SteadySeconds() + timeout_s;
    while (util::SteadySeconds() < until) {
      cancel_in_.Wait(DDS_MSECS(20));
      while (cancel_in_.Take(cancel_reply_.get())) {
        if (Mine(*cancel_reply_, seq)) return static_cast<CancelReturn>(cancel_reply_->return_code);
      }
    }
    return std::nullopt;
  }

  // The next feedback message for the goal (others' are skipped).
  bool TakeFeedback(const GoalId& id, MissionFeedback* feedback) {
    while (feedback_in_.Take(feedback_msg_.get())) {
      if (detail::GoalIdFromWire(feedback_msg_->goal_id.uuid) != id) continue;
      *feedback = MissionFeedbackFromWire(feedback_msg_->feedback);
      return true;
    }
    return false;
  }

  // The goal's status from the newest status array that lists it.
  bool TakeStatus(const GoalId& id, GoalStatus* status) {
    bool got = false;
    while (status_in_.Take(status_msg_.get())) {
      const auto& list = status_msg_->status_list;
      for (std::uint32_t k = 0; k < list._length; ++k) {
        if (detail::GoalIdFromWire(list._buffer[k].goal_info.goal_id.uuid) != id) continue;
        *status = static_cast<GoalStatus>(list._buffer[k].status);
        got = true;
      }
    }
    return got;
  }

 private:
  template <class Request>
  std::int64_t Header(Request* req) {
    req->rmw_client_guid = goal_out_.InstanceHandle();
    req->rmw_sequence = ++next_seq_;
    return req->rmw_sequence;
  }
  template <class Reply>
  bool Mine(const Reply& reply, std::int64_t seq) const {
    return reply.rmw_client_guid == goal_out_.InstanceHandle() && reply.rmw_sequence == seq;
  }

  ActionTopicNames names_;
  std::string user_data_;
  Writer<typename A::SendGoalRequest> goal_out_;
  Reader<typename A::SendGoalResponse> goal_in_;
  Writer<wire::CancelRequest> cancel_out_;
  Reader<wire::CancelResponse> cancel_in_;
  Writer<typename A::GetResultRequest> result_out_;
  Reader<typename A::GetResultResponse> result_in_;
  Reader<typename A::FeedbackMessage> feedback_in_;
  Reader<wire::GoalStatusArray> status_in_;
  Sample<typename A::SendGoalResponse> goal_reply_;
  Sample<wire::CancelResponse> cancel_reply_;
  Sample<typename A::GetResultResponse> result_reply_;
  Sample<typename A::FeedbackMessage> feedback_msg_;
  Sample<wire::GoalStatusArray> status_msg_;
  std::int64_t next_seq_ = 0;
  std::int64_t result_seq_ = -1;
};

}  // namespace mdock::transport
