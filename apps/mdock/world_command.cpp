// mdock world: the simulated world as its own process. It renders the child's camera and
// publishes it with the child's odometry and the platform's state, moves the robots by
// the velocity commands it receives from `mdock child` and `mdock mother`, and judges the
// docking as `mdock simulate` does (sim::DockingWorld); then prints the summary and exits.
#include <algorithm>
#include <deque>
#include <filesystem>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "mdock/control/child_control_law.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/docking_world.hpp"
#include "mdock/sim/run_outputs.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/topics.hpp"
#include "mdock/util/angles.hpp"
#include "node_runtime.hpp"
#include "option_checks.hpp"
#include "run_options.hpp"
#include "mdock_msgs/msg/ImageFeatures.h"
#include "plot_script.hpp"
#include "sensor_msgs/msg/Image.h"

namespace mdock::app {

namespace {

namespace tp = transport;

char kBgr8[] = "bgr8";
char kCameraFrame[] = "child_camera";

// The latest of one robot's messages and when it arrived (steady clock).
template <class T>
struct Latest {
  std::optional<T> value;
  double received_s = -1e9;
};

struct WorldInputs {
  Latest<control::ChildCommand> child_cmd;
  Latest<double> mother_omega;
  Latest<control::PlatformCommand> platform;
  Latest<tp::TaskReport> child_state, mother_state;
  std::uint64_t bad_messages = 0;
};

// With --out: the run's records as `simulate --out` writes them. The features rows come
// from the child's features messages, matched to the frame they were measured on by its
// capture stamp; the child sends only the roll-corrected kh, so features.csv's kh is that
// one too, and ng and fit_rms_px are not known here (0).
class WorldRecorder {
 public:
  explicit WorldRecorder(const sim::WorldConfig& config)
      : intrinsics_(config.system.intrinsics()),
        mount_(config.robot().mount()),
        benchmark_width_m_(config.world.benchmark.width_m) {}

  void OnFrame(std::uint32_t frame, double t_s, double stamp_s, const geometry::BenchmarkPose& truth) {
    sim::FeatureRow row{};
    row.t_s = t_s;
    row.frame = frame;
    row.true_alpha_rad = truth.alpha_rad;
    row.true_xe_m = truth.xe_m;
    row.true_ye_m = truth.ye_m;
    const geometry::PredictedFeatures model =
        geometry::PredictFeatures(intrinsics_, mount_, truth, benchmark_width_m_);
    row.model_in_view = model.in_view;
    row.model_uh_px = model.uh_px;
    row.model_vh_px = model.vh_px;
    row.model_kh = model.kh;
    row.model_su_px = model.su_px;
    const builtin_interfaces_msg_dds__Time_ stamp = tp::TimeFromSeconds(stamp_s);
    pending_.push_back({stamp.sec, stamp.nanosec, row});
    if (pending_.size() > 64) pending_.pop_front();  // never measured (lost, or skipped)
  }

  void OnFeatures(const mdock_msgs_msg_dds__ImageFeatures_& m) {
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
      if (it->sec != m.header.stamp.sec || it->nanosec != m.header.stamp.nanosec) continue;
      sim::FeatureRow row = it->row;
      row.found = m.found;
      row.uh_px = m.uh_px;
      row.vh_px = m.vh_px;
      row.kh = m.kh;
      row.kh_corrected = m.kh;
      row.su_px = m.su_px;
      record.features.push_back(row);
      pending_.erase(pending_.begin(), it + 1);
      return;
    }
  }

  void OnStep(double t_s, const sim::DockingWorld& world, const control::ChildCommand& child_cmd,
              double mother_omega_radps, bool platform_raised, const tp::TaskReport& child,
              const tp::TaskReport& mother) {
    sim::TrajectoryRow row{};
    row.t_s = t_s;
    row.X_WK = world.X_WK();
    row.mother_yaw_rad = world.X_WM().yaw_rad;
    row.child_v_mps = child_cmd.v_mps;
    row.child_omega_radps = child_cmd.omega_radps;
    row.mother_omega_radps = mother_omega_radps;
    row.platform_raised = platform_raised;
    record.trajectory.push_back(row);
    record.states.push_back({t_s, child.child_state(), mother.mother_state()});
    if (have_last_ && child.state != last_child_) {
      record.events.push_back({t_s, "child", control::ToString(static_cast<control::ChildState>(last_child_)),
                               control::ToString(child.child_state()), child.cause});
    }
    if (have_last_ && mother.state != last_mother_) {
      record.events.push_back({t_s, "mother", control::ToString(static_cast<control::MotherState>(last_mother_)),
                               control::ToString(mother.mother_state()), mother.cause});
    }
    last_child_ = child.state;
    last_mother_ = mother.state;
    have_last_ = true;
  }

