#include "mdock/transport/action_types.hpp"

#include "mdock/transport/action_client.hpp"
#include "mdock/transport/topics.hpp"

namespace mdock::transport {

ActionTopicNames ActionTopics(const std::string& ros_action) {
  std::string base = ros_action;
  while (!base.empty() && base.front() == '/') base.erase(base.begin());
  base = "/" + base + "/_action/";
  ActionTopicNames n;
  n.send_goal_request = "rq" + base + "send_goalRequest";
  n.send_goal_reply = "rr" + base + "send_goalReply";
  n.cancel_request = "rq" + base + "cancel_goalRequest";
  n.cancel_reply = "rr" + base + "cancel_goalReply";
  n.get_result_request = "rq" + base + "get_resultRequest";
  n.get_result_reply = "rr" + base + "get_resultReply";
  n.feedback = "rt" + base + "feedback";
  n.status = "rt" + base + "status";
  return n;
}

namespace {

template <class A>
ActionEndpointInfo InfoOf() {
  return {A::kRosName,
          A::kType,
          DdsType<typename A::SendGoalRequest>::descriptor(),
          DdsType<typename A::SendGoalResponse>::descriptor(),
          DdsType<typename A::GetResultRequest>::descriptor(),
          DdsType<typename A::GetResultResponse>::descriptor(),
          DdsType<typename A::FeedbackMessage>::descriptor()};
}

}  // namespace

const ActionEndpointInfo* AllActions(int* count) {
  static const ActionEndpointInfo all[] = {InfoOf<RetrieveAction>(), InfoOf<DeployAction>(),
                                           InfoOf<DockAction>(), InfoOf<UndockAction>()};
  *count = static_cast<int>(sizeof all / sizeof all[0]);
  return all;
}

std::vector<ActionEndpoint> ActionEndpoints(const ActionEndpointInfo& a, const std::string& ns) {
  const ActionTopicNames n = ActionTopics(NamespacedName(a.action, ns));
  const auto* cancel_request = DdsType<wire::CancelRequest>::descriptor();
  const auto* cancel_response = DdsType<wire::CancelResponse>::descriptor();
  const auto* status = DdsType<wire::GoalStatusArray>::descriptor();
  const QosProfile services = QosProfile::kReliable10;
  return {{n.send_goal_request, a.send_goal_request, services, "client", "mother"},
          {n.send_goal_reply, a.send_goal_response, services, "mother", "client"},
          {n.cancel_request, cancel_request, services, "client", "mother"},
          {n.cancel_reply, cancel_response, services, "mother", "client"},
          {n.get_result_request, a.get_result_request, services, "client", "mother"},
          {n.get_result_reply, a.get_result_response, services, "mother", "client"},
          {n.feedback, a.feedback, QosProfile::kReliable10, "mother", "client"},
          {n.status, status, QosProfile::kActionStatus, "mother", "client"}};
}

}  // namespace mdock::transport

#include <random>

namespace mdock::transport::detail {

GoalId GoalIdFromWire(const std::uint8_t (&uuid)[16]) {
  GoalId id;
  for (int i = 0; i < 16; ++i) id[i] = uuid[i];
  return id;
}

void GoalIdToWire(const GoalId& id, std::uint8_t (&uuid)[16]) {
  for (int i = 0; i < 16; ++i) uuid[i] = id[i];
}

// A version 4 UUID from the system's entropy (a goal id is not a simulation draw: it need
// not replay).
GoalId RandomGoalId() {
  std::random_device rd;
  GoalId id;
  for (int i = 0; i < 16; i += 4) {
    const std::uint32_t r = rd();
    for (int k = 0; k < 4; ++k) id[i + k] = static_cast<std::uint8_t>(r >> (8 * k));
  }
  id[6] = static_cast<std::uint8_t>((id[6] & 0x0f) | 0x40);
  id[8] = static_cast<std::uint8_t>((id[8] & 0x3f) | 0x80);
  return id;
}

}  // namespace mdock::transport::detail
