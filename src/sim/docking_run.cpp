#include "mdock/sim/docking_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "mdock/robot/child_replay.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/robot/mother_robot.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/docking_world.hpp"
#include "mdock/sim/run_recorder.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/random.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::sim {

namespace {

// The link's random stream of the trial (streams 1-3 and 1000 on are the world's).
constexpr std::uint64_t kLinkStream = 4;
constexpr std::uint64_t kStatusLinkStream = 7;  // the mother's status to the child

}  // namespace

const char* ToString(RunFailure f) {
  switch (f) {
    case RunFailure::kNone: return "none";
    case RunFailure::kNotFound: return "not_found";
    case RunFailure::kLost: return "lost";
    case RunFailure::kTimeout: return "timeout";
    case RunFailure::kCollision: return "collision";
    case RunFailure::kMisaligned: return "misaligned";
    case RunFailure::kChildFailed: return "child_failed";
    case RunFailure::kInterrupted: return "interrupted";
  }
  return "unknown";
}

bool RunFailureFromString(const std::string& name, RunFailure* f) {
  for (int i = 0; i <= static_cast<int>(RunFailure::kInterrupted); ++i) {
    if (name == ToString(static_cast<RunFailure>(i))) {
      *f = static_cast<RunFailure>(i);
      return true;
    }
  }
  return false;
}

RunFailure RunFailureOf(control::FailureCause cause) {
  switch (cause) {
    case control::FailureCause::kNone: return RunFailure::kNone;
    case control::FailureCause::kNotFound: return RunFailure::kNotFound;
    case control::FailureCause::kLost: return RunFailure::kLost;
    case control::FailureCause::kTimeout: return RunFailure::kTimeout;
    case control::FailureCause::kCollision: return RunFailure::kCollision;
    case control::FailureCause::kMisaligned: return RunFailure::kMisaligned;
    case control::FailureCause::kChildFailed: return RunFailure::kChildFailed;
  }
  return RunFailure::kNone;
}

Pose2 StartAroundMother(const WorldConfig& config, double distance_m, double bearing_rad,
                        double heading_rad) {
  const CollisionModel collision(config.world, BuildMotherParts(config.world));
  const double c = std::cos(bearing_rad), s = std::sin(bearing_rad);
  // The clearance grows monotonically along a ray from the mother's centre, once outside.
  double lo = 0.0, hi = config.world.room.half_size_m * 2.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2.0;
    (collision.DistanceToMother({mid * c, mid * s}, Pose2{}) < distance_m ? lo : hi) = mid;
  }
  return {hi * c, hi * s, util::WrapToPi(heading_rad)};
}

WorldConfig WithRoomMovedOut(const WorldConfig& config, double by_m) {
  if (!(by_m >= 0.0) || !std::isfinite(by_m)) {
    throw std::invalid_argument("WithRoomMovedOut: by_m must be finite and >= 0");
  }
  WorldConfig out = config;
  if (by_m == 0.0) return out;
  out.world.room.half_size_m += by_m;
  const CollisionModel collision(config.world, BuildMotherParts(config.world));
  for (ClutterBox& box : out.world.room.clutter) {
    // Straight away from the mother's footprint: the gradient of the distance to it.
    constexpr double h = 1e-4;
    const double x = box.x_m, y = box.y_m;
    const double gx = collision.DistanceToMother({x + h, y}, Pose2{}) -
                      collision.DistanceToMother({x - h, y}, Pose2{});
    const double gy = collision.DistanceToMother({x, y + h}, Pose2{}) -
                      collision.DistanceToMother({x, y - h}, Pose2{});
    const double norm = std::hypot(gx, gy);
    // A box centred on the footprint (no direction away from it): away from her centre.
    const double r = std::hypot(x, y);
    const double ux = norm > 0.0 ? gx / norm : (r > 0.0 ? x / r : 1.0);
    const double uy = norm > 0.0 ? gy / norm : (r > 0.0 ? y / r : 0.0);
    box.x_m = x + by_m * ux;
    box.y_m = y + by_m * uy;
  }
  return out;
}

