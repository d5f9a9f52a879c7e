// What the DDS processes (child, mother, world) share: stop on SIGINT/SIGTERM, the clocks
// their stamps and ages use, paced loops, and zero velocity on every exit.
#pragma once

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <utility>

#include "mdock/transport/dds.hpp"
#include "mdock/transport/dds_types.hpp"
#include "mdock/util/clocks.hpp"

namespace mdock::transport {

// SIGINT and SIGTERM ask the loop to stop; the process then commands zero and exits 0.
// Install it first of all: a signal during the set-up must not be lost (a background job
// of a script starts with SIGINT ignored).
void InstallStopSignals();
bool StopRequested();

// The clocks (util/clocks.hpp): the system clock stamps, the monotonic one paces.
using util::SteadySeconds;
using util::WallSeconds;
void SleepSeconds(double s);

// A new docking (mission) id, odd, from the system clock and never `previous`, so that
// long-running robots start afresh on it. The world names a docking with it, the mother a
// goal's mission.
std::uint32_t NewDockingId(std::uint32_t previous = 0);

// The domain of ROS_DOMAIN_ID, checked before anything starts; an empty string when it is
// good, else the one-line problem.
std::string CheckDomain();

// Publishes a zero Twist when it goes out of scope, however the loop ends (an exception
// included), and waits up to 200 ms for it to be acknowledged: every exit commands zero.
class ZeroOnExit {
 public:
  explicit ZeroOnExit(const Writer<wire::Twist>& cmd_vel) : cmd_vel_(cmd_vel) {}
  ~ZeroOnExit();
  ZeroOnExit(const ZeroOnExit&) = delete;
  ZeroOnExit& operator=(const ZeroOnExit&) = delete;

 private:
  const Writer<wire::Twist>& cmd_vel_;
};

// Builds a node (its robot, then its DDS entities) and runs it until a stop signal: 0, or 1
// after a DDS error (logged as "log_name: what"). A configuration the robot refuses
// (std::invalid_argument) is the caller's to report.
template <class Node, class Report, class... Args>
int RunNodeUntilStopped(const std::string& log_name, Report* report, Args&&... args) {
  UseLoopbackUnlessConfigured();
  std::optional<Node> node;
  try {
    node.emplace(std::forward<Args>(args)...);
  } catch (const DdsError& e) {
    std::fprintf(stderr, "%s: %s\n", log_name.c_str(), e.what());
    return 1;
  }
  try {
    node->Run(report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", log_name.c_str(), e.what());
    return 1;
  }
  return 0;
}

}  // namespace mdock::transport
