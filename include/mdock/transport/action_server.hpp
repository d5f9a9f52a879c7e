// A ROS 2 action server on rmw_cyclonedds's wire, for one of mdock's actions
// (action_types.hpp): the three services <action>/_action/send_goal, cancel_goal and
// get_result (request and reply topics, each sample led by the 16-byte request header
// echoed back), the feedback topic and the status topic (reliable, transient local), and
// the goals' states as goal_state.hpp defines them. Its service endpoints carry
// "serviceid=<id>;" as USER_DATA, by which a stock client (rmw_service_server_is_available)
// sees the server as available.
//
// The caller owns the decisions: Poll hands it each new goal (accept or reject) and each
// cancel request (accept: the goal goes to canceling, and the caller ends it later), and
// it calls Execute, PublishFeedback and Finish. A result is kept for result_timeout_s
// after the goal ends (get_result before the end is answered at the end). Not
// thread-safe: one loop calls it all.
//
// A reply is written once the client's own reply reader is matched, not merely some
// reader: DDS announces a client's readers apart from its writers, so its request can
// arrive before its reply reader is known here, and a reply written then reaches only the
// other clients. rmw_cyclonedds waits up to 100 ms for that reader inside the call; here the
// reply waits (up to reply_wait_s) and a later Poll writes it, so the caller's loop is never
// held up.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mdock/transport/action_types.hpp"
#include "mdock/transport/action_wire.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/goal_state.hpp"
#include "mdock/transport/mission_report.hpp"
#include "mdock/util/clocks.hpp"

namespace mdock::transport {

namespace detail {
GoalId GoalIdFromWire(const std::uint8_t (&uuid)[16]);
void GoalIdToWire(const GoalId& id, std::uint8_t (&uuid)[16]);
}  // namespace detail

template <class A>
class ActionServer {
 public:
  using Goal = typename A::Goal;
  // Returns true to accept the goal (it is then accepted; the caller executes or aborts it).
  using GoalHandler = std::function<bool(const GoalId&, const Goal&)>;
  // Returns true to accept the cancel of an active goal (it goes to canceling).
  using CancelHandler = std::function<bool(const GoalId&)>;

  // reply_wait_s: how long a reply waits for its client's reply reader before it is dropped
  // (a client that never shows its reader, or is gone).
  ActionServer(const Participant& p, const std::string& ros_action, double result_timeout_s = 900.0,
               double reply_wait_s = 10.0)
      : names_(ActionTopics(ros_action)),
        id_(p.NextServiceClientId()),
        user_data_("serviceid=" + id_ + ";"),
        goal_in_(p, names_.send_goal_request, QosProfile::kReliable10, user_data_, true),
        goal_out_(p, names_.send_goal_reply, QosProfile::kReliable10, user_data_, true),
        cancel_in_(p, names_.cancel_request, QosProfile::kReliable10, user_data_, true),
        cancel_out_(p, names_.cancel_reply, QosProfile::kReliable10, user_data_, true),
        result_in_(p, names_.get_result_request, QosProfile::kReliable10, user_data_, true),
        result_out_(p, names_.get_result_reply, QosProfile::kReliable10, user_data_, true),
        feedback_out_(p, names_.feedback, QosProfile::kReliable10, "", true),
        status_out_(p, names_.status, QosProfile::kActionStatus, "", true),
        result_timeout_s_(result_timeout_s),
        reply_wait_s_(reply_wait_s) {}
  // Its waiting replies point at its writers: it stays where it was made.
  ActionServer(const ActionServer&) = delete;
  ActionServer& operator=(const ActionServer&) = delete;

  // Takes every request that arrived: new goals (on_goal decides), cancels (on_cancel
  // decides for each active goal covered), result requests. Ends expired results.
  void Poll(const GoalHandler& on_goal, const CancelHandler& on_cancel) {
    WritePendingReplies();
    EndpointOwner client;
    while (goal_in_.TakeFrom(goal_msg_.get(), &client)) HandleGoal(*goal_msg_, client, on_goal);
    while (cancel_in_.TakeFrom(cancel_msg_.get(), &client))
      HandleCancel(*cancel_msg_, client, on_cancel);
    while (result_in_.TakeFrom(result_msg_.get(), &client))
      HandleResultRequest(*result_msg_, client);
    Expire();
  }

  // Replies waiting for their client's reply reader.
  std::size_t PendingReplies() const { return pending_.size(); }

  bool Execute(const GoalId& id) { return Move(id, GoalEvent::kExecute); }

  // event: kSucceed, kAbort or kCanceled. Answers the result requests waiting for it.
  bool Finish(const GoalId& id, GoalEvent event, const MissionResult& result) {
    auto it = goals_.find(id);
    if (it == goals_.end()) return false;
    if (!Move(id, event)) return false;
    GoalRecord& g = it->second;
    g.result = result;
    g.finished_wall_s = util::WallSeconds();
    for (const ResultRequest& req : g.waiting) Reply(req, g);
    g.waiting.clear();
    return true;
  }

