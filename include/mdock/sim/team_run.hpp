// A mission of the marsupial team in the simulated world: one mother (robot::StationRobot:
// her capsules, the queue and the grant) and N children (robot::ChildRobot, each with its
// id), each child with its own rendered camera in which the mother, her station and the
// other children are drawn, its own proximity ring and its own lossy links (features to
// the mother, her status back). Contact between any two bodies ends the mission as a
// collision. Deterministic: the same inputs give the same summary and records, bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/control/calibration.hpp"
#include "mdock/control/station_task.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/sim/world_config.hpp"

namespace mdock::sim {

struct TeamChildStart {
  std::uint32_t id = 1;  // 1..control::kMaxTeamChildren
  Pose2 start_M;         // on the floor, in the mother's frame (ignored when stowed)
  int capsule = -1;      // stowed in this capsule at the start (0-based); -1 on the floor
  int priority = 0;      // its requests' priority (policy `priority`)
};

struct TeamOptions {
  control::DockingMode mode = control::DockingMode::kCoordinated;
  std::vector<TeamChildStart> children;
  control::StationMission mission;
  // The one-after-another baseline: a child's robot starts only when the one before it (by
  // id) is stowed or has failed; until then it stands still where it starts.
  bool sequential = false;
  std::uint64_t seed = 1;
  std::string profile = "realistic";
  double max_time_s = 0.0;  // 0: simulation.max_time_s per child in the mission
  // Her heading in the world at the start (the children's starts are in her frame): a
  // mission that follows another in the same world starts where that one ended.
  double mother_yaw_rad = 0.0;
};

// Problems with the team's starts and mission, one line each ("child 2: ..."): ids out
// of range or repeated, more children than capsules, a footprint overlapping the mother,
// a wall, the clutter or another child, two children in one capsule, a retrieve or deploy
// of an id not in the team. Empty when the mission can be run.
std::vector<std::string> CheckTeam(const WorldConfig& config, const TeamOptions& options);

// Starts for n children around the mother, drawn from the seed: each at a random
// clearance from her footprint in [min_clearance_m, max_clearance_m] and a random bearing
// and heading, none closer than 0.15 m to another (footprint to footprint).
std::vector<TeamChildStart> RandomTeamStarts(const WorldConfig& config, int n, std::uint64_t seed,
                                             double min_clearance_m, double max_clearance_m);

struct TeamChildSummary {
  std::uint32_t id = 0;
  bool success = false;
  RunFailure failure = RunFailure::kNone;
  std::string failure_detail;
  control::ChildJob job = control::ChildJob::kNone;  // what became of it
  double time_s = 0.0;                               // stowed, deployed or failed at
  int capsule = -1;                                  // where it ended (0-based), -1 on the floor
  double path_m = 0.0;
  double wait_s = 0.0;  // asking to dock, not served
  bool entered_directed = false;
  double final_dxe_cm = 0.0;  // eq. 8 at its (last) entry into directed
  double final_dalpha_deg = 0.0;
  int retries = 0;
  // Deployed to a target pose: the target (M) and how far from it the child ended.
  control::ParkTarget park;
  double park_error_m = 0.0;
  double park_yaw_error_deg = 0.0;
};

struct TeamSummary {
  bool success = false;  // every child of the mission stowed (retrieve) or clear (deploy)
  RunFailure failure = RunFailure::kNone;
  std::string failure_detail;
  double time_s = 0.0;  // until the mission was done, or ended
  std::vector<TeamChildSummary> children;
  double mother_rotation_rad = 0.0;
  int collisions = 0;
  int frames = 0;            // control steps
  int sweep_hold_steps = 0;  // steps the mother's ring held her turn
  double wall_time_s = 0.0;  // for the realtime factor; not part of the result
};

// One row per control step per child.
struct TeamTrajectoryRow {
  double t_s;
  std::uint32_t id;
  Pose2 X_WK;
  double mother_yaw_rad;
  double v_mps, omega_radps;
  bool on_floor;
};

struct TeamStateRow {
  double t_s;
  std::uint32_t id;  // 0: the mother
  std::string state;
};

struct TeamRecord {
  std::vector<TeamTrajectoryRow> trajectory;
  std::vector<TeamStateRow> states;  // a row when a state changes (and at t = 0)
  std::vector<EventRow> events;      // robot "child_<id>", "mother", "station", "world"
};

struct TeamFrameView {
  double t_s;
  std::uint32_t frame;
  const std::vector<cv::Mat>& cameras_bgr;  // per child, in the order of the options
  const std::vector<Pose2>& X_WK;
  const std::vector<bool>& on_floor;
  Pose2 X_WM;
  // Per child, its detection on the frame (null when the runner does not know them).
  const std::vector<CameraDetection>* detections = nullptr;
};
using TeamFrameObserver = std::function<void(const TeamFrameView&)>;

// Throws std::invalid_argument when CheckTeam finds a problem (every one in the message)
// or the profile is not defined.
TeamSummary RunTeam(const WorldConfig& config, const control::Calibration& calibration,
                    const TeamOptions& options, TeamRecord* record = nullptr,
                    const TeamFrameObserver& observer = nullptr);

}  // namespace mdock::sim