  sim::RunRecord record;

 private:
  struct Pending {
    std::int32_t sec;
    std::uint32_t nanosec;
    sim::FeatureRow row;
  };
  geometry::CameraIntrinsics intrinsics_;
  geometry::CameraMount mount_;
  double benchmark_width_m_;
  std::deque<Pending> pending_;
  bool have_last_ = false;
  std::uint8_t last_child_ = 0, last_mother_ = 0;
};

class WorldIo {
 public:
  WorldIo(const tp::Participant& p, const std::string& ns, WorldRecorder* recorder)
      : recorder_(recorder),
        image_(tp::MakeWriter(p, tp::topics::kCameraImage, ns)),
        odometry_(tp::MakeWriter(p, tp::topics::kChildOdometry, ns)),
        platform_state_(tp::MakeWriter(p, tp::topics::kPlatformState, ns)),
        child_cmd_(tp::MakeReader(p, tp::topics::kChildCmdVel, ns)),
        mother_cmd_(tp::MakeReader(p, tp::topics::kMotherCmdVel, ns)),
        platform_cmd_(tp::MakeReader(p, tp::topics::kPlatformCommand, ns)),
        child_state_(tp::MakeReader(p, tp::topics::kChildTaskState, ns)),
        mother_state_(tp::MakeReader(p, tp::topics::kMotherTaskState, ns)) {
    if (recorder_) features_.emplace(tp::MakeReader(p, tp::topics::kChildFeatures, ns));
  }

  // Takes everything that has arrived.
  void Drain(WorldInputs& in) {
    const double now = SteadySeconds();
    geometry_msgs_msg_dds__Twist_ twist{};
    while (child_cmd_.Take(&twist)) in.child_cmd = {tp::ChildCommandFromTwist(twist), now};
    while (mother_cmd_.Take(&twist)) in.mother_omega = {twist.angular.z, now};
    while (platform_cmd_.Take(platform_sample_.get())) {
      control::PlatformCommand c;
      if (tp::PlatformCommandFromWire(*platform_sample_, &c)) {
        in.platform = {c, now};
      } else {
        ++in.bad_messages;
      }
    }
    if (features_) {
      while (features_->Take(features_sample_.get())) recorder_->OnFeatures(*features_sample_);
    }
    DrainState(child_state_, tp::Robot::kChild, now, in.child_state, in);
    DrainState(mother_state_, tp::Robot::kMother, now, in.mother_state, in);
  }

  // The sensors first, the image last: the child acts when the image arrives, and must
  // find this step's odometry and platform state already there.
  void Publish(const cv::Mat& bgr, const tp::PlanarOdometry& odometry, const tp::PlatformReading& platform,
               double stamp_s) {
    const nav_msgs_msg_dds__Odometry_ odom = tp::WireFromOdometry(odometry, stamp_s);
    odometry_.Write(&odom);
    PublishPlatform(platform, stamp_s);
    sensor_msgs_msg_dds__Image_ image{};
    image.header.stamp = tp::TimeFromSeconds(stamp_s);
    image.header.frame_id = kCameraFrame;
    image.height = static_cast<uint32_t>(bgr.rows);
    image.width = static_cast<uint32_t>(bgr.cols);
    image.encoding = kBgr8;
    image.step = static_cast<uint32_t>(bgr.step[0]);
    // Lent, not copied: DDS serialises it during the write.
    image.data._buffer = bgr.data;
    image.data._length = image.data._maximum = static_cast<uint32_t>(bgr.step[0] * bgr.rows);
    image.data._release = false;
    image_.Write(&image);
    image_bytes += image.data._length;
    ++images;
  }

  // The platform's state alone: while waiting for the robots, it carries the docking id.
  void PublishPlatform(const tp::PlatformReading& platform, double stamp_s) {
    const mdock_msgs_msg_dds__PlatformState_ state = tp::WireFromPlatformReading(platform, stamp_s);
    platform_state_.Write(&state);
  }

  bool WaitForCommands(double timeout_s) const {
    return child_cmd_.Wait(static_cast<dds_duration_t>(std::max(0.0, timeout_s) * 1e9));
  }

  std::uint64_t images = 0, image_bytes = 0;

