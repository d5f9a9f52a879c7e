#include "mdock/world_node/world_node.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <deque>
#include <exception>
#include <optional>
#include <string>

#include "mdock/control/child_control_law.hpp"
#include "mdock/sim/docking_world.hpp"
#include "mdock/sim/run_recorder.hpp"
#include "mdock/transport/action_client.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/transport/team_codec.hpp"
#include "mdock/transport/topics.hpp"
#include "mdock/util/angles.hpp"
#include "world_io.hpp"

namespace mdock::world_node {

namespace {

namespace tp = transport;
namespace wire = transport::wire;

using io::Latest;

struct WorldInputs {
  Latest<control::ChildCommand> child_cmd;
  Latest<double> mother_omega;
  Latest<control::PlatformCommand> platform;
  Latest<tp::TaskReport> child_state, mother_state;
  std::uint64_t bad_messages = 0;
};

// The features rows of `simulate --out`, from the child's features messages, matched to the
// frame they were measured on by their capture stamp. The child sends only the
// roll-corrected kh, so that is kh here too, and NG and the fit are not known (0).
class FeaturesMatcher {
 public:
  void OnFrame(sim::FeatureRow row, double stamp_s) {
    const wire::Time stamp = tp::TimeFromSeconds(stamp_s);
    pending_.push_back({stamp.sec, stamp.nanosec, row});
    if (pending_.size() > 64) pending_.pop_front();  // never measured (lost, or skipped)
  }
  void OnFeatures(const wire::ImageFeatures& m, sim::RunRecorder& recorder) {
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
      if (it->sec != m.header.stamp.sec || it->nanosec != m.header.stamp.nanosec) continue;
      recorder.Features(it->row, {m.found, m.uh_px, m.vh_px, m.kh, m.su_px});
      pending_.erase(pending_.begin(), it + 1);
      return;
    }
  }

 private:
  struct Pending {
    std::int32_t sec;
    std::uint32_t nanosec;
    sim::FeatureRow row;
  };
  std::deque<Pending> pending_;
};

// The proximity rings' readings of a step, and their ranges.
struct Rings {
  robot::RangeScan child, mother;
  double child_range_m = 0.0, mother_range_m = 0.0;
};

class WorldIo {
 public:
  WorldIo(const tp::Participant& p, const std::string& ns, bool features)
      : image_(tp::MakeWriter(p, tp::topics::kCameraImage, ns)),
        odometry_(tp::MakeWriter(p, tp::topics::kChildOdometry, ns)),
        platform_state_(tp::MakeWriter(p, tp::topics::kPlatformState, ns)),
        child_proximity_(tp::MakeWriter(p, tp::topics::kChildProximity, ns)),
        mother_proximity_(tp::MakeWriter(p, tp::topics::kMotherProximity, ns)),
        child_cmd_(tp::MakeReader(p, tp::topics::kChildCmdVel, ns)),
        mother_cmd_(tp::MakeReader(p, tp::topics::kMotherCmdVel, ns)),
        platform_cmd_(tp::MakeReader(p, tp::topics::kPlatformCommand, ns)),
        child_state_(tp::MakeReader(p, tp::topics::kChildTaskState, ns)),
        mother_state_(tp::MakeReader(p, tp::topics::kMotherTaskState, ns)) {
    if (features) features_.emplace(tp::MakeReader(p, tp::topics::kChildFeatures, ns));
  }

  // Takes everything that has arrived.
  void Drain(WorldInputs& in, FeaturesMatcher* matcher, sim::RunRecorder* recorder) {
    const double now = tp::SteadySeconds();
    wire::Twist twist{};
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
      while (features_->Take(features_sample_.get())) {
        if (matcher && recorder) matcher->OnFeatures(*features_sample_, *recorder);
      }
    }
    io::TakeTaskReports(child_state_, tp::Robot::kChild, now, in.child_state, in.bad_messages);
    io::TakeTaskReports(mother_state_, tp::Robot::kMother, now, in.mother_state, in.bad_messages);
  }

