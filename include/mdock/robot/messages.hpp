// What the robots hear from their bodies and from each other, as plain structs: the
// platform's sensors, the wheel encoders, and (control/mother_task.hpp) the features
// message the child sends the mother.
#pragma once

#include <cstdint>

#include "mdock/control/mother_task.hpp"

namespace mdock::robot {

using control::FeatureMessage;

// The lifting platform's sensors, as both robots read them.
struct PlatformReading {
  double position = 0.0;  // 0 lowered .. 1 raised
  bool raised = false;
  bool lowered = true;
  bool child_on_platform = false;  // the child rests wholly on it
  bool undock_request = false;     // the team is asked to undock the child
  std::uint32_t docking_id = 0;    // the docking under way; 0 none. A new id starts afresh.
};

// The child's wheel encoders over the last step.
struct WheelOdometry {
  double distance_m = 0.0;  // signed, along the heading
  double yaw_rad = 0.0;     // counter-clockwise positive
};

}  // namespace mdock::robot
