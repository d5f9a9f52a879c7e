// The two clocks the processes and the camera read (the robots themselves have none: time
// comes in). The system clock stamps every message and frame, as ROS 2's time (robots on
// different computers need it synchronised, e.g. by chrony); the monotonic one paces loops
// and measures ages on one computer.
#pragma once

#include <chrono>

namespace mdock::util {

// Seconds since the epoch on the system clock.
inline double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Seconds on the monotonic clock.
inline double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace mdock::util