  // The sensors first, the image last: the child acts when the image arrives, and must
  // find this step's odometry and platform state already there.
  void Publish(const cv::Mat& bgr, const tp::PlanarOdometry& odometry,
               const tp::PlatformReading& platform, const Rings& rings, double stamp_s) {
    odometry_.Write(tp::WireFromOdometry(odometry, stamp_s));
    PublishPlatform(platform, stamp_s);
    child_proximity_.Write(tp::WireFromRangeScan(rings.child, rings.child_range_m,
                                                 "child_base_link", stamp_s, &child_scan_));
    mother_proximity_.Write(tp::WireFromRangeScan(rings.mother, rings.mother_range_m,
                                                  "mother_base_link", stamp_s, &mother_scan_));
    const wire::Image image = io::ImageMessage(bgr, stamp_s);
    image_.Write(image);
    counts.image_bytes += image.data._length;
    ++counts.images_published;
  }

  // The platform's state alone: while waiting for the robots, it carries the docking id.
  void PublishPlatform(const tp::PlatformReading& platform, double stamp_s) {
    platform_state_.Write(tp::WireFromPlatformReading(platform, stamp_s));
  }

  bool WaitForCommands(double timeout_s) const {
    return child_cmd_.Wait(static_cast<dds_duration_t>(std::max(0.0, timeout_s) * 1e9));
  }

  TransportCounts counts;

 private:
  std::optional<tp::Reader<wire::ImageFeatures>> features_;
  tp::Sample<wire::ImageFeatures> features_sample_;
  tp::Sample<wire::PlatformCommand> platform_sample_;
  tp::Writer<wire::Image> image_;
  tp::Writer<wire::Odometry> odometry_;
  tp::Writer<wire::PlatformState> platform_state_;
  tp::Writer<wire::LaserScan> child_proximity_, mother_proximity_;
  std::array<float, robot::RangeScan::kMaxBeams> child_scan_{}, mother_scan_{};
  tp::Reader<wire::Twist> child_cmd_, mother_cmd_;
  tp::Reader<wire::PlatformCommand> platform_cmd_;
  tp::Reader<wire::TaskState> child_state_, mother_state_;
};

class WorldNode {
 public:
  WorldNode(const sim::WorldConfig& config, const sim::RunOptions& options,
            const WorldNodeOptions& node, WorldNodeResult& result)
      : config_(config),
        options_(options),
        node_(node),
        log_(node.log_name.c_str()),
        result_(result),
        io_(participant_, node.ns, node.record),
        dock_(participant_, tp::NamespacedName(tp::DockAction::kRosName, node.ns)),
        active_(participant_, node.ns),
        status_in_(tp::MakeReader(participant_, tp::topics::kMotherStatus, node.ns)),
        world_(config, options, node.record ? &result.record.events : nullptr) {
    if (node.record) recorder_.emplace(config, result.record);
  }

  // Both robots heard and linked; the docking asked of the mother (her Dock action) and
  // its id adopted from what she announces; both robots on it; the run; the judgement.
  WorldNodeEnd Run() {
    const WorldNodeEnd heard = WaitForRobots([this] { return Heard(); });
    if (heard != WorldNodeEnd::kJudged) return heard;
    const WorldNodeEnd asked = StartDocking();
    if (asked != WorldNodeEnd::kJudged) return asked;
    const WorldNodeEnd waited = WaitForRobots([this] { return Ready(); });
    if (waited != WorldNodeEnd::kJudged) return waited;
    const WorldNodeEnd refused = CheckRobots();
    if (refused != WorldNodeEnd::kJudged) return refused;
    const bool interrupted = RunSteps();
    DrainFinalReports();
    Summarise(interrupted);
    return interrupted ? WorldNodeEnd::kInterrupted : WorldNodeEnd::kJudged;
  }

