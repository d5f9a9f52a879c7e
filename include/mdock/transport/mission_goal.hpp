// From an action's goal to the mission the mother runs, or the numbered reason she refuses
// it (mission_report.hpp's codes): unknown children, capsules full or empty, a bad policy.
// Pure: what she knows (which children are on the network, what her capsule sensors
// read) is passed in.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/station_task.hpp"
#include "mdock/transport/mission_report.hpp"

namespace mdock::transport {

enum class MissionKind { kRetrieve, kDeploy, kDock, kUndock };
const char* ToString(MissionKind k);  // "retrieve", "deploy", "dock", "undock"

struct MissionRequest {
  MissionKind kind = MissionKind::kRetrieve;
  std::vector<std::uint32_t> child_ids;  // Retrieve/Deploy's; Dock/Undock's one id (0: alone)
  bool all = false;
  std::string policy;                             // "" fifo
  std::vector<control::ParkTarget> target_poses;  // Deploy's: one per child id, in M
};

// Where a deployed child may be asked to park: its centre at least min_radius_m from her
// centre (she turns after the release) and at most max_radius_m, reached on a straight
// line from undock_x_m (on her entry axis, where it turns off it) that keeps clearance_m
// from her footprint (body and station, x in [footprint_min_x_m, footprint_max_x_m],
// |y| <= footprint_half_width_m); two targets at least 2 clearance_m apart.
struct ParkArea {
  double min_radius_m = 0.8;
  double max_radius_m = 3.0;
  double undock_x_m = -0.86;
  double footprint_min_x_m = -0.56;
  double footprint_max_x_m = 0.30;
  double footprint_half_width_m = 0.25;
  double clearance_m = 0.18;
};
// Why the target cannot be reached ("" when it can), one phrase.
std::string ParkTargetProblem(const ParkArea& area, const control::ParkTarget& target);

// What the mother knows when a goal arrives.
struct MotherKnowledge {
  std::array<bool, control::kMaxTeamChildren> on_network{};  // its features writer matched
  bool single_child_on_network = false;                      // child/features (a child alone)
  bool platform_heard = false;  // a platform reading arrived: capsule_child is her sensors'
  std::array<std::uint8_t, control::kMaxCapsules> capsule_child{};  // her capsule sensors
  int capsules = 3;
  ParkArea park_area;
};

struct MissionPlan {
  MissionError code = MissionError::kNone;  // kNone: run it
  std::string message;                      // why not, one line
  bool single = false;                      // a child alone: her single-child docking
  control::StationMission mission;
  std::array<int, control::kMaxTeamChildren> stowed{};  // capsule of child i + 1, -1 none
};

MissionPlan PlanMission(const MissionRequest& request, const MotherKnowledge& known);

}  // namespace mdock::transport
