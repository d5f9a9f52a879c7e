#include "mdock/transport/node_runtime.hpp"

#include <chrono>
#include <exception>
#include <thread>

namespace mdock::transport {

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
}  // namespace

void InstallStopSignals() {
  struct sigaction action {};
  action.sa_handler = [](int signal) { g_stop_signal = signal; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool StopRequested() { return g_stop_signal != 0; }

std::uint32_t NewDockingId(std::uint32_t previous) {
  std::uint32_t id = static_cast<std::uint32_t>(
                         std::chrono::system_clock::now().time_since_epoch().count() % 0x7fffffff) |
                     1u;
  if (id == previous) id += 2;
  return id;
}

void SleepSeconds(double s) {
  if (s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

std::string CheckDomain() {
  try {
    DomainFromEnvironment();
    return "";
  } catch (const DdsError& e) {
    return e.what();
  }
}

ZeroOnExit::~ZeroOnExit() {
  try {
    const wire::Twist zero{};
    cmd_vel_.Write(zero);
    cmd_vel_.WaitForAcks(DDS_MSECS(200));
  } catch (const std::exception&) {
    // Nothing more can be done here; the base's own watchdog stops the wheels.
  }
}

}  // namespace mdock::transport