 private:
  // Heard: both robots' task states, and each sees the other on the features link
  // (volatile: what the child sends before the mother's reader has matched is lost).
  bool Heard() const {
    const auto& c = in_.child_state.value;
    const auto& m = in_.mother_state.value;
    return c && m && c->peers > 0 && m->peers > 0;
  }
  // Ready: heard, and both on this docking.
  bool Ready() const {
    return Heard() && in_.child_state.value->docking_id == docking_id_ &&
           in_.mother_state.value->docking_id == docking_id_;
  }

  // The docking through the mother's Dock action (child 0, a child alone): she names it
  // on mother/mission/active, and its id stamps the platform from then on, so that
  // long-running robots start afresh on it.
  WorldNodeEnd StartDocking() {
    const std::string action = "/" + tp::NamespacedName(tp::DockAction::kRosName, node_.ns);
    if (!dock_.WaitForServer(node_.wait_s)) {
      std::fprintf(stderr, "%s: no action server %s after %g s (an older `mdock mother`?)\n", log_,
                   action.c_str(), node_.wait_s);
      return WorldNodeEnd::kNoRobots;
    }
    io_.Drain(in_, nullptr, nullptr);
    active_.ForgetAnnounced(&in_.bad_messages);  // another's under way: not this docking
    tp::DockAction::Goal goal{};
    goal.child_id = 0;
    const std::optional<bool> accepted = dock_.SendGoal(tp::detail::RandomGoalId(), goal, 5.0);
    if (!accepted || !*accepted) {
      std::fprintf(stderr, "%s: the mother %s the goal on %s\n", log_,
                   accepted ? "rejected" : "did not answer", action.c_str());
      return WorldNodeEnd::kRobotsRefused;
    }
    const double wait_until = tp::SteadySeconds() + node_.wait_s;
    tp::PlatformReading waiting;
    for (;;) {
      if (tp::StopRequested()) {
        std::fprintf(stderr, "%s: interrupted while waiting for the mother's docking\n", log_);
        return WorldNodeEnd::kInterruptedWaiting;
      }
      if (tp::SteadySeconds() > wait_until) {
        std::fprintf(stderr,
                     "%s: the mother accepted the docking but announced none on rt/%s after %g "
                     "s (her log says why)\n",
                     log_, tp::TopicName(tp::topics::kActiveMission, node_.ns).c_str(),
                     node_.wait_s);
        return WorldNodeEnd::kNoRobots;
      }
      if (const auto m = active_.TakeNew(0, &in_.bad_messages)) {
        docking_id_ = m->docking_id;
        io_.counts.docking_id = docking_id_;
        return WorldNodeEnd::kJudged;
      }
      io_.PublishPlatform(waiting, tp::WallSeconds());
      io_.WaitForCommands(0.05);
      io_.Drain(in_, nullptr, nullptr);
    }
  }

  // The robots announce themselves with their task state; the world publishes the
  // platform meanwhile, with this docking's id (0 until it has one).
  template <class Condition>
  WorldNodeEnd WaitForRobots(Condition ready) {
    const double wait_until = tp::SteadySeconds() + node_.wait_s;
    tp::PlatformReading waiting;
    waiting.docking_id = docking_id_;
    while (!ready()) {
      if (tp::StopRequested()) {
        std::fprintf(stderr, "%s: interrupted while waiting for the robots\n", log_);
        return WorldNodeEnd::kInterruptedWaiting;
      }
      if (tp::SteadySeconds() > wait_until) {
        ReportMissingRobots();
        return WorldNodeEnd::kNoRobots;
      }
      io_.PublishPlatform(waiting, tp::WallSeconds());
      io_.WaitForCommands(0.05);
      io_.Drain(in_, nullptr, nullptr);
    }
    return WorldNodeEnd::kJudged;
  }

