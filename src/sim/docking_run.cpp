#include "mdock/sim/docking_run.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/diff_drive.hpp"
#include "mdock/util/random.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/image_view.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::sim {

namespace {

using util::kPi;
constexpr double kDegToRad = util::kRadPerDeg;

// Independent random streams of one trial, so that e.g. a longer run does not change the
// draws of the trial's constants.
enum Stream : std::uint64_t {
  kTrialConstants = 1,
  kChildWheels = 2,
  kMotherWheels = 3,
  kLink = 4,
  kPixelNoise = 1000,
};

struct TrialDraws {
  Photometry photometry;
  CameraMountError mount;
  double child_bias_left = 0, child_bias_right = 0;
  double mother_bias_left = 0, mother_bias_right = 0;
};

TrialDraws DrawTrial(const NoiseProfile& p, std::uint64_t seed) {
  util::Random r(util::MixSeed(seed, kTrialConstants));
  TrialDraws d;
  d.photometry.gain = r.Uniform(p.gain_min, p.gain_max);
  d.photometry.cast_r = r.Uniform(1.0 - p.colour_cast, 1.0 + p.colour_cast);
  d.photometry.cast_g = r.Uniform(1.0 - p.colour_cast, 1.0 + p.colour_cast);
  d.photometry.cast_b = r.Uniform(1.0 - p.colour_cast, 1.0 + p.colour_cast);
  d.photometry.blur_sigma_px = r.Uniform(0.0, p.blur_max_px);
  d.photometry.noise_sigma = p.pixel_noise_sigma;
  const double a = p.mount_angle_error_deg * kDegToRad;
  const double o = p.mount_offset_error_mm / 1000.0;
  d.mount.yaw_rad = r.Uniform(-a, a);
  d.mount.pitch_rad = r.Uniform(-a, a);
  d.mount.roll_rad = r.Uniform(-a, a);
  d.mount.lateral_m = r.Uniform(-o, o);
  d.mount.forward_m = r.Uniform(-o, o);
  d.mount.vertical_m = r.Uniform(-o, o);
  d.child_bias_left = r.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
  d.child_bias_right = r.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
  d.mother_bias_left = r.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
  d.mother_bias_right = r.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
  return d;
}

// The mother's turn on the spot, with her limits and her wheels' errors.
struct MotherDrive {
  double yaw_rad = 0.0;
  double omega_radps = 0.0;          // set-point, accel-limited
  double omega_actual_radps = 0.0;
};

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
  const auto profile_it = config.profiles.find(options.profile);
  if (profile_it == config.profiles.end()) {
    throw std::invalid_argument("unknown profile '" + options.profile + "'");
  }
  const NoiseProfile& profile = profile_it->second;
  const WorldSpec& world = config.world;
  const MotherParts parts = BuildMotherParts(world);
  const CollisionModel collision(world, parts);
  const geometry::CameraIntrinsics intrinsics = config.system.intrinsics();
  const double tilt_rad = config.system.camera.tilt_deg * kDegToRad;
  const geometry::CameraMount mount = NominalMount(world, tilt_rad);
  const double max_time_s = options.max_time_s > 0 ? options.max_time_s : config.simulation.max_time_s;
  TaskParams params = MakeTaskParams(config, calibration, options.mode);
  // The run's limit is the child's whole-task timeout, so that it ends the task itself
  // (failed, zero velocity) and tells the mother, rather than being cut off mid-motion.
  params.child.timeouts.total_s = max_time_s;
  const TrialDraws draws = DrawTrial(profile, options.seed);

  const double dt_s = 1.0 / config.simulation.camera_rate_hz;
  const int substeps = config.simulation.physics_substeps;
  const double sub_dt_s = dt_s / substeps;

  DriveLimits child_limits;
  child_limits.max_speed_mps = world.child.max_speed_mps;
  child_limits.max_accel_mps2 = world.child.max_accel_mps2;
  child_limits.max_angular_speed_radps = world.child.max_angular_speed_radps;
  child_limits.max_angular_accel_radps2 = world.child.max_angular_accel_radps2;
  child_limits.wheel_base_m = world.child.wheel_base_m;

  CameraRenderer renderer(world, intrinsics);
  vision::Detector detector(config.system.detector, vision::DetectorImpl::kFast);
  vision::Detection previous;
  bool have_previous = false;
  cv::Mat image;

  LossyLink<control::FeatureMessage> link(profile.link_loss, profile.link_delay_min_ms / 1000.0,
                                          profile.link_delay_max_ms / 1000.0,
                                          util::MixSeed(options.seed, kLink));
  util::Random child_wheel_noise(util::MixSeed(options.seed, kChildWheels));
  util::Random mother_wheel_noise(util::MixSeed(options.seed, kMotherWheels));

