// mdock topics: the DDS topics of the three processes and the mother's actions, as they go
// on the wire (for ROS 2 users wiring their own nodes to mdock's).
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mdock/transport/action_types.hpp"
#include "mdock/transport/topics.hpp"

namespace mdock::app {

namespace {

const char* QosName(transport::QosProfile qos) {
  switch (qos) {
    case transport::QosProfile::kReliable10: return "reliable, keep last 10, volatile";
    case transport::QosProfile::kBestEffort5: return "best effort, keep last 5, volatile";
    case transport::QosProfile::kActionStatus: return "reliable, keep last 1, transient local";
  }
  return "?";
}

struct TopicsOptions {
  std::string ns;
  bool json = false;
  int child_id = 0;
};

void PrintRow(const std::string& wire, const char* type, transport::QosProfile qos,
              const char* from, const char* to) {
  std::printf("%-34s %-40s %-34s %-7s %s\n", wire.c_str(), type, QosName(qos), from, to);
}

void PrintTopics(const TopicsOptions& o) {
  int count = 0;
  const transport::TopicInfo* const* all = transport::AllTopics(&count);
  const auto child_id = static_cast<std::uint32_t>(o.child_id);
  for (int i = 0; i < count; ++i) {
    const transport::TopicInfo& t = *all[i];
    const std::string ros = transport::TopicName(t, o.ns, child_id);
    const std::string wire = transport::RosTopicName(ros);
    if (o.json) {
      const nlohmann::json j = {
          {"topic", wire},         {"ros_name", "/" + ros}, {"type", t.type->m_typename},
          {"qos", QosName(t.qos)}, {"from", t.from},        {"to", t.to}};
      std::printf("%s\n", j.dump().c_str());
    } else {
      PrintRow(wire, t.type->m_typename, t.qos, t.from, t.to);
    }
  }
}

// Per action its three services' request and reply topics, its feedback and its status
// (rmw_cyclonedds's names).
void PrintActionEndpoints(const TopicsOptions& o) {
  int count = 0;
  const transport::ActionEndpointInfo* all = transport::AllActions(&count);
  for (int i = 0; i < count; ++i) {
    const transport::ActionEndpointInfo& a = all[i];
    const std::string action = "/" + transport::NamespacedName(a.action, o.ns);
    for (const transport::ActionEndpoint& e : transport::ActionEndpoints(a, o.ns)) {
      if (o.json) {
        const nlohmann::json j = {{"topic", e.topic},
                                  {"action", action},
                                  {"action_type", a.type},
                                  {"type", e.type->m_typename},
                                  {"qos", QosName(e.qos)},
                                  {"from", e.from},
                                  {"to", e.to}};
        std::printf("%s\n", j.dump().c_str());
      } else {
        PrintRow(e.topic, e.type->m_typename, e.qos, e.from, e.to);
      }
    }
  }
}

}  // namespace

void AddTopicsCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "topics",
      "List the DDS topics of mdock world/child/mother and the mother's actions (wire names, "
      "types, QoS)");
  auto o = std::make_shared<TopicsOptions>();
  cmd->add_option("--namespace", o->ns, "The processes' --namespace");
  cmd->add_flag("--json", o->json, "One JSON object per topic (JSON Lines)");
  cmd->add_option("--child-id", o->child_id,
                  "The names of a team's child with this id (child_<id>/...)")
      ->check(CLI::Range(1, 8));
  cmd->callback([o, &exit_code] {
    if (!o->json)
      std::printf("%-34s %-40s %-34s %-7s %s\n", "topic (on the wire)", "type", "QoS (XCDR1)",
                  "from", "to");
    PrintTopics(*o);
    PrintActionEndpoints(*o);
    exit_code = 0;
  });
}

}  // namespace mdock::app
