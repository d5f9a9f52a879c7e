#include "mdock/transport/mother_node.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>

#include "mdock/robot/child_robot.hpp"
#include "mdock/robot/mother_robot.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/transport/topics.hpp"

namespace mdock::transport {

namespace {

// What the receive thread hands the mother's loop: the newest features message, when it
// arrived, and the counts, under a lock.
struct FeatureInbox {
  std::mutex mutex;
  control::FeatureMessage latest;
  bool fresh = false;                    // arrived since the loop last looked
  double latest_arrival_steady_s = 0.0;  // on this computer's monotonic clock
  std::uint32_t taken = 0, malformed = 0, take_errors = 0;
  std::vector<double> latency_ms;

  FeatureInbox() { latency_ms.reserve(1 << 16); }

  static void OnData(const Reader<wire::ImageFeatures>& reader, void* context) {
    auto* inbox = static_cast<FeatureInbox*>(context);
    Sample<wire::ImageFeatures> sample;
    dds_time_t source_ns = 0;
    try {
      while (reader.Take(sample.get(), &source_ns)) inbox->Accept(*sample, source_ns);
    } catch (const std::exception&) {
      // On DDS's thread nothing may escape; the message is lost, and counted.
      const std::lock_guard<std::mutex> lock(inbox->mutex);
      ++inbox->take_errors;
    }
  }

  void Accept(const wire::ImageFeatures& wire, dds_time_t source_ns) {
    const double arrival_s = WallSeconds();
    const double arrival_steady_s = SteadySeconds();
    control::FeatureMessage m;
    const bool ok = FeatureMessageFromWire(wire, &m);
    const std::lock_guard<std::mutex> lock(mutex);
    if (!ok) {
      ++malformed;
      return;
    }
    ++taken;
    if (latency_ms.size() < latency_ms.capacity()) {
      latency_ms.push_back((arrival_s - static_cast<double>(source_ns) * 1e-9) * 1000.0);
    }
    latest = m;
    latest_arrival_steady_s = arrival_steady_s;
    fresh = true;
  }
};

class MotherNode {
 public:
  MotherNode(const robot::RobotConfig& config, const control::Calibration& calibration,
             control::DockingMode mode, const MotherNodeOptions& options)
      : robot_(config, calibration, mode),
        options_(options),
        log_(options_.log_name.c_str()),
        period_s_(1.0 / config.camera_rate_hz),
        cmd_vel_(MakeWriter(participant_, topics::kMotherCmdVel, options.ns)),
        platform_out_(MakeWriter(participant_, topics::kPlatformCommand, options.ns)),
        state_(MakeWriter(participant_, topics::kMotherTaskState, options.ns)),
        features_in_(MakeReader(participant_, topics::kChildFeatures, options.ns)),
        platform_in_(MakeReader(participant_, topics::kPlatformState, options.ns)) {}

  void Run(MotherNodeReport* report) {
    const ZeroOnExit zero_on_exit(cmd_vel_);
    features_in_.SetDataAvailable(&FeatureInbox::OnData, &inbox_);
    FeatureInbox::OnData(features_in_, &inbox_);  // what arrived before the callback was set
    double next_step_s = SteadySeconds();
    while (!StopRequested()) {
      SleepSeconds(std::min(0.02, next_step_s - SteadySeconds()));
      const double now = SteadySeconds();
      if (now < next_step_s) continue;
      next_step_s = std::max(next_step_s + period_s_, now);  // no burst after a stall
      StepOnce(now);
    }
    // Zero velocity (zero_on_exit, at the end of this scope) and the platform held.
    platform_out_.Write(WireFromPlatformCommand(control::PlatformCommand::kHold, WallSeconds()));
    platform_out_.WaitForAcks(DDS_MSECS(200));
    features_in_.SetDataAvailable(nullptr, nullptr);
    Report(report);
    std::fprintf(stderr, "%s: stopped in %s; zero velocity\n", log_,
                 control::ToString(robot_.task().state));
  }