std::vector<std::string> CheckStartPose(const WorldConfig& config, const Pose2& child_start_M) {
  std::vector<std::string> problems;
  if (!std::isfinite(child_start_M.x_m) || !std::isfinite(child_start_M.y_m) ||
      !std::isfinite(child_start_M.yaw_rad)) {
    problems.push_back("child start: X, Y and YAW must be finite numbers");
    return problems;
  }
  const MotherParts parts = BuildMotherParts(config.world);
  const CollisionModel collision(config.world, parts);
  if (collision.OverlapsMother(child_start_M, Pose2{})) {
    problems.push_back(
        "child start: the child's footprint at (" + std::to_string(child_start_M.x_m) + ", " +
        std::to_string(child_start_M.y_m) + ") m overlaps the mother or her station");
  }
  const ContactPart contact = collision.FirstContact(child_start_M, Pose2{});
  if (contact == ContactPart::kRoomWall) {
    problems.push_back("child start: outside the room (half size " +
                       std::to_string(config.world.room.half_size_m) + " m)");
  } else if (contact == ContactPart::kClutter) {
    problems.push_back("child start: the child's footprint overlaps a clutter box");
  }
  return problems;
}

namespace {

// The platform's sensors as both robots read them.
robot::PlatformReading PlatformOf(const RobotSensors& sensors, bool undock_requested) {
  robot::PlatformReading r;
  r.position = sensors.platform_position;
  r.raised = sensors.platform_raised;
  r.lowered = sensors.platform_lowered;
  r.child_on_platform = sensors.on_platform;
  r.undock_request = undock_requested;
  return r;
}

}  // namespace

robot::RobotConfig SimulatedRobotConfig(const WorldConfig& config, const DockingWorld& world) {
  robot::RobotConfig r = config.robot();
  // The run's limit is the child's whole-task timeout, so that it ends the task itself
  // (failed, zero velocity) and tells the mother, rather than being cut off mid-motion.
  r.max_task_time_s = world.max_time_s();
  // The profile's pipeline: the command at frame k acts on the image of frame k - latency.
  r.pipeline_latency_frames = world.profile().latency_frames;
  return r;
}

namespace {

// What the child had and did, step by step, for robot/child_replay.hpp: its frames as
// raw files, its inputs and outputs as lines, its configuration once.
class ChildReplayRecorder {
 public:
  ChildReplayRecorder(const std::string& dir, const robot::RobotConfig& config,
                      const control::Calibration& calibration, control::DockingMode mode)
      : dir_(dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir_ / "frames", ec);
    if (ec) throw std::runtime_error(dir + ": cannot create (" + ec.message() + ")");
    robot::ReplayRobot robot;
    robot.config = config;
    robot.calibration = calibration;
    robot.mode = mode;
    robot.frame_format = vision::PixelFormat::kBgr888;
    const std::string text = robot::FormatReplayRobot(robot);
    File(dir_ / "robot.txt").Write(text.data(), text.size());
    inputs_ = File(dir_ / "inputs.txt");
    outputs_ = File(dir_ / "outputs.txt");
  }

  void Step(const robot::ChildInputs& in, const vision::ImageView& frame,
            const robot::ChildOutputs& out, control::ChildState state) {
    char name[32];
    std::snprintf(name, sizeof name, "%06u.raw", step_);
    File f(dir_ / "frames" / name);
    for (int v = 0; v < frame.height_px; ++v) {
      f.Write(frame.Row(v), static_cast<std::size_t>(frame.width_px) * 3);
    }
    char line[2048];
    int n = robot::FormatReplayInputs(line, sizeof line, step_, true, in);
    if (n < 0) throw std::runtime_error("replay: an input line longer than 2 KiB");
    inputs_.Write(line, static_cast<std::size_t>(n));
    n = robot::FormatReplayOutputs(line, sizeof line, step_, out, state);
    outputs_.Write(line, static_cast<std::size_t>(n));
    ++step_;
  }

