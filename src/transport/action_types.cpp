#include "mdock/transport/action_types.hpp"

#include "mdock/transport/action_client.hpp"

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

const ActionEndpointInfo* AllActions(int* count) {
  static const ActionEndpointInfo all[] = {
      {RetrieveAction::kRosName, RetrieveAction::kType},
      {DeployAction::kRosName, DeployAction::kType},
      {DockAction::kRosName, DockAction::kType},
      {UndockAction::kRosName, UndockAction::kType},
  };
  *count = static_cast<int>(sizeof all / sizeof all[0]);
  return all;
}

}  // namespace mdock::transport

#include <chrono>
#include <cstdio>
#include <random>
#include <thread>

namespace mdock::transport::detail {

void WaitForReader(const WriterBase& writer, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (writer.MatchedReaders() == 0 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

double WallNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

double SteadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void SleepFor(double seconds) {
  if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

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