  void ReportMissingRobots() const {
    const auto& c = in_.child_state.value;
    const auto& m = in_.mother_state.value;
    char after[32];
    std::snprintf(after, sizeof after, "%g s", node_.wait_s);
    if (c && m && (c->docking_id != docking_id_ || m->docking_id != docking_id_)) {
      std::fprintf(stderr,
                   "%s: the %s did not take up this docking (no platform state from the world on "
                   "rt/%s?) after %s\n",
                   log_, c->docking_id != docking_id_ ? "child" : "mother",
                   tp::TopicName(tp::topics::kPlatformState, node_.ns).c_str(), after);
    } else if (c && m) {
      std::fprintf(stderr,
                   "%s: the child and the mother do not see each other on rt/%s after %s (same "
                   "--namespace? a "
                   "network between them?)\n",
                   log_, tp::TopicName(tp::topics::kChildFeatures, node_.ns).c_str(), after);
    } else {
      std::fprintf(stderr,
                   "%s: no %s after %s (no task state on rt/%s; start `mdock child` and `mdock "
                   "mother` on the same "
                   "ROS_DOMAIN_ID)\n",
                   log_, c ? "mother" : "child", after,
                   (c ? tp::TopicName(tp::topics::kMotherTaskState, node_.ns)
                      : tp::TopicName(tp::topics::kChildTaskState, node_.ns))
                       .c_str());
    }
  }

  // Both robots in this run's mode, and linking: they took up the new docking.
  WorldNodeEnd CheckRobots() const {
    for (const tp::TaskReport* report : {&*in_.child_state.value, &*in_.mother_state.value}) {
      const bool is_child = report->robot == tp::Robot::kChild;
      const char* robot = is_child ? "child" : "mother";
      if (report->mode != options_.mode) {
        std::fprintf(stderr, "%s: --mode %s, but mdock %s runs %s (give both the same --mode)\n",
                     log_, control::ToString(options_.mode), robot,
                     control::ToString(report->mode));
        return WorldNodeEnd::kRobotsRefused;
      }
      const bool linking = is_child ? report->child_state() == control::ChildState::kLinking
                                    : report->mother_state() == control::MotherState::kLinking;
      if (!linking) {
        std::fprintf(stderr, "%s: mdock %s is in %s, not linking, on a new docking\n", log_, robot,
                     is_child ? control::ToString(report->child_state())
                              : control::ToString(report->mother_state()));
        return WorldNodeEnd::kRobotsRefused;
      }
    }
    return WorldNodeEnd::kJudged;
  }

  // In real time: each step publishes the camera, the odometry and the platform, takes the
  // commands that arrive during the step, and moves the robots at its end. True if a stop
  // signal ended it.
  bool RunSteps() {
    start_s_ = tp::SteadySeconds();
    for (;;) {
      if (tp::StopRequested()) return true;
      PublishStep();
      const double step_end_s = start_s_ + (world_.frame() + 1) * world_.dt_s();
      if (tp::SteadySeconds() > step_end_s) ++io_.counts.late_steps;
      do {
        io_.WaitForCommands(std::min(0.005, step_end_s - tp::SteadySeconds()));
        io_.Drain(in_, &matcher_, recorder_ ? &*recorder_ : nullptr);
      } while (tp::SteadySeconds() < step_end_s && !tp::StopRequested());
      if (EndStep()) return false;
      if (MotherHalted()) {
        std::fprintf(stderr, "%s: docking %u canceled: both robots hold still\n", log_,
                     docking_id_);
        canceled_ = true;
        return false;
      }
    }
  }

  // Her status says her docking's goal was canceled.
  bool MotherHalted() {
    bool halted = false;
    while (status_in_.Take(status_msg_.get())) {
      control::MotherStatus s;
      if (tp::MotherStatusFromWire(*status_msg_, &s)) {
        halted = s.halted;
      } else {
        ++in_.bad_messages;
      }
    }
    return halted;
  }