 private:
  // A file written whole or the run fails naming it.
  class File {
   public:
    File() = default;
    explicit File(const std::filesystem::path& path)
        : path_(path.string()), f_(std::fopen(path_.c_str(), "wb")) {
      if (f_ == nullptr) throw std::runtime_error(path_ + ": cannot write");
    }
    File(File&& o) noexcept : path_(std::move(o.path_)), f_(o.f_) { o.f_ = nullptr; }
    File& operator=(File&& o) noexcept {
      std::swap(path_, o.path_);
      std::swap(f_, o.f_);
      return *this;
    }
    ~File() {
      if (f_ != nullptr) std::fclose(f_);
    }
    void Write(const void* data, std::size_t size) {
      if (std::fwrite(data, 1, size, f_) != size) throw std::runtime_error(path_ + ": write error");
    }

   private:
    std::string path_;
    std::FILE* f_ = nullptr;
  };

  std::filesystem::path dir_;
  File inputs_, outputs_;
  std::uint32_t step_ = 0;
};

// The two robots of one run in the simulator's loop: the same ChildRobot and MotherRobot
// as their processes run, on the simulator's clocks, the features over the lossy link.
class SimulatedTeam {
 public:
  SimulatedTeam(const WorldConfig& config, const control::Calibration& calibration,
                const RunOptions& options, DockingWorld& world, RunRecord* record)
      : world_(world),
        robot_config_(SimulatedRobotConfig(config, world)),
        child_(robot_config_, calibration, options.mode),
        mother_(robot_config_, calibration, options.mode),
        link_(world.profile().link_loss, world.profile().link_delay_min_ms / 1000.0,
              world.profile().link_delay_max_ms / 1000.0, util::MixSeed(options.seed, kLinkStream)),
        status_link_(world.profile().link_loss, world.profile().link_delay_min_ms / 1000.0,
                     world.profile().link_delay_max_ms / 1000.0,
                     util::MixSeed(options.seed, kStatusLinkStream)) {
    if (record) recorder_.emplace(config, *record);
    if (!options.replay_dir.empty()) {
      replay_.emplace(options.replay_dir, robot_config_, calibration, options.mode);
    }
  }

  // One control step of both robots on this step's frame and sensors. True when the run is
  // over (judged, or a contact).
  bool Step(const FrameObserver& observer) {
    world_.ApplyInterferences();
    const double t_s = world_.time_s();
    const cv::Mat& image = world_.RenderCamera();
    const RobotSensors sensors = world_.Sensors();
    const robot::PlatformReading platform = PlatformOf(sensors, world_.undock_requested());
    const robot::ChildOutputs child = StepChild(t_s, image, sensors, platform);
    const robot::MotherOutputs mother = StepMother(t_s, platform);
    if (recorder_) {
      recorder_->Step(t_s, world_, child.command, mother.omega_radps, sensors.platform_raised,
                      child_.task().state, mother_.task().state);
    }
    if (observer) {
      FrameView view{t_s,
                     world_.frame(),
                     image,
                     world_.X_WK(),
                     world_.X_WM(),
                     child_.task().state,
                     mother_.task().state,
                     child.measured.found,
                     {}};
      if (child.frame == robot::FrameUse::kActed) {
        const vision::Detector& detector = child_.perception().detector();
        view.seen = {&child.detection, &detector.border_points(),
                     &detector.vertical_border_points(), child.measured.kh};
      }
      observer(view);
    }
    RobotReports reports;
    reports.child = child_.task().state;
    reports.child_failure = child_.task().failure;
    reports.child_cause = child.transition.cause;
    reports.mother = mother_.task().state;
    reports.mother_cause = mother.transition.cause;
    return world_.Judge(reports) ||
           world_.Advance(child.command, mother.omega_radps, mother.platform);
  }

