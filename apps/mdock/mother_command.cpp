// mdock mother: the mother robot as its own process. She takes the child's features as
// they arrive, runs her task machine at the camera rate, and sends her turn rate to her
// base and her command to the platform. She stops turning when the features are older
// than the feature timeout, and commands zero when she stops (SIGINT/SIGTERM).
#include <algorithm>
#include <cmath>
#include <mutex>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/topics.hpp"
#include "mdock/util/quantile.hpp"
#include "node_runtime.hpp"
#include "option_checks.hpp"
#include "run_options.hpp"

namespace mdock::app {

namespace {

namespace tp = transport;

std::size_t CountOver(const std::vector<double>& v, double limit) {
  return static_cast<std::size_t>(std::count_if(v.begin(), v.end(), [limit](double x) { return x > limit; }));
}

// What the receive thread hands the mother's loop: the newest features message and the
// counts, under a lock.
struct FeatureInbox {
  std::mutex mutex;
  control::FeatureMessage latest;
  bool fresh = false;  // arrived since the loop last looked
  double latest_arrival_steady_s = 0.0;  // when it arrived, on this computer's steady clock
  std::uint32_t taken = 0, malformed = 0, take_errors = 0;
  std::vector<double> latency_ms;  // write to take, one per message (the first 65536)

  FeatureInbox() { latency_ms.reserve(1 << 16); }

  static void OnData(const tp::Reader& reader, void* context) {
    auto* inbox = static_cast<FeatureInbox*>(context);
    mdock_msgs_msg_dds__ImageFeatures_ wire{};
    dds_time_t source_ns = 0;
    try {
      while (reader.Take(&wire, &source_ns)) {
        inbox->Accept(wire, source_ns);
      }
    } catch (const std::exception&) {
      // On DDS's thread nothing may escape; the message is lost, and counted.
      const std::lock_guard<std::mutex> lock(inbox->mutex);
      ++inbox->take_errors;
    }
    dds_sample_free(&wire, &mdock_msgs_msg_dds__ImageFeatures__desc, DDS_FREE_CONTENTS);
  }

