// The mother robot of a team: her station task (control/station_task.hpp: capsules,
// mission, queue and grant, and the single-child machine for the child she serves) with
// the same two safety rules as MotherRobot: no turn while her proximity ring sees a robot
// inside her sweep, and none while the served child's link has been silent for
// feature_timeout_s. No I/O and no clock of her own; nothing allocated per step.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/calibration.hpp"
#include "mdock/control/station_task.hpp"
#include "mdock/robot/messages.hpp"
#include "mdock/robot/robot_config.hpp"

namespace mdock::robot {

struct StationRobotInputs {
  // The last message of each child to arrive since her previous step (index id - 1).
  std::array<bool, control::kMaxTeamChildren> arrived{};
  std::array<control::FeatureMessage, control::kMaxTeamChildren> messages{};
  double stamp_clock_s = 0.0;  // now, on the clock of the capture stamps (to age them)
  double steady_s = 0.0;       // now, on her monotonic clock
  double dt_s = 0.0;
  PlatformReading platform;  // raised: at the capsule level commanded
  double yaw_rad = 0.0;      // her heading by her wheel encoders
  RangeScan proximity;
};

struct StationRobotOutputs {
  double omega_radps = 0.0;  // after the safety rules
  control::PlatformCommand platform = control::PlatformCommand::kHold;
  int platform_capsule = -1;
  control::CapsuleTransfer transfer = control::CapsuleTransfer::kNone;
  int transfer_capsule = -1;
  bool sweep_blocked = false;
  bool stale = false;
  control::MotherStatus status;  // for every child
  bool transitioned = false;
  control::StationTransition transition;
  bool mother_transitioned = false;
  control::MotherTransition mother_transition;
};

struct StationConfig {
  int capsules = 3;
  int max_retries = 2;
  double serve_s = 150.0;
  double lost_s = 20.0;
};

class StationRobot {
 public:
  // Throws std::invalid_argument naming every bad parameter, or every reason the mission
  // cannot be done (capsules full or empty, ids, ...). stowed[i]: the capsule child i + 1
  // is in at the start, -1 none.
  StationRobot(const RobotConfig& config, const control::Calibration& calibration,
               control::DockingMode mode, const StationConfig& station,
               const control::StationMission& mission,
               const std::array<int, control::kMaxTeamChildren>& stowed);

  StationRobotOutputs Step(const StationRobotInputs& in);

  const control::StationParams& params() const { return params_; }
  const control::StationTaskState& task() const { return task_; }

 private:
  control::StationParams params_;
  double sweep_limit_m_;
  control::StationTaskState task_;
  std::array<double, control::kMaxTeamChildren> arrival_steady_s_{};
  std::array<bool, control::kMaxTeamChildren> heard_{};
  std::uint32_t status_seq_ = 0;
};

}  // namespace mdock::robot