  // The robots' own counts, into the run's summary.
  void Summarise(RunSummary& summary) const {
    summary.c4_events = child_.task().c4_events;
    summary.retries = child_.task().retries;
    summary.link = link_.stats();
    summary.mother_messages_counted = true;
    summary.mother_superseded = superseded_;
    summary.mother_messages = mother_.message_counts();
  }

 private:
  // The child on this frame (its clocks are the simulator's); its features and state go
  // to the mother over the link.
  robot::ChildOutputs StepChild(double t_s, const cv::Mat& image, const RobotSensors& sensors,
                                const robot::PlatformReading& platform) {
    const vision::ImageView view =
        vision::ImageView::Packed(image.data, image.cols, image.rows, vision::PixelFormat::kBgr888);
    robot::ChildInputs in;
    in.frame = &view;
    in.frame_stamp_s = in.stamp_clock_s = in.steady_s = t_s;
    in.dt_s = world_.dt_s();
    in.odometry = {sensors.odometry_distance_m, sensors.odometry_yaw_rad};
    in.platform = platform;
    in.proximity = world_.ChildProximity();
    status_link_.Deliver(t_s, [&](const control::MotherStatus& s) {
      status_heard_ = true;
      status_ = s;
    });
    in.status_heard = status_heard_;
    in.status = status_;
    const robot::ChildOutputs out = child_.Step(in);
    if (replay_) replay_->Step(in, view, out, child_.task().state);
    RunSummary& summary = world_.summary();
    ++summary.frames;
    if (out.measured.found) ++summary.frames_found;
    if (recorder_) {
      recorder_->Features(t_s, world_.frame(), world_.TrueBenchmarkPose(), out.detection,
                          out.measured);
    }
    if (out.transitioned) {
      if (recorder_) recorder_->Transition(t_s, "child", out.transition);
      if (out.transition.to == control::ChildState::kDirected) world_.RecordDirectedEntry();
    }
    link_.Send(t_s, out.message);
    return out;
  }

  // The mother on the last message to arrive.
  robot::MotherOutputs StepMother(double t_s, const robot::PlatformReading& platform) {
    robot::MotherInputs in;
    link_.Deliver(t_s, [&](const control::FeatureMessage& m) {
      // Her robot takes one message a step, as her DDS inbox keeps only the newest.
      if (in.message_arrived) ++superseded_;
      in.message_arrived = true;
      in.message = m;
      in.message_arrival_steady_s = t_s;
    });
    in.stamp_clock_s = in.steady_s = t_s;
    in.dt_s = world_.dt_s();
    in.platform = platform;
    in.proximity = world_.MotherProximity();
    in.docking_requested = true;  // the world starts both robots at t = 0
    const robot::MotherOutputs out = mother_.Step(in);
    status_link_.Send(t_s, out.status);
    if (out.transitioned && recorder_) recorder_->Transition(t_s, "mother", out.transition);
    return out;
  }

  DockingWorld& world_;
  robot::RobotConfig robot_config_;
  robot::ChildRobot child_;
  robot::MotherRobot mother_;
  LossyLink<control::FeatureMessage> link_;
  LossyLink<control::MotherStatus> status_link_;
  std::uint64_t superseded_ = 0;  // delivered, then overwritten by a later one in the same step
  bool status_heard_ = false;
  control::MotherStatus status_;
  std::optional<RunRecorder> recorder_;
  std::optional<ChildReplayRecorder> replay_;
};

}  // namespace

RunSummary RunDocking(const WorldConfig& config, const control::Calibration& calibration,
                      const RunOptions& options, RunRecord* record, const FrameObserver& observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  DockingWorld world(config, options, record ? &record->events : nullptr);
  SimulatedTeam team(config, calibration, options, world, record);
  while (!team.Step(observer)) {
  }
  RunSummary& summary = world.summary();
  team.Summarise(summary);
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace mdock::sim