  void Accept(const mdock_msgs_msg_dds__ImageFeatures_& wire, dds_time_t source_ns) {
    const double arrival_s = WallSeconds();
    const double arrival_steady_s = SteadySeconds();
    control::FeatureMessage m;
    const bool ok = tp::FeatureMessageFromWire(wire, &m);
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

}  // namespace

void AddMotherCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("mother", "Run the mother robot as her own process over DDS (until SIGINT/SIGTERM)");
  struct Options {
    RobotCommandOptions robot;
    double feature_timeout_s = 0.0;
  };
  auto o = std::make_shared<Options>();
  AddRobotOptions(cmd, o->robot,
                  "On exit, print one JSON object of the mother's counts and the features' one-way latency");
  cmd->add_option("--feature-timeout", o->feature_timeout_s,
                  "Stop turning when the latest features are older than this many seconds (default: "
                  "the world file's control.mother.feature_timeout_s)")
      ->check(FiniteInRange(0.01, 10.0));
  cmd->callback([o, &exit_code] {
    // First of all: a signal during the set-up must not be lost (a background job of a
    // script starts with SIGINT ignored).
    InstallStopSignals();
    auto prepared = PrepareRobot(o->robot, "mother");
    if (!prepared) {
      exit_code = 2;
      return;
    }
    const sim::WorldConfig* world = &prepared->world;
    const control::DockingMode mode = prepared->mode;
    control::MotherTaskParams params = prepared->params.mother;
    if (o->feature_timeout_s > 0) params.feature_timeout_s = o->feature_timeout_s;
    if (!CheckDomainOrReport("mother")) {
      exit_code = 2;
      return;
    }
    tp::UseLoopbackUnlessConfigured();
    try {
      const tp::Participant participant;
      const tp::Writer cmd_vel = tp::MakeWriter(participant, tp::topics::kMotherCmdVel, o->robot.ns);
      const ZeroOnExit zero_on_exit(cmd_vel);
      const tp::Writer platform_out = tp::MakeWriter(participant, tp::topics::kPlatformCommand, o->robot.ns);
      const tp::Writer state_out = tp::MakeWriter(participant, tp::topics::kMotherTaskState, o->robot.ns);
      // The inbox outlives the reader whose receive thread fills it.
      FeatureInbox inbox;
      tp::Reader features_in = tp::MakeReader(participant, tp::topics::kChildFeatures, o->robot.ns);
      const tp::Reader platform_in = tp::MakeReader(participant, tp::topics::kPlatformState, o->robot.ns);

      // The features are taken on DDS's receive thread the moment they arrive (their
      // one-way latency is measured there); her machine steps at the camera rate.
      features_in.SetDataAvailable(&FeatureInbox::OnData, &inbox);
      // What arrived before the callback was set would wait for the next message.
      FeatureInbox::OnData(features_in, &inbox);

      control::MotherTaskState task;
      const char* last_cause = "";
      control::FeatureMessage latest;
      bool have_latest = false;
      tp::PlatformReading platform;
      std::uint32_t steps = 0, taken = 0;
      std::uint32_t docking_id = 0, taken_base = 0;  // the docking under way; taken at its start
      bool stale_logged = false;
      const double period_s = 1.0 / world->simulation.camera_rate_hz;
      double next_step_s = SteadySeconds();
      double last_step_s = next_step_s;
      tp::Sample<mdock_msgs_msg_dds__PlatformState_> platform_msg(&mdock_msgs_msg_dds__PlatformState__desc);
      double latest_arrival_steady_s = 0.0;

      while (!StopRequested()) {
        SleepSeconds(std::min(0.02, next_step_s - SteadySeconds()));
        const double now = SteadySeconds();
        if (now < next_step_s) continue;
        next_step_s = std::max(next_step_s + period_s, now);  // no burst after a stall
        bool new_message = false;
        {
          const std::lock_guard<std::mutex> lock(inbox.mutex);
          if (inbox.fresh) {
            latest = inbox.latest;
            latest_arrival_steady_s = inbox.latest_arrival_steady_s;
            have_latest = true;
            new_message = true;
            inbox.fresh = false;
          }
          taken = inbox.taken;
        }
        while (platform_in.Take(platform_msg.get())) platform = tp::PlatformReadingFromWire(*platform_msg);
        // A new docking (a new world): start afresh, whatever state the last one left.
        if (platform.docking_id != 0 && platform.docking_id != docking_id) {
          if (steps > 0) {
            std::fprintf(stderr, "mdock mother: docking %u: starting afresh (was %s)\n", platform.docking_id,
                         control::ToString(task.state));
          }
          docking_id = platform.docking_id;
          task = control::MotherTaskState{};
          last_cause = "";
          have_latest = false;
          new_message = false;
          steps = 0;
          taken_base = taken;
          stale_logged = false;
        }

        // Her docking begins with the child's first message: until then she stands still
        // in linking (her timeouts do not run), however long she waits for a child.
        if (!have_latest) {
          const geometry_msgs_msg_dds__Twist_ still = tp::TwistFromMotherOmega(0.0);
          cmd_vel.Write(&still);
          mdock_msgs_msg_dds__TaskState_ waiting =
              tp::WireFromMotherTask(task, mode, "waiting for the child's features", steps, taken - taken_base,
                                     WallSeconds());
          waiting.peers = features_in.MatchedWriters();
          waiting.docking_id = docking_id;
          state_out.Write(&waiting);
          last_step_s = now;
          continue;
        }

        control::MotherInputs in;
        in.new_message = new_message;
        in.message = latest;
        in.message_age_s = have_latest ? WallSeconds() - latest.capture_time_s : 1e9;
        in.dt_s = std::clamp(now - last_step_s, 1e-3, 1.0);
        in.child_on_platform = platform.child_on_platform;
        in.platform_raised = platform.raised;
        in.platform_lowered = platform.lowered;
        in.undock_request = platform.undock_request;
        last_step_s = now;
        const control::MotherStep step = control::StepMother(params, task, in);
        task = step.next;
        ++steps;
        if (step.transitioned) {
          last_cause = step.transition.cause;
          std::fprintf(stderr, "mdock mother: %s -> %s (%s)\n", control::ToString(step.transition.from),
                       control::ToString(step.transition.to), step.transition.cause);
        }
        // The watchdog, whatever the machine says: no fresh features, no turning. Fresh by
        // the capture stamp and by when it arrived here, so that a child whose clock runs
        // ahead of hers (a negative age) cannot keep her turning after it has gone silent.
        const bool fresh = have_latest && in.message_age_s <= params.feature_timeout_s &&
                           now - latest_arrival_steady_s <= params.feature_timeout_s;
        const double omega = fresh ? step.command.omega_radps : 0.0;
        if (!fresh && have_latest && step.command.omega_radps != 0.0 && !stale_logged) {
          std::fprintf(stderr, "mdock mother: features %.2f s old: not turning\n", in.message_age_s);
          stale_logged = true;
        }
        if (fresh) stale_logged = false;
        const geometry_msgs_msg_dds__Twist_ twist = tp::TwistFromMotherOmega(omega);
        cmd_vel.Write(&twist);
        const mdock_msgs_msg_dds__PlatformCommand_ platform_cmd =
            tp::WireFromPlatformCommand(step.command.platform, WallSeconds());
        platform_out.Write(&platform_cmd);
        mdock_msgs_msg_dds__TaskState_ state =
            tp::WireFromMotherTask(task, mode, last_cause, steps, taken - taken_base, WallSeconds());
        state.peers = features_in.MatchedWriters();
        state.docking_id = docking_id;
        state_out.Write(&state);
      }
      // Zero velocity (zero_on_exit, at the end of this scope) and the platform held.
      const mdock_msgs_msg_dds__PlatformCommand_ hold =
          tp::WireFromPlatformCommand(control::PlatformCommand::kHold, WallSeconds());
      platform_out.Write(&hold);
      platform_out.WaitForAcks(DDS_MSECS(200));
      features_in.SetDataAvailable(nullptr, nullptr);
      const std::lock_guard<std::mutex> lock(inbox.mutex);
      const std::vector<double>& latency_ms = inbox.latency_ms;
      const std::uint32_t malformed = inbox.malformed;
      taken = inbox.taken;
      if (o->robot.json) {
        const nlohmann::json j = {{"robot", "mother"},
                                  {"state", control::ToString(task.state)},
                                  {"messages_taken", taken},
                                  {"accepted", task.accepted},
                                  {"rejected", task.rejected},
                                  {"malformed", malformed},
                                  {"take_errors", inbox.take_errors},
                                  {"latency_ms",
                                   {{"count", latency_ms.size()},
                                    {"median", util::Quantile(latency_ms, 0.5)},
                                    {"p99", util::Quantile(latency_ms, 0.99)},
                                    {"max", latency_ms.empty() ? 0.0 : *std::max_element(latency_ms.begin(), latency_ms.end())},
                                    {"over_0_5", CountOver(latency_ms, 0.5)},
                                    {"over_1", CountOver(latency_ms, 1.0)},
                                    {"over_2", CountOver(latency_ms, 2.0)},
                                    {"over_5", CountOver(latency_ms, 5.0)}}}};
        std::printf("%s\n", j.dump().c_str());
      }
      std::fprintf(stderr, "mdock mother: stopped in %s; zero velocity\n", control::ToString(task.state));
    } catch (const std::exception& e) {
      std::cerr << "mdock mother: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace mdock::app