  void PublishFeedback(const GoalId& id, const MissionFeedback& feedback) {
    typename A::FeedbackMessage m{};
    detail::GoalIdToWire(id, m.goal_id.uuid);
    FillWireFeedback(feedback, feedback_store_, &m.feedback);
    feedback_out_.Write(m);
  }

 private:
  struct ResultRequest {
    std::uint64_t client_guid;
    std::int64_t sequence;
    EndpointOwner client;
  };
  struct GoalRecord {
    GoalStatus status = GoalStatus::kAccepted;
    std::int32_t stamp_sec = 0;
    std::uint32_t stamp_nanosec = 0;
    MissionResult result;
    double finished_wall_s = 0.0;
    std::vector<ResultRequest> waiting;  // get_result requests
  };
  struct PendingReply {
    const detail::WriterBase* writer;
    EndpointOwner client;
    double until_s;
    std::function<void(ActionServer&)> write;
  };

  // Writes now if the client's reply reader is matched and nothing is waiting before it,
  // or if the client cannot be told apart (its writer is gone, or it gives no clientid:
  // rmw_cyclonedds then writes at once too); else keeps the reply for Poll.
  void Answer(const detail::WriterBase& writer, const EndpointOwner& client,
              std::function<void(ActionServer&)> write) {
    const bool queued_before = std::any_of(pending_.begin(), pending_.end(), [&](const auto& r) {
      return r.writer == &writer && r.client == client;
    });
    if (!queued_before &&
        (!client.known() || client.client_id.empty() || writer.MatchesReaderOf(client))) {
      write(*this);
      return;
    }
    pending_.push_back({&writer, client, util::SteadySeconds() + reply_wait_s_, std::move(write)});
  }

  // In order: a reply behind one still waiting for the same reader waits too.
  void WritePendingReplies() {
    const double now = util::SteadySeconds();
    std::vector<std::pair<const detail::WriterBase*, EndpointOwner>> waiting;
    for (auto it = pending_.begin(); it != pending_.end();) {
      const bool behind = std::any_of(waiting.begin(), waiting.end(), [&](const auto& w) {
        return w.first == it->writer && w.second == it->client;
      });
      if (!behind && it->writer->MatchesReaderOf(it->client)) {
        it->write(*this);
        it = pending_.erase(it);
      } else if (now > it->until_s) {
        it = pending_.erase(it);
      } else {
        if (!behind) waiting.emplace_back(it->writer, it->client);
        ++it;
      }
    }
  }

  void HandleGoal(const typename A::SendGoalRequest& req, const EndpointOwner& client,
                  const GoalHandler& on_goal) {
    const GoalId id = detail::GoalIdFromWire(req.goal_id.uuid);
    typename A::SendGoalResponse reply{};
    reply.rmw_client_guid = req.rmw_client_guid;
    reply.rmw_sequence = req.rmw_sequence;
    const double now = util::WallSeconds();
    const auto sec = static_cast<std::int32_t>(now);
    const auto nanosec = static_cast<std::uint32_t>((now - sec) * 1e9);
    // A goal id already known is refused (rcl_action does the same).
    reply.accepted = goals_.count(id) == 0 && on_goal(id, req.goal);
    if (reply.accepted) {
      GoalRecord g;
      g.stamp_sec = sec;
      g.stamp_nanosec = nanosec;
      goals_[id] = g;
      reply.stamp.sec = sec;
      reply.stamp.nanosec = nanosec;
    }
    if (reply.accepted) PublishStatus();
    Answer(goal_out_, client, [reply](ActionServer& s) { s.goal_out_.Write(reply); });
  }

