// mdock topics: the DDS topics of the three processes, as they go on the wire (for ROS 2
// users wiring their own nodes to mdock's).
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mdock/transport/action_types.hpp"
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
    // The mother's actions: per action its three services' request and reply topics and its
    // feedback and status topics (rmw_cyclonedds's names).
    int actions = 0;
    const transport::ActionEndpointInfo* all_actions = transport::AllActions(&actions);
    for (int i = 0; i < actions; ++i) {
      const transport::ActionEndpointInfo& a = all_actions[i];
      const transport::TopicInfo info{a.action, nullptr, transport::QosProfile::kReliable10, "",
                                      ""};
      const std::string ros = transport::TopicName(info, o->ns);
      const transport::ActionTopicNames n = transport::ActionTopics(ros);
      const std::string base = std::string(a.type);
      const std::string pkg_type = "mdock_msgs::action::dds_::" + base.substr(base.rfind('/') + 1);
      const struct {
        const std::string* topic;
        std::string type;
        const char* qos;
        const char* from;
        const char* to;
      } rows[] = {
          {&n.send_goal_request, pkg_type + "_SendGoal_Request_",
           "reliable, keep last 10, volatile", "client", "mother"},
          {&n.send_goal_reply, pkg_type + "_SendGoal_Response_", "reliable, keep last 10, volatile",
           "mother", "client"},
          {&n.cancel_request, "action_msgs::srv::dds_::CancelGoal_Request_",
           "reliable, keep last 10, volatile", "client", "mother"},
          {&n.cancel_reply, "action_msgs::srv::dds_::CancelGoal_Response_",
           "reliable, keep last 10, volatile", "mother", "client"},
          {&n.get_result_request, pkg_type + "_GetResult_Request_",
           "reliable, keep last 10, volatile", "client", "mother"},
          {&n.get_result_reply, pkg_type + "_GetResult_Response_",
           "reliable, keep last 10, volatile", "mother", "client"},
          {&n.feedback, pkg_type + "_FeedbackMessage_", "reliable, keep last 10, volatile",
           "mother", "client"},
          {&n.status, "action_msgs::msg::dds_::GoalStatusArray_",
           "reliable, keep last 1, transient local", "mother", "client"},
      };
      for (const auto& r : rows) {
        if (o->json) {
          const nlohmann::json j = {
              {"topic", *r.topic}, {"action", "/" + ros}, {"action_type", a.type},
              {"type", r.type},    {"qos", r.qos},        {"from", r.from},
              {"to", r.to}};
          std::printf("%s\n", j.dump().c_str());
        } else {
          std::printf("%-34s %-40s %-34s %-7s %s\n", r.topic->c_str(), r.type.c_str(), r.qos,
                      r.from, r.to);
        }
      }
    }
    exit_code = 0;
  });
}

}  // namespace mdock::app
