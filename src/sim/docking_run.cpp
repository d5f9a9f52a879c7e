#include "mdock/sim/docking_run.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/robot/mother_robot.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/docking_world.hpp"
#include "mdock/sim/run_recorder.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/random.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::sim {

namespace {

using util::kPi;
constexpr double kDegToRad = util::kRadPerDeg;

// The link's random stream of the trial (streams 1-3 and 1000 on are the world's).
constexpr std::uint64_t kLinkStream = 4;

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

RunSummary RunDocking(const WorldConfig& config, const control::Calibration& calibration,
                      const RunOptions& options, RunRecord* record, const FrameObserver& observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  DockingWorld world(config, options, record ? &record->events : nullptr);
  const NoiseProfile& profile = world.profile();
  const robot::RobotConfig robot_config = SimulatedRobotConfig(config, world);
  robot::ChildRobot child(robot_config, calibration, options.mode);
  robot::MotherRobot mother(robot_config, calibration, options.mode);
  const double dt_s = world.dt_s();
  std::optional<RunRecorder> recorder;
  if (record) recorder.emplace(config, *record);

  LossyLink<control::FeatureMessage> link(profile.link_loss, profile.link_delay_min_ms / 1000.0,
                                          profile.link_delay_max_ms / 1000.0,
                                          util::MixSeed(options.seed, kLinkStream));
  RunSummary& summary = world.summary();

  while (true) {
    world.ApplyInterferences();
    const double t_s = world.time_s();
    const std::uint32_t frame = world.frame();
    const cv::Mat& image = world.RenderCamera();
    const vision::ImageView view =
        vision::ImageView::Packed(image.data, image.cols, image.rows, vision::PixelFormat::kBgr888);
    const RobotSensors sensors = world.Sensors();
    const robot::PlatformReading platform = PlatformOf(sensors, world.undock_requested());

    // The child, on this frame (its clocks are the simulator's).
    robot::ChildInputs child_in;
    child_in.frame = &view;
    child_in.frame_stamp_s = child_in.stamp_clock_s = child_in.steady_s = t_s;
    child_in.dt_s = dt_s;
    child_in.odometry = {sensors.odometry_distance_m, sensors.odometry_yaw_rad};
    child_in.platform = platform;
    const robot::ChildOutputs child_out = child.Step(child_in);
    ++summary.frames;
    if (child_out.measured.found) ++summary.frames_found;
    if (recorder)
      recorder->Features(t_s, frame, world.TrueBenchmarkPose(), child_out.detection,
                         child_out.measured);
    if (child_out.transitioned) {
      if (recorder) recorder->Transition(t_s, "child", child_out.transition);
      if (child_out.transition.to == control::ChildState::kDirected) world.RecordDirectedEntry();
    }
    // The features and the child's state go to the mother over the link.
    link.Send(t_s, child_out.message);

    // The mother, on the last message to arrive.
    robot::MotherInputs mother_in;
    link.Deliver(t_s, [&](const control::FeatureMessage& m) {
      mother_in.message_arrived = true;
      mother_in.message = m;
      mother_in.message_arrival_steady_s = t_s;
    });
    mother_in.stamp_clock_s = mother_in.steady_s = t_s;
    mother_in.dt_s = dt_s;
    mother_in.platform = platform;
    mother_in.docking_requested = true;  // the world starts both robots at t = 0
    const robot::MotherOutputs mother_out = mother.Step(mother_in);
    if (mother_out.transitioned && recorder)
      recorder->Transition(t_s, "mother", mother_out.transition);

    if (recorder) {
      recorder->Step(t_s, world, child_out.command, mother_out.omega_radps, sensors.platform_raised,
                     child.task().state, mother.task().state);
    }
    if (observer) {
      observer(FrameView{t_s, frame, image, world.X_WK(), world.X_WM(), child.task().state,
                         mother.task().state, child_out.measured.found});
    }

    RobotReports reports;
    reports.child = child.task().state;
    reports.child_failure = child.task().failure;
    reports.child_cause = child_out.transition.cause;
    reports.mother = mother.task().state;
    reports.mother_cause = mother_out.transition.cause;
    if (world.Judge(reports)) break;
    if (world.Advance(child_out.command, mother_out.omega_radps, mother_out.platform)) break;
  }
  summary.c4_events = child.task().c4_events;
  summary.retries = child.task().retries;
  summary.link = link.stats();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace mdock::sim
