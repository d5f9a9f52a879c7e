#include "mdock/transport/mission_goal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mdock::transport {

const char* ToString(MissionKind k) {
  switch (k) {
    case MissionKind::kRetrieve: return "retrieve";
    case MissionKind::kDeploy: return "deploy";
    case MissionKind::kDock: return "dock";
    case MissionKind::kUndock: return "undock";
  }
  return "?";
}

namespace {

MissionPlan Refuse(MissionError code, const std::string& message) {
  MissionPlan p;
  p.code = code;
  p.message = message;
  return p;
}

}  // namespace

std::string ParkTargetProblem(const ParkArea& a, const control::ParkTarget& t) {
  char buf[160];
  if (!std::isfinite(t.x_m) || !std::isfinite(t.y_m) || !std::isfinite(t.yaw_rad))
    return "not a finite pose";
  const double r = std::hypot(t.x_m, t.y_m);
  if (r < a.min_radius_m || r > a.max_radius_m) {
    std::snprintf(buf, sizeof buf, "%.2f m from her centre, not in [%.2f, %.2f] m", r,
                  a.min_radius_m, a.max_radius_m);
    return buf;
  }
  // The straight path from where it leaves her entry axis, 1 cm at a time.
  const double dx = t.x_m - a.undock_x_m, dy = t.y_m;
  const int steps = std::max(1, static_cast<int>(std::hypot(dx, dy) / 0.01));
  for (int k = 0; k <= steps; ++k) {
    const double x = a.undock_x_m + dx * k / steps, y = dy * k / steps;
    const double out_x = std::max({a.footprint_min_x_m - x, x - a.footprint_max_x_m, 0.0});
    const double out_y = std::max(std::fabs(y) - a.footprint_half_width_m, 0.0);
    if (std::hypot(out_x, out_y) < a.clearance_m) {
      std::snprintf(buf, sizeof buf,
                    "its straight path from the entry passes within %.2f m of her (at %.2f, "
                    "%.2f m)",
                    a.clearance_m, x, y);
      return buf;
    }
  }
  return "";
}

namespace {

// Why a goal's target poses cannot be used ("" when they can, or there are none).
std::string TargetPosesProblem(const MissionRequest& request, const ParkArea& area) {
  const std::vector<control::ParkTarget>& targets = request.target_poses;
  if (targets.empty()) return "";
  if (request.kind != MissionKind::kDeploy) return "target_poses: a deploy's only";
  if (request.all) return "target_poses: give the child ids in the poses' order, not all";
  if (targets.size() != request.child_ids.size())
    return "target_poses: " + std::to_string(targets.size()) + " for " +
           std::to_string(request.child_ids.size()) + " child ids";
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string problem = ParkTargetProblem(area, targets[i]);
    if (!problem.empty()) return "target_poses[" + std::to_string(i) + "]: " + problem;
    for (std::size_t j = 0; j < i; ++j) {
      if (std::hypot(targets[i].x_m - targets[j].x_m, targets[i].y_m - targets[j].y_m) <
          2.0 * area.clearance_m)
        return "target_poses[" + std::to_string(i) + "]: too near target_poses[" +
               std::to_string(j) + "]";
    }
  }
  return "";
}

}  // namespace

