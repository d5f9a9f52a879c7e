// What the three DDS processes (world, child, mother) share: stop on SIGINT/SIGTERM, the
// wall clock their stamps use, and paced loops.
#pragma once

#include <csignal>
#include <chrono>
#include <cstdio>
#include <exception>
#include <thread>

#include "geometry_msgs/msg/Twist.h"
#include "mdock/transport/dds.hpp"

namespace mdock::app {

inline volatile std::sig_atomic_t g_stop_signal = 0;

// SIGINT and SIGTERM ask the loop to stop; the process then commands zero and exits 0.
inline void InstallStopSignals() {
  struct sigaction action {};
  action.sa_handler = [](int signal) { g_stop_signal = signal; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}
inline bool StopRequested() { return g_stop_signal != 0; }

// Seconds since the epoch on the system clock: ROS 2's time, the stamps of every message
// (robots on different computers need their clocks synchronised, e.g. by chrony).
inline double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Seconds on the monotonic clock: for pacing and ages measured on one computer.
inline double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline void SleepSeconds(double s) {
  if (s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// The domain of ROS_DOMAIN_ID, checked before anything starts: a bad one is a bad option
// (one line, exit 2), not a run-time failure.
inline bool CheckDomainOrReport(const char* command) {
  try {
    transport::DomainFromEnvironment();
    return true;
  } catch (const transport::DdsError& e) {
    std::fprintf(stderr, "mdock %s: %s\n", command, e.what());
    return false;
  }
}

// Publishes a zero Twist when it goes out of scope, however the loop ends (an exception
// included), and waits up to 200 ms for it to be acknowledged: every exit commands zero.
class ZeroOnExit {
 public:
  explicit ZeroOnExit(const transport::Writer& cmd_vel) : cmd_vel_(cmd_vel) {}
  ~ZeroOnExit() {
    try {
      const geometry_msgs_msg_dds__Twist_ zero{};
      cmd_vel_.Write(&zero);
      cmd_vel_.WaitForAcks(DDS_MSECS(200));
    } catch (const std::exception&) {
      // Nothing more can be done here; the base's own watchdog stops the wheels.
    }
  }
  ZeroOnExit(const ZeroOnExit&) = delete;
  ZeroOnExit& operator=(const ZeroOnExit&) = delete;

 private:
  const transport::Writer& cmd_vel_;
};

}  // namespace mdock::app