 private:
  static void DrainState(const tp::Reader& reader, tp::Robot robot, double now, Latest<tp::TaskReport>& slot,
                         WorldInputs& in) {
    tp::Sample<mdock_msgs_msg_dds__TaskState_> sample(&mdock_msgs_msg_dds__TaskState__desc);
    while (reader.Take(sample.get())) {
      tp::TaskReport report;
      if (tp::TaskReportFromWire(*sample, &report) && report.robot == robot) {
        slot = {report, now};
      } else {
        ++in.bad_messages;
      }
    }
  }

  WorldRecorder* recorder_;
  std::optional<tp::Reader> features_;
  tp::Sample<mdock_msgs_msg_dds__ImageFeatures_> features_sample_{&mdock_msgs_msg_dds__ImageFeatures__desc};
  tp::Sample<mdock_msgs_msg_dds__PlatformCommand_> platform_sample_{&mdock_msgs_msg_dds__PlatformCommand__desc};
  tp::Writer image_, odometry_, platform_state_;
  tp::Reader child_cmd_, mother_cmd_, platform_cmd_, child_state_, mother_state_;
};

}  // namespace

void AddWorldCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "world", "Run the simulated world as its own process over DDS (with `mdock child` and `mdock mother`)");
  struct Options {
    RunCommandOptions run;
    std::string ns;
    double wait_s = 30.0;
    double command_timeout_s = 0.5;
    bool undock = false;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  AddRunOptions(cmd, o->run);
  cmd->add_option("--namespace", o->ns, "Prefix of every topic (as a ROS 2 namespace), e.g. robots/a");
  cmd->add_option("--wait", o->wait_s, "Seconds to wait for the child and the mother to appear")
      ->check(FiniteInRange(0.1, 3600.0));
  cmd->add_option("--command-timeout", o->command_timeout_s,
                  "A robot's velocity command older than this many seconds is replaced by zero (its "
                  "motor driver's watchdog)")
      ->check(FiniteInRange(0.01, 10.0));
  cmd->add_option("--out", o->out,
                  "Write trajectory/features/states/events CSV, summary.json and plots here (as simulate)");
  cmd->add_flag("--undock", o->undock,
                "After docking, ask to undock (platform state's undock_request): lower and reverse out");
  cmd->callback([o, &exit_code] {
    // First of all: a signal during the set-up must not be lost (a background job of a
    // script starts with SIGINT ignored).
    InstallStopSignals();
    auto prepared = PrepareRun(o->run, "world");
    if (!prepared) {
      exit_code = 2;
      return;
    }
    prepared->options.undock = o->undock;
    const sim::WorldConfig& config = prepared->world;
    const sim::RunOptions& options = prepared->options;
    if (!CheckDomainOrReport("world")) {
      exit_code = 2;
      return;
    }
    if (!o->out.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o->out, ec);
      if (ec) {
        std::cerr << "mdock world: --out " << o->out << ": cannot create the directory: " << ec.message() << "\n";
        exit_code = 2;
        return;
      }
    }
    tp::UseLoopbackUnlessConfigured();
    try {
      const tp::Participant participant;
      std::optional<WorldRecorder> recorder;
      if (!o->out.empty()) recorder.emplace(config);
      WorldIo io(participant, o->ns, recorder ? &*recorder : nullptr);
      sim::DockingWorld world(config, options, recorder ? &recorder->record.events : nullptr);
      WorldInputs in;

      // The robots announce themselves with their task state. The world publishes the
      // platform meanwhile, with this docking's id: on a new id the robots start afresh, so
      // that long-running robots serve one world after another.
      const std::uint32_t docking_id = static_cast<std::uint32_t>(
          std::chrono::system_clock::now().time_since_epoch().count() % 0x7fffffff) | 1u;
      const double wait_until = SteadySeconds() + o->wait_s;
      tp::PlanarOdometry odometry;
      // Ready: both on this docking, and each sees the other on the features link
      // (volatile: what the child sends before the mother's reader has matched is lost).
      auto ready = [&] {
        return in.child_state.value && in.mother_state.value && in.child_state.value->peers > 0 &&
               in.mother_state.value->peers > 0 && in.child_state.value->docking_id == docking_id &&
               in.mother_state.value->docking_id == docking_id;
      };
      tp::PlatformReading waiting_platform;
      waiting_platform.docking_id = docking_id;
      while (!ready()) {
        if (StopRequested()) {
          std::cerr << "mdock world: interrupted while waiting for the robots\n";
          exit_code = 1;
          return;
        }
        if (SteadySeconds() > wait_until) {
          if (in.child_state.value && in.mother_state.value &&
              (in.child_state.value->docking_id != docking_id || in.mother_state.value->docking_id != docking_id)) {
            std::cerr << "mdock world: the " << (in.child_state.value->docking_id != docking_id ? "child" : "mother")
                      << " did not take up this docking (no platform state from the world on rt/"
                      << tp::TopicName(tp::topics::kPlatformState, o->ns) << "?) after " << o->wait_s << " s\n";
          } else if (in.child_state.value && in.mother_state.value) {
            std::cerr << "mdock world: the child and the mother do not see each other on rt/"
                      << tp::TopicName(tp::topics::kChildFeatures, o->ns) << " after " << o->wait_s
                      << " s (same --namespace? a network between them?)\n";
          } else {
            std::cerr << "mdock world: no " << (in.child_state.value ? "mother" : "child") << " after "
                      << o->wait_s << " s (no task state on rt/"
                      << tp::TopicName(in.child_state.value ? tp::topics::kMotherTaskState
                                                            : tp::topics::kChildTaskState,
                                       o->ns)
                      << "; start `mdock child` and `mdock mother` on the same ROS_DOMAIN_ID)\n";
          }
          exit_code = 1;
          return;
        }
        io.PublishPlatform(waiting_platform, WallSeconds());
        io.WaitForCommands(0.05);
        io.Drain(in);
      }
      const char* mode_name = control::ToString(options.mode);
      for (const auto* report : {&*in.child_state.value, &*in.mother_state.value}) {
        const char* robot = report->robot == tp::Robot::kChild ? "child" : "mother";
        if (report->mode != options.mode) {
          std::cerr << "mdock world: --mode " << mode_name << ", but mdock " << robot << " runs "
                    << control::ToString(report->mode) << " (give both the same --mode)\n";
          exit_code = 2;
          return;
        }
        if (report->state != 0) {
          std::cerr << "mdock world: mdock " << robot << " is in "
                    << (report->robot == tp::Robot::kChild ? control::ToString(report->child_state())
                                                           : control::ToString(report->mother_state()))
                    << ", not linking, on a new docking\n";
          exit_code = 2;
          return;
        }
      }

      const double start_s = SteadySeconds();
      const double wall_start_s = start_s;
      std::uint64_t late_steps = 0, stale_child_steps = 0, stale_mother_steps = 0;
      bool interrupted = false;
      for (;;) {
        if (StopRequested()) {
          interrupted = true;
          break;
        }
        world.ApplyInterferences();
        const cv::Mat& image = world.RenderCamera();
        const sim::RobotSensors sensors = world.Sensors();
        // The encoders' pose, integrated as the child's base driver would (and as the child's
        // own task machine integrates odometry).
        const control::OdometryPose pose = control::IntegrateOdometry(
            {odometry.x_m, odometry.y_m, odometry.yaw_rad}, sensors.odometry_distance_m, sensors.odometry_yaw_rad);
        odometry.x_m = pose.x_m;
        odometry.y_m = pose.y_m;
        odometry.yaw_rad = util::WrapToPi(pose.yaw_rad);
        odometry.v_mps = sensors.odometry_distance_m / world.dt_s();
        odometry.omega_radps = sensors.odometry_yaw_rad / world.dt_s();
        const tp::PlatformReading platform{sensors.platform_position, sensors.platform_raised,
                                           sensors.platform_lowered, sensors.on_platform,
                                           world.undock_requested(), docking_id};
        const double stamp_s = WallSeconds();
        if (recorder) recorder->OnFrame(world.frame(), world.time_s(), stamp_s, world.TrueBenchmarkPose());
        io.Publish(image, odometry, platform, stamp_s);

        // The robots' answers arrive during the step; the world moves at its end.
        const double step_end_s = start_s + (world.frame() + 1) * world.dt_s();
        if (SteadySeconds() > step_end_s) ++late_steps;
        do {
          io.WaitForCommands(std::min(0.005, step_end_s - SteadySeconds()));
          io.Drain(in);
        } while (SteadySeconds() < step_end_s && !StopRequested());

        const double now = SteadySeconds();
        control::ChildCommand child_cmd;
        if (in.child_cmd.value && now - in.child_cmd.received_s <= o->command_timeout_s) {
          child_cmd = *in.child_cmd.value;
        } else {
          ++stale_child_steps;
        }
        double mother_omega = 0.0;
        if (in.mother_omega.value && now - in.mother_omega.received_s <= o->command_timeout_s) {
          mother_omega = *in.mother_omega.value;
        } else {
          ++stale_mother_steps;
        }
        const control::PlatformCommand platform_cmd =
            in.platform.value ? *in.platform.value : control::PlatformCommand::kHold;

        const tp::TaskReport& child = *in.child_state.value;
        const tp::TaskReport& mother = *in.mother_state.value;
        // Eq. 8's truth when the world learns of the entry (up to a step after the child's
        // decision: the report's transit); recorded the first time only.
        if (child.child_state() == control::ChildState::kDirected) world.RecordDirectedEntry();
        sim::RobotReports reports;
        reports.child = child.child_state();
        reports.child_failure = child.failure;
        reports.child_cause = child.cause;
        reports.mother = mother.mother_state();
        reports.mother_cause = mother.cause;
        world.summary().frames = static_cast<int>(io.images);
        world.summary().frames_found = static_cast<int>(child.frames_found);
        if (recorder) {
          recorder->OnStep(world.time_s(), world, child_cmd, mother_omega, sensors.platform_raised, child, mother);
        }
        if (world.Judge(reports)) break;
        if (world.Advance(child_cmd, mother_omega, platform_cmd)) break;
      }
      // The robots' final counts: long enough for a retransmission on a lossy link (Cyclone
      // answers a lost sample after its NACK delay, about 0.2 s).
      const double drain_until = SteadySeconds() + 0.5;
      while (SteadySeconds() < drain_until) {
        io.WaitForCommands(0.02);
        io.Drain(in);
      }
      sim::RunSummary& summary = world.summary();
      const double wall_s = SteadySeconds() - wall_start_s;
      summary.wall_time_s = wall_s;
      const tp::TaskReport& child = *in.child_state.value;
      const tp::TaskReport& mother = *in.mother_state.value;
      summary.frames_found = static_cast<int>(child.frames_found);
      summary.c4_events = static_cast<int>(child.c4_events);
      summary.retries = static_cast<int>(child.retries);
      // The features link as the robots count it: sent by the child, taken by the mother.
      summary.link.sent = child.frames;
      summary.link.delivered = std::min<std::uint64_t>(mother.frames, child.frames);
      summary.link.lost = summary.link.sent - summary.link.delivered;
      if (interrupted) {
        summary.success = false;
        summary.failure = "interrupted";
        summary.failure_detail = "mdock world stopped by a signal";
        summary.time_s = world.time_s();
      }
      nlohmann::json j = sim::SummaryJson(config, options, summary);
      j["realtime_factor"] = wall_s > 0 ? world.time_s() / wall_s : 0.0;
      j["transport"] = {{"docking_id", docking_id},
                        {"images_published", io.images},
                        {"image_bytes", io.image_bytes},
                        {"image_bytes_per_s", wall_s > 0 ? static_cast<double>(io.image_bytes) / wall_s : 0.0},
                        {"late_steps", late_steps},
                        {"stale_child_command_steps", stale_child_steps},
                        {"stale_mother_command_steps", stale_mother_steps},
                        {"mother_rejected_messages", mother.rejected},
                        {"bad_messages", in.bad_messages}};
      bool outputs_ok = true;
      if (recorder) {
        // The robots' measurements that arrived during the final drain are in too.
        sim::WriteRunOutputs(o->out, config, options, summary, recorder->record);
        const std::string script = PlotScriptPath("plot_run.py", "MDOCK_PLOT_SCRIPT");
        if (!RunPlotScript(script, o->out)) {
          std::cerr << "mdock world: plotting failed (" << script << "); the CSV files are in " << o->out << "\n";
          outputs_ok = false;
        }
      }
      if (o->run.json) {
        std::printf("%s\n", j.dump().c_str());
      } else {
        PrintRunSummary(o->run, options, summary);
        if (recorder) std::printf("  outputs           %s\n", o->out.c_str());
        std::printf("  transport         %llu images (%.1f MB/s), %llu late steps\n",
                    static_cast<unsigned long long>(io.images), wall_s > 0 ? static_cast<double>(io.image_bytes) / wall_s / 1e6 : 0.0,
                    static_cast<unsigned long long>(late_steps));
      }
      std::fflush(stdout);
      // As `mdock simulate`: 3 when the docking failed.
      if (interrupted || !outputs_ok) exit_code = 1;
      else if (!summary.success) exit_code = 3;
    } catch (const std::exception& e) {
      std::cerr << "mdock world: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace mdock::app