  void PublishStep() {
    world_.ApplyInterferences();
    const cv::Mat& image = world_.RenderCamera();
    sensors_ = world_.Sensors();
    // The encoders' pose, integrated as the child's base driver would.
    const control::OdometryPose pose =
        control::IntegrateOdometry({odometry_.x_m, odometry_.y_m, odometry_.yaw_rad},
                                   sensors_.odometry_distance_m, sensors_.odometry_yaw_rad);
    odometry_.x_m = pose.x_m;
    odometry_.y_m = pose.y_m;
    odometry_.yaw_rad = util::WrapToPi(pose.yaw_rad);
    odometry_.v_mps = sensors_.odometry_distance_m / world_.dt_s();
    odometry_.omega_radps = sensors_.odometry_yaw_rad / world_.dt_s();
    const tp::PlatformReading platform{sensors_.platform_position, sensors_.platform_raised,
                                       sensors_.platform_lowered,  sensors_.on_platform,
                                       world_.undock_requested(),  docking_id_};
    const double stamp_s = tp::WallSeconds();
    if (recorder_)
      matcher_.OnFrame(
          recorder_->TruthRow(world_.time_s(), world_.frame(), world_.TrueBenchmarkPose()),
          stamp_s);
    const Rings rings{world_.ChildProximity(), world_.MotherProximity(),
                      config_.world.child.proximity.max_range_m,
                      config_.world.mother.proximity.max_range_m};
    io_.Publish(image, odometry_, platform, rings, stamp_s);
  }

  // The step's commands (zero for a silent robot), the judge, the move. True when over.
  bool EndStep() {
    const double now = tp::SteadySeconds();
    const std::optional<control::ChildCommand> child_cmd =
        in_.child_cmd.Fresh(now, node_.command_timeout_s);
    const std::optional<double> mother_omega = in_.mother_omega.Fresh(now, node_.command_timeout_s);
    if (!child_cmd) ++io_.counts.stale_child_command_steps;
    if (!mother_omega) ++io_.counts.stale_mother_command_steps;
    const control::PlatformCommand platform_cmd =
        in_.platform.value ? *in_.platform.value : control::PlatformCommand::kHold;
    const tp::TaskReport& child = *in_.child_state.value;
    const tp::TaskReport& mother = *in_.mother_state.value;
    // Eq. 8's truth when the world learns of the entry (up to a step after the child's
    // decision: the report's transit); recorded the first time only.
    if (child.child_state() == control::ChildState::kDirected) world_.RecordDirectedEntry();
    world_.summary().frames = static_cast<int>(io_.counts.images_published);
    world_.summary().frames_found = static_cast<int>(child.frames_found);
    if (recorder_)
      RecordStep(child_cmd.value_or(control::ChildCommand{}), mother_omega.value_or(0.0), child,
                 mother);
    sim::RobotReports reports;
    reports.child = child.child_state();
    reports.child_failure = child.failure;
    reports.child_cause = child.cause;
    reports.mother = mother.mother_state();
    reports.mother_cause = mother.cause;
    if (world_.Judge(reports)) return true;
    return world_.Advance(child_cmd.value_or(control::ChildCommand{}), mother_omega.value_or(0.0),
                          platform_cmd);
  }

  // The trajectory and states rows, and the robots' transitions as their reports show them.
  void RecordStep(const control::ChildCommand& child_cmd, double mother_omega,
                  const tp::TaskReport& child, const tp::TaskReport& mother) {
    const double t_s = world_.time_s();
    recorder_->Step(t_s, world_, child_cmd, mother_omega, sensors_.platform_raised,
                    child.child_state(), mother.mother_state());
    if (last_child_ && child.state != last_child_->state) {
      recorder_->Transition(t_s, "child", control::ToString(last_child_->child_state()),
                            control::ToString(child.child_state()), child.cause.c_str());
    }
    if (last_mother_ && mother.state != last_mother_->state) {
      recorder_->Transition(t_s, "mother", control::ToString(last_mother_->mother_state()),
                            control::ToString(mother.mother_state()), mother.cause.c_str());
    }
    last_child_ = child;
    last_mother_ = mother;
  }