  void HandleCancel(const wire::CancelRequest& req, const EndpointOwner& client,
                    const CancelHandler& on_cancel) {
    const GoalId id = detail::GoalIdFromWire(req.goal_info.goal_id.uuid);
    const std::int64_t stamp_ns = StampNs(req.goal_info.stamp.sec, req.goal_info.stamp.nanosec);
    std::vector<wire::GoalInfo> canceling;
    bool any_covered = false, any_terminal = false;
    for (auto& [goal_id, g] : goals_) {
      if (!CancelRequestCovers(id, stamp_ns, goal_id, StampNs(g.stamp_sec, g.stamp_nanosec)))
        continue;
      any_covered = true;
      if (IsTerminal(g.status)) {
        any_terminal = true;
        continue;
      }
      if (g.status == GoalStatus::kCanceling || on_cancel(goal_id)) {
        if (g.status != GoalStatus::kCanceling) Move(goal_id, GoalEvent::kCancelRequest);
        wire::GoalInfo info{};
        detail::GoalIdToWire(goal_id, info.goal_id.uuid);
        info.stamp.sec = g.stamp_sec;
        info.stamp.nanosec = g.stamp_nanosec;
        canceling.push_back(info);
      }
    }
    wire::CancelResponse reply{};
    reply.rmw_client_guid = req.rmw_client_guid;
    reply.rmw_sequence = req.rmw_sequence;
    const GoalId zero{};
    CancelReturn code = CancelReturn::kNone;
    if (canceling.empty()) {
      if (id != zero && !any_covered) {
        code = CancelReturn::kUnknownGoalId;
      } else if (any_terminal) {
        code = CancelReturn::kGoalTerminated;
      } else {
        code = CancelReturn::kRejected;
      }
    }
    reply.return_code = static_cast<std::int8_t>(code);
    Answer(cancel_out_, client, [reply, canceling](ActionServer& s) mutable {
      reply.goals_canceling._buffer = canceling.data();
      reply.goals_canceling._length = reply.goals_canceling._maximum =
          static_cast<std::uint32_t>(canceling.size());
      reply.goals_canceling._release = false;
      s.cancel_out_.Write(reply);
    });
  }

  void HandleResultRequest(const typename A::GetResultRequest& req, const EndpointOwner& client) {
    const GoalId id = detail::GoalIdFromWire(req.goal_id.uuid);
    const ResultRequest request{req.rmw_client_guid, req.rmw_sequence, client};
    auto it = goals_.find(id);
    if (it == goals_.end()) {
      GoalRecord unknown;
      unknown.status = GoalStatus::kUnknown;
      Reply(request, unknown);
    } else if (IsTerminal(it->second.status)) {
      Reply(request, it->second);
    } else {
      it->second.waiting.push_back(request);
    }
  }

  void Reply(const ResultRequest& req, const GoalRecord& g) {
    const auto status = static_cast<std::int8_t>(g.status);
    Answer(result_out_, req.client, [req, status, result = g.result](ActionServer& s) {
      typename A::GetResultResponse reply{};
      reply.rmw_client_guid = req.client_guid;
      reply.rmw_sequence = req.sequence;
      reply.status = status;
      FillWireResult(result, s.result_store_, &reply.result);
      s.result_out_.Write(reply);
    });
  }

  bool Move(const GoalId& id, GoalEvent event) {
    auto it = goals_.find(id);
    if (it == goals_.end()) return false;
    const std::optional<GoalStatus> next = NextGoalStatus(it->second.status, event);
    if (!next) return false;
    it->second.status = *next;
    PublishStatus();
    return true;
  }

  void PublishStatus() {
    std::vector<wire::GoalStatusMsg> list;
    for (const auto& [id, g] : goals_) {
      wire::GoalStatusMsg s{};
      detail::GoalIdToWire(id, s.goal_info.goal_id.uuid);
      s.goal_info.stamp.sec = g.stamp_sec;
      s.goal_info.stamp.nanosec = g.stamp_nanosec;
      s.status = static_cast<std::int8_t>(g.status);
      list.push_back(s);
    }
    wire::GoalStatusArray msg{};
    msg.status_list._buffer = list.data();
    msg.status_list._length = msg.status_list._maximum = static_cast<std::uint32_t>(list.size());
    msg.status_list._release = false;
    status_out_.Write(msg);
  }

  void Expire() {
    const double now = util::WallSeconds();
    bool expired = false;
    for (auto it = goals_.begin(); it != goals_.end();) {
      if (IsTerminal(it->second.status) && now - it->second.finished_wall_s > result_timeout_s_) {
        it = goals_.erase(it);
        expired = true;
      } else {
        ++it;
      }
    }
    if (expired) PublishStatus();
  }

  ActionTopicNames names_;
  std::string id_;
  std::string user_data_;
  Reader<typename A::SendGoalRequest> goal_in_;
  Writer<typename A::SendGoalResponse> goal_out_;
  Reader<wire::CancelRequest> cancel_in_;
  Writer<wire::CancelResponse> cancel_out_;
  Reader<typename A::GetResultRequest> result_in_;
  Writer<typename A::GetResultResponse> result_out_;
  Writer<typename A::FeedbackMessage> feedback_out_;
  Writer<wire::GoalStatusArray> status_out_;
  Sample<typename A::SendGoalRequest> goal_msg_;
  Sample<wire::CancelRequest> cancel_msg_;
  Sample<typename A::GetResultRequest> result_msg_;
  std::map<GoalId, GoalRecord> goals_;
  WireChildren feedback_store_, result_store_;
  double result_timeout_s_;
  double reply_wait_s_;
  std::deque<PendingReply> pending_;
};

}  // namespace mdock::transport
