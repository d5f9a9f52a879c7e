// mdock request: ask the mother to retrieve, deploy, dock or undock children through her
// ROS 2 actions (transport::RunRequest), and follow the goal to its result.
#include <cstdlib>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/transport/request.hpp"
#include "run_options.hpp"

namespace mdock::app {

namespace {

// "all", or ids "1,2" / "1 2": false with a message naming the bad one.
bool ParseIds(const std::vector<std::string>& words, transport::RequestOptions* o,
              std::string* error) {
  for (const std::string& word : words) {
    std::size_t start = 0;
    while (start <= word.size()) {
      const std::size_t comma = word.find(',', start);
      const std::string item =
          word.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      start = comma == std::string::npos ? word.size() + 1 : comma + 1;
      if (item.empty()) continue;
      if (item == "all") {
        o->all = true;
        continue;
      }
      char* end = nullptr;
      const long id = std::strtol(item.c_str(), &end, 10);
      if (*end || id < 0 || id > 8) {
        *error = "child id '" + item + "': an integer in 0..8 or all";
        return false;
      }
      o->child_ids.push_back(static_cast<std::uint32_t>(id));
    }
  }
  return true;
}

}  // namespace

void AddRequestCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "request",
      "Ask the mother to retrieve, deploy, dock or undock children (ROS 2 actions over DDS)");
  struct Options {
    std::string kind;
    std::vector<std::string> ids;
    std::vector<std::string> to;
    transport::RequestOptions request;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("action", o->kind, "retrieve, deploy, dock or undock")
      ->required()
      ->check(CLI::IsMember({"retrieve", "deploy", "dock", "undock"}));
  cmd->add_option(
      "ids", o->ids,
      "Child ids (1..8, e.g. 1,2 or 1 2) or all; dock/undock: one id (0: a child alone)");
  cmd->add_option("--policy", o->request.policy, "retrieve: fifo, nearest or priority")
      ->check(CLI::IsMember({"fifo", "nearest", "priority"}));
  cmd->add_option("--to", o->to,
                  "deploy: X,Y,YAW, where each child parks (m, m, deg in the mother's frame), one "
                  "per child id in order")
      ->take_all();
  cmd->add_option("--namespace", o->request.ns, "The mother's --namespace");
  cmd->add_flag("--json", o->request.json, "Print the result as one JSON object");
  cmd->add_option("--timeout", o->request.timeout_s,
                  "Cancel the goal after this many seconds (0: wait for its end)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--wait", o->request.server_wait_s,
                  "Seconds to wait for the mother's action server")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->callback([o, &exit_code] {
    transport::InstallStopSignals();
    transport::RequestOptions r = o->request;
    r.kind = o->kind == "retrieve" ? transport::MissionKind::kRetrieve
             : o->kind == "deploy" ? transport::MissionKind::kDeploy
             : o->kind == "dock"   ? transport::MissionKind::kDock
                                   : transport::MissionKind::kUndock;
    std::string error;
    if (!ParseIds(o->ids, &r, &error)) {
      std::fprintf(stderr, "mdock request: %s\n", error.c_str());
      exit_code = 2;
      return;
    }
    const bool single =
        r.kind == transport::MissionKind::kDock || r.kind == transport::MissionKind::kUndock;
    if (single && (r.all || r.child_ids.size() != 1)) {
      std::fprintf(stderr, "mdock request: %s takes exactly one child id\n", o->kind.c_str());
      exit_code = 2;
      return;
    }
    if (!single && !r.all && r.child_ids.empty()) {
      std::fprintf(stderr, "mdock request: %s: give child ids or all\n", o->kind.c_str());
      exit_code = 2;
      return;
    }
    if (!o->to.empty() && r.kind != transport::MissionKind::kDeploy) {
      std::fprintf(stderr, "mdock request: --to is a deploy's only\n");
      exit_code = 2;
      return;
    }
    for (const std::string& text : o->to) {
      sim::Pose2 pose;
      if (!ParsePose(text, pose, error, "--to")) {
        std::fprintf(stderr, "mdock request: %s\n", error.c_str());
        exit_code = 2;
        return;
      }
      r.targets.push_back({true, pose.x_m, pose.y_m, pose.yaw_rad});
    }
    if (!r.targets.empty() && (r.all || r.targets.size() != r.child_ids.size())) {
      std::fprintf(stderr, "mdock request: --to: %zu poses for %s (one per child id, in order)\n",
                   r.targets.size(),
                   r.all ? "all" : (std::to_string(r.child_ids.size()) + " child ids").c_str());
      exit_code = 2;
      return;
    }
    exit_code = transport::RunRequest(r);
  });
}

}  // namespace mdock::app