  // The robots' final counts: long enough for a retransmission on a lossy link (Cyclone
  // answers a lost sample after its NACK delay, about 0.2 s).
  void DrainFinalReports() {
    const double drain_until = tp::SteadySeconds() + 0.5;
    while (tp::SteadySeconds() < drain_until) {
      io_.WaitForCommands(0.02);
      io_.Drain(in_, &matcher_, recorder_ ? &*recorder_ : nullptr);
    }
  }

  void Summarise(bool interrupted) {
    sim::RunSummary& summary = world_.summary();
    io_.counts.wall_s = tp::SteadySeconds() - start_s_;
    summary.wall_time_s = io_.counts.wall_s;
    const tp::TaskReport& child = *in_.child_state.value;
    const tp::TaskReport& mother = *in_.mother_state.value;
    summary.frames_found = static_cast<int>(child.frames_found);
    summary.c4_events = static_cast<int>(child.c4_events);
    summary.retries = static_cast<int>(child.retries);
    // The features link as the robots count it: sent by the child, taken by the mother
    // (after the drain: what she never took is lost; nothing is counted as in flight).
    summary.link.sent = child.frames;
    summary.link.delivered = std::min<std::uint64_t>(mother.frames, child.frames);
    summary.link.lost = summary.link.sent - summary.link.delivered;
    if (interrupted || canceled_) {
      summary.success = false;
      summary.failure = sim::RunFailure::kInterrupted;
      summary.failure_detail =
          canceled_ ? "the docking's goal was canceled" : "mdock world stopped by a signal";
      summary.time_s = world_.time_s();
    }
    io_.counts.mother_rejected_messages = mother.rejected;
    io_.counts.bad_messages = in_.bad_messages;
    result_.summary = summary;
    result_.simulated_s = world_.time_s();
    result_.transport = io_.counts;
  }

  const sim::WorldConfig& config_;
  const sim::RunOptions& options_;
  const WorldNodeOptions& node_;
  const char* log_;
  WorldNodeResult& result_;
  tp::Participant participant_;
  WorldIo io_;
  tp::ActionClient<tp::DockAction> dock_;
  io::ActiveMission active_;
  tp::Reader<wire::MotherStatus> status_in_;
  tp::Sample<wire::MotherStatus> status_msg_;
  bool canceled_ = false;
  sim::DockingWorld world_;
  std::optional<sim::RunRecorder> recorder_;
  FeaturesMatcher matcher_;
  WorldInputs in_;
  std::uint32_t docking_id_ = 0;
  double start_s_ = 0.0;
  tp::PlanarOdometry odometry_;
  sim::RobotSensors sensors_;
  std::optional<tp::TaskReport> last_child_, last_mother_;
};

}  // namespace

WorldNodeResult RunWorldNode(const sim::WorldConfig& config, const sim::RunOptions& options,
                             const WorldNodeOptions& node_options) {
  return io::RunNode<WorldNode, WorldNodeResult>(node_options.log_name, config, options,
                                                 node_options);
}

nlohmann::json TransportJson(const TransportCounts& t) {
  return {{"docking_id", t.docking_id},
          {"images_published", t.images_published},
          {"image_bytes", t.image_bytes},
          {"image_bytes_per_s", t.wall_s > 0 ? static_cast<double>(t.image_bytes) / t.wall_s : 0.0},
          {"late_steps", t.late_steps},
          {"stale_child_command_steps", t.stale_child_command_steps},
          {"stale_mother_command_steps", t.stale_mother_command_steps},
          {"mother_rejected_messages", t.mother_rejected_messages},
          {"bad_messages", t.bad_messages}};
}

}  // namespace mdock::world_node
