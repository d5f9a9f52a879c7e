// mdock topics: the DDS topics of the three processes, as they go on the wire (for ROS 2
// users wiring their own nodes to mdock's).
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mdock/transport/topics.hpp"

namespace mdock::app {

namespace {

const char* QosName(transport::QosProfile qos) {
  return qos == transport::QosProfile::kReliable10 ? "reliable, keep last 10, volatile"
                                                   : "best effort, keep last 5, volatile";
}

}  // namespace

void AddTopicsCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "topics", "List the DDS topics of mdock world/child/mother (wire names, types, QoS)");
  struct Options {
    std::string ns;
    bool json = false;
    int child_id = 0;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--namespace", o->ns, "The processes' --namespace");
  cmd->add_flag("--json", o->json, "One JSON object per topic (JSON Lines)");
  cmd->add_option("--child-id", o->child_id,
                  "The names of a team's child with this id (child_<id>/...)")
      ->check(CLI::Range(1, 8));
  cmd->callback([o, &exit_code] {
    int count = 0;
    const transport::TopicInfo* const* all = transport::AllTopics(&count);
    if (!o->json)
      std::printf("%-34s %-40s %-34s %-7s %s\n", "topic (on the wire)", "type", "QoS (XCDR1)",
                  "from", "to");
    for (int i = 0; i < count; ++i) {
      const transport::TopicInfo& t = *all[i];
      const std::string wire = transport::RosTopicName(
          transport::TopicName(t, o->ns, static_cast<std::uint32_t>(o->child_id)));
      if (o->json) {
        const nlohmann::json j = {
            {"topic", wire},
            {"ros_name",
             "/" + transport::TopicName(t, o->ns, static_cast<std::uint32_t>(o->child_id))},
            {"type", t.type->m_typename},
            {"qos", QosName(t.qos)},
            {"from", t.from},
            {"to", t.to}};
        std::printf("%s\n", j.dump().c_str());
      } else {
        std::printf("%-34s %-40s %-34s %-7s %s\n", wire.c_str(), t.type->m_typename, QosName(t.qos),
                    t.from, t.to);
      }
    }
    exit_code = 0;
  });
}

}  // namespace mdock::app
