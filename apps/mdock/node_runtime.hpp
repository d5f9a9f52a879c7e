// What the three DDS processes (world, child, mother) share: stop on SIGINT/SIGTERM, the
// wall clock their stamps use, and paced loops.
#pragma once

#include <csignal>
#include <chrono>
#include <thread>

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

}  // namespace mdock::app