 private:
  void StepOnce(double now) {
    robot::MotherInputs in;
    {
      const std::lock_guard<std::mutex> lock(inbox_.mutex);
      if (inbox_.fresh) {
        in.message_arrived = true;
        in.message = inbox_.latest;
        in.message_arrival_steady_s = inbox_.latest_arrival_steady_s;
        inbox_.fresh = false;
      }
      taken_ = inbox_.taken;
    }
    while (platform_in_.Take(platform_msg_.get()))
      platform_ = PlatformReadingFromWire(*platform_msg_);
    in.platform = platform_;
    in.stamp_clock_s = WallSeconds();
    in.steady_s = now;
    in.dt_s = robot::StepInterval(have_last_step_, last_step_s_, now, period_s_);
    const robot::MotherOutputs out = robot_.Step(in);
    Handle(out, now);
  }

  void Handle(const robot::MotherOutputs& out, double now) {
    if (out.restarted) {
      if (out.restarted_after_steps > 0) {
        std::fprintf(stderr, "%s: docking %u: starting afresh (was %s)\n", log_,
                     robot_.docking_id(), control::ToString(out.restarted_from));
      }
      taken_base_ = taken_;
      stale_logged_ = false;
    }
    // Her timeouts do not run while she waits for the child.
    have_last_step_ = !out.waiting;
    last_step_s_ = now;
    if (out.transitioned) {
      std::fprintf(stderr, "%s: %s -> %s (%s)\n", log_, control::ToString(out.transition.from),
                   control::ToString(out.transition.to), out.transition.cause);
    }
    if (out.stale && !stale_logged_) {
      std::fprintf(stderr, "%s: no features for more than %.2f s: not turning\n", log_,
                   robot_.params().feature_timeout_s);
    }
    stale_logged_ = out.stale || (stale_logged_ && out.omega_radps == 0.0);
    cmd_vel_.Write(TwistFromMotherOmega(out.omega_radps));
    if (!out.waiting) platform_out_.Write(WireFromPlatformCommand(out.platform, WallSeconds()));
    wire::TaskState state =
        WireFromMotherTask(robot_.task(), robot_.mode(),
                           out.waiting ? "waiting for the child's features" : robot_.last_cause(),
                           robot_.steps(), taken_ - taken_base_, WallSeconds());
    state.peers = features_in_.MatchedWriters();
    state.docking_id = robot_.docking_id();
    state_.Write(state);
  }

  void Report(MotherNodeReport* report) {
    if (!report) return;
    const std::lock_guard<std::mutex> lock(inbox_.mutex);
    report->state = robot_.task().state;
    report->messages_taken = inbox_.taken;
    report->accepted = robot_.task().accepted;
    report->rejected = robot_.task().rejected;
    report->malformed = inbox_.malformed;
    report->take_errors = inbox_.take_errors;
    report->latency_ms = inbox_.latency_ms;
  }

  robot::MotherRobot robot_;
  MotherNodeOptions options_;
  const char* log_;
  double period_s_;
  Participant participant_;
  Writer<wire::Twist> cmd_vel_;
  Writer<wire::PlatformCommand> platform_out_;
  Writer<wire::TaskState> state_;
  FeatureInbox inbox_;  // outlives nothing that fills it: the reader's callback is cleared in Run
  Reader<wire::ImageFeatures> features_in_;
  Reader<wire::PlatformState> platform_in_;
  Sample<wire::PlatformState> platform_msg_;
  PlatformReading platform_;
  std::uint32_t taken_ = 0, taken_base_ = 0;
  bool have_last_step_ = false;
  double last_step_s_ = 0.0;
  bool stale_logged_ = false;
};

}  // namespace

int RunMotherNode(const robot::RobotConfig& config, const control::Calibration& calibration,
                  control::DockingMode mode, const MotherNodeOptions& options,
                  MotherNodeReport* report) {
  return RunNodeUntilStopped<MotherNode>(options.log_name, report, config, calibration, mode,
                                         options);
}

}  // namespace mdock::transport