  DriveState child;
  child.X_WB = options.child_start_M;  // W is the mother's frame at t = 0
  MotherDrive mother;
  control::ChildTaskState child_task;
  control::MotherTaskState mother_task;
  control::FeatureMessage latest_message;
  bool have_message = false;

  // Frames captured but not yet acted on (latency).
  std::deque<std::pair<double, control::Features>> pipeline;
  double odometry_distance_m = 0.0;
  double odometry_yaw_rad = 0.0;
  double platform_position = 0.0;  // 0 down .. 1 raised
  int platform_direction = 0;
  std::size_t next_interference = 0;

  RunSummary summary;
  summary.gain = draws.photometry.gain;
  summary.cast_r = draws.photometry.cast_r;
  summary.cast_g = draws.photometry.cast_g;
  summary.cast_b = draws.photometry.cast_b;
  summary.blur_sigma_px = draws.photometry.blur_sigma_px;

  auto log_event = [&](double t, const char* robot, const std::string& from, const std::string& to,
                       const std::string& cause) {
    if (record) record->events.push_back({t, robot, from, to, cause});
  };

  double t_s = 0.0;
  std::uint32_t frame = 0;
  bool finished = false;
  bool ended = false;  // the task ended (failed); draining until both robots stand still
  bool undock_requested = false;
  while (!finished) {
    // Experiment II: moved by hand.
    while (next_interference < options.interferences.size() &&
           options.interferences[next_interference].at_time_s <= t_s) {
      child.X_WB = options.interferences[next_interference].child_pose_W;
      child.v_mps = child.omega_radps = 0.0;
      log_event(t_s, "world", "", "", "interference: child moved by hand");
      ++next_interference;
    }
    const Pose2 X_WM{0.0, 0.0, mother.yaw_rad};

    // Capture and extract.
    const Eigen::Isometry3d X_WC = ChildCameraPose(world.child, tilt_rad, child.X_WB, draws.mount);
    renderer.Render(X_WC, X_WM, draws.photometry, util::MixSeed(options.seed, kPixelNoise + frame),
                    image);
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
      const geometry::BenchmarkPose truth = TrueBenchmarkPose(world, parts, child.X_WB, X_WM);
      const geometry::PredictedFeatures model =
          geometry::PredictFeatures(intrinsics, mount, truth, world.benchmark.width_m);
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

    // The platform's sensor: the child rests wholly on it.
    const bool on_platform = collision.OnPlatform(child.X_WB, X_WM) &&
                             std::abs(child.v_actual_mps) < 1e-3;
    const bool platform_raised = platform_position >= 1.0;
    const bool platform_lowered = platform_position <= 0.0;

    // The child.
    control::ChildInputs child_in;
    child_in.features = acting;
    child_in.dt_s = dt_s;
    child_in.odometry_distance_m = odometry_distance_m;
    child_in.odometry_yaw_rad = odometry_yaw_rad;
    child_in.on_platform = on_platform;
    child_in.platform_raised = platform_raised;
    child_in.platform_lowered = platform_lowered;
    child_in.undock_request = undock_requested;
    const control::ChildStep child_step = control::StepChild(params.child, child_task, child_in);
    if (child_step.transitioned) {
      log_event(t_s, "child", control::ToString(child_step.transition.from),
                control::ToString(child_step.transition.to), child_step.transition.cause);
      if (child_step.transition.to == control::ChildState::kDirected && !summary.entered_directed) {
        // Eq. 8's dxe and dalpha, from the truth, when the child commits to drive in.
        const geometry::BenchmarkPose truth = TrueBenchmarkPose(world, parts, child.X_WB, X_WM);
        summary.entered_directed = true;
        summary.entry_time_s = t_s;
        summary.final_dxe_cm = truth.xe_m * 100.0;
        summary.final_dalpha_deg = (truth.alpha_rad - kPi / 2.0) / kDegToRad;
        const Pose2 X_MK = Compose(Inverse(X_WM), child.X_WB);
        summary.entry_axis_offset_cm = (X_MK.y_m - parts.ih_y_m) * 100.0;
        summary.entry_heading_error_deg = WrapAngle(X_MK.yaw_rad) / kDegToRad;
      }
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
    mother_in.child_on_platform = on_platform;
    mother_in.platform_raised = platform_raised;
    mother_in.platform_lowered = platform_lowered;
    mother_in.undock_request = undock_requested;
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
      row.X_WK = child.X_WB;
      row.mother_yaw_rad = mother.yaw_rad;
      row.child_v_mps = child_step.command.v_mps;
      row.child_omega_radps = child_step.command.omega_radps;
      row.mother_omega_radps = mother_step.command.omega_radps;
      row.platform_raised = platform_raised;
      record->trajectory.push_back(row);
    }
    if (observer) {
      observer(FrameView{t_s, frame, image, child.X_WB, X_WM, child_task.state, mother_task.state,
                         measured.found});
    }

    // Ends. Docked (or undocked) ends the run. A failure of either machine ends the task;
    // the run goes on for up to kStopDrainS so that the other robot stops by its own logic
    // (from the failed state it receives): every exit commands zero velocity.
    constexpr double kStopDrainS = 2.0;
    const bool docked = child_task.state == control::ChildState::kDocked &&
                        mother_task.state == control::MotherState::kHolding;
    if (docked && options.undock && !undock_requested) {
      undock_requested = true;
      log_event(t_s, "world", "", "", "undock requested");
    }
    if (!ended) {
      if ((docked && !options.undock) || child_task.state == control::ChildState::kUndocked) {
        summary.success = true;
        summary.failure = "none";
        summary.time_s = t_s;
        finished = true;
      } else if (child_task.state == control::ChildState::kFailed) {
        summary.failure = control::ToString(child_task.failure);
        summary.failure_detail = child_step.transition.cause;
        ended = true;
      } else if (mother_task.state == control::MotherState::kFailed) {
        summary.failure = "timeout";
        summary.failure_detail = std::string("mother: ") + mother_step.transition.cause;
        ended = true;
      } else if (t_s + dt_s > max_time_s + 1e-9) {
        summary.failure = "timeout";
        summary.failure_detail = "run exceeded " + std::to_string(max_time_s) + " s";
        log_event(t_s, "world", "", "", summary.failure_detail);
        ended = true;
      }
      if (ended) summary.time_s = t_s;
    }
    if (ended && !finished) {
      const bool both_stopped = control::IsTerminal(child_task.state) &&
                                (mother_task.state == control::MotherState::kFailed ||
                                 mother_task.state == control::MotherState::kIdle ||
                                 mother_task.state == control::MotherState::kHolding);
      finished = both_stopped || t_s - summary.time_s >= kStopDrainS - 1e-9;
    }
    if (finished) break;

    // The wheels run this step's commands.
    const WheelErrors child_errors{
        draws.child_bias_left + profile.wheel_speed_noise * child_wheel_noise.Normal(),
        draws.child_bias_right + profile.wheel_speed_noise * child_wheel_noise.Normal()};
    const double mother_error_left =
        draws.mother_bias_left + profile.wheel_speed_noise * mother_wheel_noise.Normal();
    const double mother_error_right =
        draws.mother_bias_right + profile.wheel_speed_noise * mother_wheel_noise.Normal();
    odometry_distance_m = 0.0;
    odometry_yaw_rad = 0.0;
    ContactPart contact = ContactPart::kNone;
    for (int s = 0; s < substeps && contact == ContactPart::kNone; ++s) {
      child = StepDrive(child_limits, child, child_step.command.v_mps,
                        child_step.command.omega_radps, child_errors, sub_dt_s);
      odometry_distance_m += child.v_actual_mps * sub_dt_s;
      odometry_yaw_rad += child.omega_actual_radps * sub_dt_s;
      summary.child_path_m += std::abs(child.v_actual_mps) * sub_dt_s;
      // The mother turns on the spot: her wheels run +-omega b/2 with their own errors.
      double w = mother_step.command.omega_radps;
      double unused_v = 0.0;
      DriveLimits mother_limits;
      mother_limits.max_angular_speed_radps = world.mother.max_angular_speed_radps;
      mother_limits.max_angular_accel_radps2 = world.mother.max_angular_accel_radps2;
      LimitCommand(mother_limits, 0.0, mother.omega_radps, sub_dt_s, unused_v, w);
      mother.omega_radps = w;
      mother.omega_actual_radps = w * (1.0 + (mother_error_left + mother_error_right) / 2.0);
      mother.yaw_rad = WrapAngle(mother.yaw_rad + mother.omega_actual_radps * sub_dt_s);
      summary.mother_rotation_rad += std::abs(mother.omega_actual_radps) * sub_dt_s;
      contact = collision.FirstContact(child.X_WB, Pose2{0.0, 0.0, mother.yaw_rad});
    }
    // The platform moves as commanded.
    const double lift_step = config.simulation.platform_lift_time_s > 0
                                 ? dt_s / config.simulation.platform_lift_time_s
                                 : 1.0;
    if (mother_step.command.platform == control::PlatformCommand::kRaise) platform_direction = 1;
    if (mother_step.command.platform == control::PlatformCommand::kLower) platform_direction = -1;
    platform_position = std::clamp(platform_position + platform_direction * lift_step, 0.0, 1.0);

    t_s = (frame + 1) * dt_s;
    ++frame;
    // A contact ends the run at once (the judge stops both robots); the first failure is
    // the one reported.
    if (contact != ContactPart::kNone) {
      if (ended) {
        finished = true;
        continue;
      }
      summary.failure = "collision";
      summary.failure_detail = std::string("the child touched the ") + ToString(contact);
      summary.time_s = t_s;
      log_event(t_s, "world", "", "", summary.failure_detail);
      finished = true;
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
