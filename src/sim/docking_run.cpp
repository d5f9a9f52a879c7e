#include "mdock/sim/docking_run.hpp"

#include <chrono>
#include <cmath>
#include <deque>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/docking_world.hpp"
#include "mdock/util/random.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/image_view.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::sim {

namespace {

using util::kPi;
constexpr double kDegToRad = util::kRadPerDeg;

// The link's random stream of the trial (streams 1-3 and 1000 on are the world's).
constexpr std::uint64_t kLinkStream = 4;

}  // namespace

TaskParams MakeTaskParams(const WorldConfig& config, const control::Calibration& calibration,
                          control::DockingMode mode) {
  TaskParams p{config.child, config.mother};
  const double tilt_rad = config.system.camera.tilt_deg * kDegToRad;
  p.child.mode = mode;
  p.child.camera = config.system.intrinsics();
  p.child.mount = NominalMount(config.world, tilt_rad);
  p.child.tolerances = config.system.entry_tolerances();
  p.child.tolerances.seu_px = calibration.seu_px;
  p.child.calibration = calibration;
  // Directed: from the camera at de from Ih, drive until the camera is
  // directed_stop_distance_m from it: the child's front then stops short of the plate
  // with the whole child on the platform.
  const WorldSpec& w = config.world;
  const double front_to_camera_m = w.child.length_m / 2.0 - w.child.camera_forward_m;
  const double stop_distance_m = front_to_camera_m + w.benchmark.standoff_m + 0.015;
  p.child.directed_distance_m = calibration.criterion_distance_m - stop_distance_m;
  // The gate: 3 cm outside the circle the station's entrance corners sweep as the mother
  // turns (her centre is -ih_x behind Ih). The mother holds still once the child is 2 cm
  // inside it (su of a head-on view there, over seu).
  const MotherParts parts = BuildMotherParts(w);
  p.child.gains.mother_centre_behind_ih_m = -parts.ih_x_m;
  p.child.gains.child_front_half_width_m = w.child.width_m / 2.0;
  p.child.gains.gate_radius_m =
      std::hypot(parts.entrance_x_m, w.station.entrance_width_m / 2.0 + w.station.wall_thickness_m) + 0.03;
  const double gate_range_m = p.child.gains.gate_radius_m + parts.ih_x_m;
  const geometry::CameraIntrinsics camera = config.system.intrinsics();
  auto su_at = [&](double range_m) {
    return geometry::PredictFeatures(camera, p.child.mount, {0.0, range_m, kPi / 2.0},
                                     w.benchmark.width_m)
        .su_px;
  };
  p.mother.hold_su_ratio = su_at(gate_range_m - 0.02) / su_at(calibration.criterion_distance_m);
  p.mother.mode = mode;
  p.mother.seu_px = calibration.seu_px;
  return p;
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
  return {hi * c, hi * s, WrapAngle(heading_rad)};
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
    problems.push_back("child start: the child's footprint at (" + std::to_string(child_start_M.x_m) +
                       ", " + std::to_string(child_start_M.y_m) +
                       ") m overlaps the mother or her station");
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

RunSummary RunDocking(const WorldConfig& config, const control::Calibration& calibration,
                      const RunOptions& options, RunRecord* record,
                      const FrameObserver& observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  DockingWorld world(config, options, record ? &record->events : nullptr);
  const NoiseProfile& profile = world.profile();
  const WorldSpec& world_spec = config.world;
  const geometry::CameraIntrinsics intrinsics = config.system.intrinsics();
  const double tilt_rad = config.system.camera.tilt_deg * kDegToRad;
  const geometry::CameraMount mount = NominalMount(world_spec, tilt_rad);
  TaskParams params = MakeTaskParams(config, calibration, options.mode);
  // The run's limit is the child's whole-task timeout, so that it ends the task itself
  // (failed, zero velocity) and tells the mother, rather than being cut off mid-motion.
  params.child.timeouts.total_s = world.max_time_s();
  const double dt_s = world.dt_s();

  vision::Detector detector(config.system.detector, vision::DetectorImpl::kFast);
  vision::Detection previous;
  bool have_previous = false;

  LossyLink<control::FeatureMessage> link(profile.link_loss, profile.link_delay_min_ms / 1000.0,
                                          profile.link_delay_max_ms / 1000.0,
                                          util::MixSeed(options.seed, kLinkStream));
  control::ChildTaskState child_task;
  control::MotherTaskState mother_task;
  control::FeatureMessage latest_message;
  bool have_message = false;

  // Frames captured but not yet acted on (latency).
  std::deque<std::pair<double, control::Features>> pipeline;
  RunSummary& summary = world.summary();

  auto log_event = [&](double t, const char* robot, const std::string& from, const std::string& to,
                       const std::string& cause) {
    if (record) record->events.push_back({t, robot, from, to, cause});
  };

  while (true) {
    world.ApplyInterferences();
    const double t_s = world.time_s();
    const std::uint32_t frame = world.frame();

    // Capture and extract.
    const cv::Mat& image = world.RenderCamera();
    const vision::ImageView view = vision::ImageView::Packed(
        image.data, image.cols, image.rows, vision::PixelFormat::kBgr888);
    const vision::Detection detection =
        have_previous ? detector.DetectTracked(view, previous) : detector.Detect(view);
    previous = detection;
    have_previous = detection.status == vision::DetectStatus::kFound;
    const control::Features measured = control::FeaturesFromDetection(detection, intrinsics, tilt_rad);
    ++summary.frames;
    if (measured.found) ++summary.frames_found;

    if (record) {
      const geometry::BenchmarkPose truth = world.TrueBenchmarkPose();
      const geometry::PredictedFeatures model =
          geometry::PredictFeatures(intrinsics, mount, truth, world_spec.benchmark.width_m);
      FeatureRow row{};
      row.t_s = t_s;
      row.frame = frame;
      row.found = measured.found;
      row.uh_px = detection.uh_px;
      row.vh_px = detection.vh_px;
      row.kh = detection.kh;
      row.su_px = detection.su_px;
      row.ng = detection.ng;
      row.fit_rms_px = detection.fit_rms_px;
      row.true_alpha_rad = truth.alpha_rad;
      row.true_xe_m = truth.xe_m;
      row.true_ye_m = truth.ye_m;
      row.model_in_view = model.in_view;
      row.model_uh_px = model.uh_px;
      row.model_vh_px = model.vh_px;
      row.model_kh = model.kh;
      row.model_su_px = model.su_px;
      row.kh_corrected = measured.kh;
      record->features.push_back(row);
    }

    // One frame of latency (or more) between capture and the command it drives.
    pipeline.emplace_back(t_s, measured);
    control::Features acting;  // not found until the pipeline fills
    double acting_capture_s = t_s;
    if (static_cast<int>(pipeline.size()) > profile.latency_frames) {
      acting = pipeline.front().second;
      acting_capture_s = pipeline.front().first;
      pipeline.pop_front();
    }

    const RobotSensors sensors = world.Sensors();

    // The child.
    control::ChildInputs child_in;
    child_in.features = acting;
    child_in.dt_s = dt_s;
    child_in.odometry_distance_m = sensors.odometry_distance_m;
    child_in.odometry_yaw_rad = sensors.odometry_yaw_rad;
    child_in.on_platform = sensors.on_platform;
    child_in.platform_raised = sensors.platform_raised;
    child_in.platform_lowered = sensors.platform_lowered;
    child_in.undock_request = world.undock_requested();
    const control::ChildStep child_step = control::StepChild(params.child, child_task, child_in);
    if (child_step.transitioned) {
      log_event(t_s, "child", control::ToString(child_step.transition.from),
                control::ToString(child_step.transition.to), child_step.transition.cause);
      if (child_step.transition.to == control::ChildState::kDirected) world.RecordDirectedEntry();
    }
    child_task = child_step.next;

    // The features and the child's state go to the mother over the link.
    control::FeatureMessage message;
    message.seq = frame + 1;
    message.capture_time_s = acting_capture_s;
    message.features = acting;
    message.child_state = child_task.state;
    link.Send(t_s, message);

    // The mother.
    bool new_message = false;
    // The last message to arrive is handed over as received; the mother herself ignores
    // duplicates and late ones by their sequence numbers.
    link.Deliver(t_s, [&](const control::FeatureMessage& m) {
      latest_message = m;
      have_message = true;
      new_message = true;
    });
    control::MotherInputs mother_in;
    mother_in.new_message = new_message;
    mother_in.message = latest_message;
    mother_in.message_age_s = have_message ? t_s - latest_message.capture_time_s : 1e9;
    mother_in.dt_s = dt_s;
    mother_in.child_on_platform = sensors.on_platform;
    mother_in.platform_raised = sensors.platform_raised;
    mother_in.platform_lowered = sensors.platform_lowered;
    mother_in.undock_request = world.undock_requested();
    const control::MotherStep mother_step = control::StepMother(params.mother, mother_task, mother_in);
    if (mother_step.transitioned) {
      log_event(t_s, "mother", control::ToString(mother_step.transition.from),
                control::ToString(mother_step.transition.to), mother_step.transition.cause);
    }
    mother_task = mother_step.next;

    if (record) {
      record->states.push_back({t_s, child_task.state, mother_task.state});
      TrajectoryRow row{};
      row.t_s = t_s;
      row.X_WK = world.X_WK();
      row.mother_yaw_rad = world.X_WM().yaw_rad;
      row.child_v_mps = child_step.command.v_mps;
      row.child_omega_radps = child_step.command.omega_radps;
      row.mother_omega_radps = mother_step.command.omega_radps;
      row.platform_raised = sensors.platform_raised;
      record->trajectory.push_back(row);
    }
    if (observer) {
      observer(FrameView{t_s, frame, image, world.X_WK(), world.X_WM(), child_task.state,
                         mother_task.state, measured.found});
    }

    RobotReports reports;
    reports.child = child_task.state;
    reports.child_failure = child_task.failure;
    reports.child_cause = child_step.transition.cause;
    reports.mother = mother_task.state;
    reports.mother_cause = mother_step.transition.cause;
    if (world.Judge(reports)) break;
    if (world.Advance(child_step.command, mother_step.command.omega_radps,
                      mother_step.command.platform)) {
      break;
    }
  }
  summary.c4_events = child_task.c4_events;
  summary.retries = child_task.retries;
  summary.link = link.stats();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace mdock::sim