MissionPlan PlanMission(const MissionRequest& request, const MotherKnowledge& known) {
  MissionPlan plan;
  plan.stowed.fill(-1);
  for (int k = 0; k < known.capsules && k < control::kMaxCapsules; ++k) {
    const std::uint8_t id = known.capsule_child[k];
    if (id >= 1 && id <= control::kMaxTeamChildren) plan.stowed[id - 1] = k;
  }
  const bool retrieving =
      request.kind == MissionKind::kRetrieve || request.kind == MissionKind::kDock;
  if (request.kind == MissionKind::kDock || request.kind == MissionKind::kUndock) {
    if (request.child_ids.size() != 1) return Refuse(MissionError::kInvalidGoal, "one child id");
    if (request.child_ids[0] == 0) {
      if (request.kind == MissionKind::kUndock)
        return Refuse(MissionError::kInvalidGoal,
                      "a child alone is undocked by its platform's undock request, not by undock");
      if (!known.single_child_on_network)
        return Refuse(MissionError::kUnknownChild, "no child alone on rt/child/features");
      plan.single = true;
      return plan;
    }
  }
  // Which child is in which capsule decides a team mission; unknown, nothing is planned.
  if (!known.platform_heard)
    return Refuse(MissionError::kNoPlatform,
                  "no reading on rt/platform/state: her capsules are unknown (is the platform "
                  "driver, or `mdock world`, running?)");
  const std::vector<control::ParkTarget>& targets = request.target_poses;
  const std::string targets_problem = TargetPosesProblem(request, known.park_area);
  if (!targets_problem.empty()) return Refuse(MissionError::kInvalidGoal, targets_problem);
  control::GrantPolicy policy = control::GrantPolicy::kFifo;
  if (!request.policy.empty() && !control::GrantPolicyFromString(request.policy, &policy))
    return Refuse(MissionError::kInvalidGoal,
                  "policy '" + request.policy + "': fifo, nearest or priority");
  plan.mission.policy = policy;

  std::vector<std::uint32_t> ids = request.child_ids;
  if (request.all) {
    if (!ids.empty()) return Refuse(MissionError::kInvalidGoal, "child ids and all together");
    for (std::uint32_t id = 1; id <= control::kMaxTeamChildren; ++id) {
      const bool stowed = plan.stowed[id - 1] >= 0;
      if (known.on_network[id - 1] && stowed != retrieving) ids.push_back(id);
    }
    if (ids.empty())
      return Refuse(retrieving ? MissionError::kUnknownChild : MissionError::kCapsuleEmpty,
                    retrieving ? "no child on the floor to retrieve" : "no stowed child to deploy");
  }
  if (ids.empty()) return Refuse(MissionError::kInvalidGoal, "no child ids (or all)");
  std::uint32_t mask = 0;
  int to_stow = 0;
  for (std::uint32_t id : ids) {
    if (id < 1 || id > control::kMaxTeamChildren)
      return Refuse(MissionError::kUnknownChild, "child " + std::to_string(id) + ": ids are 1..8");
    if (mask & (1u << (id - 1)))
      return Refuse(MissionError::kInvalidGoal, "child " + std::to_string(id) + " twice");
    if (!known.on_network[id - 1])
      return Refuse(MissionError::kUnknownChild,
                    "child " + std::to_string(id) + ": no writer on rt/child_" +
                        std::to_string(id) + "/features (is `mdock child --id " +
                        std::to_string(id) + "` running?)");
    const bool stowed = plan.stowed[id - 1] >= 0;
    if (retrieving && stowed)
      return Refuse(MissionError::kInvalidGoal, "child " + std::to_string(id) +
                                                    " is already stowed (capsule " +
                                                    std::to_string(plan.stowed[id - 1] + 1) + ")");
    if (!retrieving && !stowed)
      return Refuse(MissionError::kCapsuleEmpty,
                    "child " + std::to_string(id) + " is in no capsule: nothing to deploy");
    mask |= 1u << (id - 1);
    if (retrieving) ++to_stow;
  }
  int empty = 0;
  for (int k = 0; k < known.capsules && k < control::kMaxCapsules; ++k)
    empty += known.capsule_child[k] == 0 ? 1 : 0;
  if (to_stow > empty)
    return Refuse(MissionError::kCapsuleFull, std::to_string(to_stow) + " to retrieve, " +
                                                  std::to_string(empty) + " empty capsule" +
                                                  (empty == 1 ? "" : "s"));
  if (retrieving) {
    plan.mission.retrieve_mask = mask;
  } else {
    plan.mission.deploy_mask = mask;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      control::ParkTarget t = targets[i];
      t.given = true;
      plan.mission.park[ids[i] - 1] = t;
    }
  }
  return plan;
}

}  // namespace mdock::transport
