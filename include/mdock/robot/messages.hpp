// What the robots hear from their bodies and from each other, as plain structs: the
// platform's sensors, the wheel encoders, and (control/mother_task.hpp) the features
// message the child sends the mother.
#pragma once

#include <array>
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
  bool child_held = false;         // the station holds the child (a capsule, or carried)
  // The mother's capsule sensors: the child id each capsule holds, 0 empty.
  std::array<std::uint8_t, 8> capsule_child{};
};

// A ring of range sensors (infrared or time-of-flight), beam i pointing at bearing
// 2 pi i / beams in the robot's frame (0 = its forward, counter-clockwise). The mother's
// ring measures from her centre, so that a reading compares directly with the circle her
// station sweeps; the child's measures clearance from its own footprint. A beam that sees
// nothing within range reads +infinity.
struct RangeScan {
  static constexpr int kMaxBeams = 36;
  int beams = 0;  // 0: no ring fitted (nothing is known)
  std::array<double, kMaxBeams> range_m{};

  double BearingRad(int i) const;
  // The shortest reading and its bearing; +infinity (bearing 0) when none.
  double NearestM(double* bearing_rad = nullptr) const;
};

// The child's wheel encoders over the last step.
struct WheelOdometry {
  double distance_m = 0.0;  // signed, along the heading
  double yaw_rad = 0.0;     // counter-clockwise positive
};

}  // namespace mdock::robot
