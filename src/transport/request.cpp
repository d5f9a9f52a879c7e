#include "mdock/transport/request.hpp"

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "mdock/transport/action_client.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/transport/topics.hpp"

namespace mdock::transport {

namespace {

std::string ProgressLine(const MissionFeedback& f) {
  char head[96];
  std::snprintf(head, sizeof head, "%7.1f s  %-24s", f.elapsed_s, f.station_state.c_str());
  std::string line = head;
  for (const ChildProgress& c : f.children) {
    char part[96];
    const std::string where = c.queue_position == 0  ? "served"
                              : c.queue_position > 0 ? "queue " + std::to_string(c.queue_position)
                                                     : c.job;
    std::snprintf(part, sizeof part, " | %u %s %s", c.child_id,
                  c.task_state.empty() ? "-" : c.task_state.c_str(), where.c_str());
    line += part;
  }
  return line;
}

void PrintTable(const MissionResult& r, GoalStatus status) {
  std::printf("goal %s: %s (%u)%s%s\n", ToString(status), ToString(r.code),
              static_cast<unsigned>(r.code), r.message.empty() ? "" : ": ", r.message.c_str());
  if (r.children.empty()) return;
  std::printf("%-6s %-8s %-5s %-14s %-12s %-8s %-8s %-8s %-9s %s\n", "child", "success", "code",
              "error", "job", "capsule", "time_s", "retries", "dxe_cm", "dalpha_deg");
  for (const ChildOutcome& c : r.children) {
    char dxe[16] = "-", dalpha[16] = "-", cap[16] = "-", time[16] = "-";
    if (std::isfinite(c.final_dxe_m)) std::snprintf(dxe, sizeof dxe, "%.1f", c.final_dxe_m * 100);
    if (std::isfinite(c.final_dalpha_rad))
      std::snprintf(dalpha, sizeof dalpha, "%.1f", c.final_dalpha_rad * 180.0 / M_PI);
    if (c.capsule >= 0) std::snprintf(cap, sizeof cap, "%d", c.capsule + 1);
    if (c.time_s >= 0) std::snprintf(time, sizeof time, "%.1f", c.time_s);
    std::printf("%-6u %-8s %-5u %-14s %-12s %-8s %-8s %-8d %-9s %s\n", c.child_id,
                c.success ? "yes" : "no", static_cast<unsigned>(c.code), ToString(c.code),
                c.job.c_str(), cap, time, c.retries, dxe, dalpha);
  }
}

nlohmann::json ResultJson(const MissionResult& r, GoalStatus status, const GoalId& id,
                          const std::string& action) {
  nlohmann::json children = nlohmann::json::array();
  for (const ChildOutcome& c : r.children) {
    children.push_back(
        {{"child_id", c.child_id},
         {"success", c.success},
         {"error_code", static_cast<unsigned>(c.code)},
         {"error", ToString(c.code)},
         {"error_msg", c.error_msg},
         {"job", c.job},
         {"capsule", c.capsule},
         {"time_s", c.time_s},
         {"retries", c.retries},
         {"final_dxe_m",
          std::isfinite(c.final_dxe_m) ? nlohmann::json(c.final_dxe_m) : nlohmann::json()},
         {"final_dalpha_rad", std::isfinite(c.final_dalpha_rad) ? nlohmann::json(c.final_dalpha_rad)
                                                                : nlohmann::json()}});
  }
  return {{"action", action},           {"goal_id", ToString(id)},
          {"status", ToString(status)}, {"error_code", static_cast<unsigned>(r.code)},
          {"error", ToString(r.code)},  {"error_msg", r.message},
          {"mission_id", r.mission_id}, {"time_s", r.time_s},
          {"children", children}};
}

template <class A>
int Run(const RequestOptions& o, const typename A::Goal& goal) {
  const std::string action = "/" + NamespacedName(A::kRosName, o.ns);
  const char* log = "mdock request";
  Participant participant;
  ActionClient<A> client(participant, action);
  if (!client.WaitForServer(o.server_wait_s)) {
    std::fprintf(stderr,
                 "%s: no action server %s after %g s (start `mdock mother` on the same "
                 "ROS_DOMAIN_ID)\n",
                 log, action.c_str(), o.server_wait_s);
    return 2;
  }
  const GoalId id = detail::RandomGoalId();
  const std::optional<bool> accepted = client.SendGoal(id, goal, 5.0);
  if (!accepted) {
    std::fprintf(stderr, "%s: %s did not answer the goal within 5 s\n", log, action.c_str());
    return 2;
  }
  if (!*accepted) {
    std::fprintf(stderr, "%s: %s rejected the goal: the mother runs another goal (busy, 912)\n",
                 log, action.c_str());
    return 1;
  }
  std::fprintf(stderr, "%s: %s goal %s accepted\n", log, action.c_str(), ToString(id).c_str());
  client.RequestResult(id);
  const bool tty = isatty(fileno(stderr));
  const double start_s = SteadySeconds();
  double last_heard_s = start_s, last_line_s = -1e9;
  std::string last_line;
  GoalStatus status = GoalStatus::kAccepted;
  bool cancel_sent = false;
  MissionResult result;
  GoalStatus final_status = GoalStatus::kUnknown;
  for (;;) {
    SleepSeconds(0.02);
    const double now = SteadySeconds();
    MissionFeedback f;
    while (client.TakeFeedback(id, &f)) {
      last_heard_s = now;
      const std::string line = ProgressLine(f);
      // On a terminal one line rewritten; in a log a line per change, at most 1 per second.
      if (tty) {
        std::fprintf(stderr, "\r%-110s", line.c_str());
      } else if (line != last_line && now - last_line_s >= 1.0) {
        std::fprintf(stderr, "%s\n", line.c_str());
        last_line_s = now;
      }
      last_line = line;
    }
    GoalStatus s = status;
    if (client.TakeStatus(id, &s) && s != status) {
      status = s;
      last_heard_s = now;
    }
    if (client.TakeResult(&final_status, &result)) break;
    if (!client.ServerAvailable() || now - last_heard_s > o.lost_after_s) {
      if (tty) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "%s: server %s lost mid-goal (%s)\n", log, action.c_str(),
                   client.ServerAvailable() ? "no feedback for 1 s" : "its endpoints are gone");
      return 3;
    }
    const bool timed_out = o.timeout_s > 0 && now - start_s > o.timeout_s;
    if ((StopRequested() || timed_out) && !cancel_sent) {
      cancel_sent = true;
      if (tty) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "%s: %s: canceling the goal\n", log,
                   timed_out ? "timed out" : "interrupted");
      const std::optional<CancelReturn> answer = client.Cancel(id, 5.0);
      if (!answer) {
        std::fprintf(stderr, "%s: no answer to the cancel within 5 s\n", log);
        return 3;
      }
      std::fprintf(stderr, "%s: cancel %s\n", log,
                   *answer == CancelReturn::kNone ? "accepted" : "refused");
      last_heard_s = SteadySeconds();
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  if (o.json) {
    std::printf("%s\n", ResultJson(result, final_status, id, action).dump().c_str());
  } else {
    PrintTable(result, final_status);
  }
  bool all_ok = final_status == GoalStatus::kSucceeded && !result.children.empty();
  for (const ChildOutcome& c : result.children) all_ok = all_ok && c.success;
  return all_ok ? 0 : 1;
}

}  // namespace

int RunRequest(const RequestOptions& o) {
  UseLoopbackUnlessConfigured();
  try {
    std::vector<std::uint8_t> ids(o.child_ids.begin(), o.child_ids.end());
    switch (o.kind) {
      case MissionKind::kRetrieve: {
        RetrieveAction::Goal g{};
        PointChildIds(ids, &g);
        g.all = o.all;
        g.policy = const_cast<char*>(o.policy.c_str());
        return Run<RetrieveAction>(o, g);
      }
      case MissionKind::kDeploy: {
        DeployAction::Goal g{};
        PointChildIds(ids, &g);
        g.all = o.all;
        std::vector<wire::Pose2D> poses;
        for (const control::ParkTarget& t : o.targets) poses.push_back({t.x_m, t.y_m, t.yaw_rad});
        g.target_poses._buffer = poses.data();
        g.target_poses._length = g.target_poses._maximum = static_cast<std::uint32_t>(poses.size());
        return Run<DeployAction>(o, g);
      }
      case MissionKind::kDock: {
        DockAction::Goal g{};
        g.child_id = static_cast<std::uint8_t>(o.child_ids.empty() ? 0 : o.child_ids[0]);
        return Run<DockAction>(o, g);
      }
      case MissionKind::kUndock: {
        UndockAction::Goal g{};
        g.child_id = static_cast<std::uint8_t>(o.child_ids.empty() ? 0 : o.child_ids[0]);
        return Run<UndockAction>(o, g);
      }
    }
  } catch (const DdsError& e) {
    std::fprintf(stderr, "mdock request: %s\n", e.what());
    return 2;
  }
  return 2;
}

}  // namespace mdock::transport
