#include "mdock/sim/docking_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mdock/sim/camera_pose.hpp"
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
  // 4 is the features link's, 7 the status link's (docking_run.cpp).
  kMotherRing = 5,
  kChildRing = 6,
  kChildSlip = 8,
  kMotherSlip = 9,
  kPixelNoise = 1000,
};

}  // namespace

DockingWorld::TrialDraws DockingWorld::DrawTrial(const NoiseProfile& p, std::uint64_t seed) {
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
  // Drawn last, so that the draws above do not depend on whether the profile has them.
  const double e = p.wheel_radius_error_fraction;
  d.child_radius_left = r.Uniform(-e, e);
  d.child_radius_right = r.Uniform(-e, e);
  d.mother_radius_left = r.Uniform(-e, e);
  d.mother_radius_right = r.Uniform(-e, e);
  return d;
}

DockingWorld::DockingWorld(const WorldConfig& config, const RunOptions& options,
                           std::vector<EventRow>* events)
    : config_(config),
      options_(options),
      profile_(config.Profile(options.profile)),
      events_(events),
      parts_(BuildMotherParts(config.world)),
      collision_(config.world, parts_),
      tilt_rad_(config.system.camera.tilt_deg * kDegToRad),
      mount_(NominalMount(config.world, tilt_rad_)),
      max_time_s_(options.max_time_s > 0 ? options.max_time_s : config.simulation.max_time_s),
      dt_s_(1.0 / config.simulation.camera_rate_hz),
      draws_(DrawTrial(profile_, options.seed)),
      child_limits_(ChildDriveLimits(config.world.child)),
      mother_limits_(MotherTurnLimits(config.world.mother)),
      renderer_(config.world, config.system.intrinsics()),
      child_wheel_noise_(util::MixSeed(options.seed, kChildWheels)),
      mother_wheel_noise_(util::MixSeed(options.seed, kMotherWheels)),
      child_wheel_slip_(util::MixSeed(options.seed, kChildSlip)),
      mother_wheel_slip_(util::MixSeed(options.seed, kMotherSlip)),
      mother_ring_noise_(util::MixSeed(options.seed, kMotherRing)),
      child_ring_noise_(util::MixSeed(options.seed, kChildRing)),
      clutter_W_(config.world.room.ClutterBoxes()) {
  child_.X_WB = options.child_start_M;  // W is the mother's frame at t = 0
  summary_.gain = draws_.photometry.gain;
  summary_.cast_r = draws_.photometry.cast_r;
  summary_.cast_g = draws_.photometry.cast_g;
  summary_.cast_b = draws_.photometry.cast_b;
  summary_.blur_sigma_px = draws_.photometry.blur_sigma_px;
}

void DockingWorld::LogEvent(const std::string& cause) {
  if (events_) events_->push_back({t_s_, "world", "", "", cause});
}

void DockingWorld::ApplyInterferences() {
  while (next_interference_ < options_.interferences.size() &&
         options_.interferences[next_interference_].at_time_s <= t_s_) {
    child_.X_WB = options_.interferences[next_interference_].child_pose_W;
    child_.v_mps = child_.omega_radps = 0.0;
    LogEvent("interference: child moved by hand");
    ++next_interference_;
  }
}

const cv::Mat& DockingWorld::RenderCamera() {
  const Eigen::Isometry3d X_WC =
      ChildCameraPose(config_.world.child, tilt_rad_, child_.X_WB, draws_.mount);
  renderer_.Render(X_WC, X_WM(), draws_.photometry,
                   util::MixSeed(options_.seed, kPixelNoise + frame_), image_);
  return image_;
}

geometry::BenchmarkPose DockingWorld::TrueBenchmarkPose() const {
  return sim::TrueBenchmarkPose(config_.world, parts_, child_.X_WB, X_WM());
}

RobotSensors DockingWorld::Sensors() const {
  RobotSensors s;
  s.odometry_distance_m = odometry_distance_m_;
  s.odometry_yaw_rad = odometry_yaw_rad_;
  s.on_platform =
      collision_.OnPlatform(child_.X_WB, X_WM()) && std::abs(child_.v_actual_mps) < 1e-3;
  s.platform_raised = platform_position_ >= 1.0;
  s.platform_lowered = platform_position_ <= 0.0;
  s.platform_position = platform_position_;
  return s;
}

robot::RangeScan DockingWorld::MotherProximity() {
  return MotherRingScan(config_.world.mother.proximity, X_WM(), config_.world.child, {child_.X_WB},
                        mother_ring_noise_);
}

robot::RangeScan DockingWorld::ChildProximity() {
  return ChildRingScan(config_.world.child.proximity, config_.world.child, 0, {child_.X_WB}, parts_,
                       X_WM(), clutter_W_, config_.world.room.half_size_m, child_ring_noise_);
}

void DockingWorld::RecordDirectedEntry() {
  if (summary_.entered_directed) return;
  const geometry::BenchmarkPose truth = TrueBenchmarkPose();
  summary_.entered_directed = true;
  summary_.entry_time_s = t_s_;
  summary_.final_dxe_cm = truth.xe_m * 100.0;
  summary_.final_dalpha_deg = (truth.alpha_rad - kPi / 2.0) / kDegToRad;
  const Pose2 X_MK = Compose(Inverse(X_WM()), child_.X_WB);
  summary_.entry_axis_offset_cm = (X_MK.y_m - parts_.ih_y_m) * 100.0;
  summary_.entry_heading_error_deg = util::WrapToPi(X_MK.yaw_rad) / kDegToRad;
}

bool DockingWorld::Judge(const RobotReports& reports) {
  if (finished_) return true;
  constexpr double kStopDrainS = 2.0;
  const bool docked = reports.child == control::ChildState::kDocked &&
                      reports.mother == control::MotherState::kHolding;
  if (docked && options_.undock && !undock_requested_) {
    undock_requested_ = true;
    LogEvent("undock requested");
  }
  if (!ended_) {
    if ((docked && !options_.undock) || reports.child == control::ChildState::kUndocked) {
      summary_.success = true;
      summary_.failure = RunFailure::kNone;
      summary_.time_s = t_s_;
      finished_ = true;
    } else if (reports.child == control::ChildState::kFailed) {
      summary_.failure = RunFailureOf(reports.child_failure);
      summary_.failure_detail = reports.child_cause;
      ended_ = true;
    } else if (reports.mother == control::MotherState::kFailed) {
      summary_.failure = RunFailure::kTimeout;
      summary_.failure_detail = "mother: " + reports.mother_cause;
      ended_ = true;
    } else if (t_s_ + dt_s_ > max_time_s_ + 1e-9) {
      summary_.failure = RunFailure::kTimeout;
      summary_.failure_detail = "run exceeded " + std::to_string(max_time_s_) + " s";
      LogEvent(summary_.failure_detail);
      ended_ = true;
    }
    if (ended_) summary_.time_s = t_s_;
  }
  if (ended_ && !finished_) {
    const bool both_stopped =
        control::IsTerminal(reports.child) && (reports.mother == control::MotherState::kFailed ||
                                               reports.mother == control::MotherState::kIdle ||
                                               reports.mother == control::MotherState::kHolding);
    finished_ = both_stopped || t_s_ - summary_.time_s >= kStopDrainS - 1e-9;
  }
  return finished_;
}

bool DockingWorld::Advance(const control::ChildCommand& child, double mother_omega_radps,
                           control::PlatformCommand platform) {
  if (finished_) return true;
  const int substeps = config_.simulation.physics_substeps;
  const double sub_dt_s = dt_s_ / substeps;
  const WheelErrors child_errors =
      DrawWheelErrors(profile_,
                      {draws_.child_bias_left, draws_.child_bias_right, draws_.child_radius_left,
                       draws_.child_radius_right},
                      child_wheel_noise_, child_wheel_slip_);
  const WheelErrors mother_errors =
      DrawWheelErrors(profile_,
                      {draws_.mother_bias_left, draws_.mother_bias_right, draws_.mother_radius_left,
                       draws_.mother_radius_right},
                      mother_wheel_noise_, mother_wheel_slip_);
  // She turns on the spot: her wheels run -+omega b/2 with their own errors.
  const double mother_gain =
      TurnOnTheSpotEncoderGain(mother_errors) * TurnOnTheSpotGroundGain(mother_errors);
  odometry_distance_m_ = 0.0;
  odometry_yaw_rad_ = 0.0;
  ContactPart contact = ContactPart::kNone;
  for (int s = 0; s < substeps && contact == ContactPart::kNone; ++s) {
    child_ =
        StepDrive(child_limits_, child_, child.v_mps, child.omega_radps, child_errors, sub_dt_s);
    // The encoders: the wheels' turn at the nominal radius, blind to slip and radius errors.
    odometry_distance_m_ += child_.v_encoder_mps * sub_dt_s;
    odometry_yaw_rad_ += child_.omega_encoder_radps * sub_dt_s;
    summary_.child_path_m += std::abs(child_.v_actual_mps) * sub_dt_s;
    double w = mother_omega_radps;
    double unused_v = 0.0;
    LimitCommand(mother_limits_, 0.0, mother_.omega_radps, sub_dt_s, unused_v, w);
    mother_.omega_radps = w;
    mother_.omega_actual_radps = w * mother_gain;
    mother_.yaw_rad = util::WrapToPi(mother_.yaw_rad + mother_.omega_actual_radps * sub_dt_s);
    summary_.mother_rotation_rad += std::abs(mother_.omega_actual_radps) * sub_dt_s;
    contact = collision_.FirstContact(child_.X_WB, X_WM());
  }
  // The platform moves as commanded.
  const double lift_step = config_.simulation.platform_lift_time_s > 0
                               ? dt_s_ / config_.simulation.platform_lift_time_s
                               : 1.0;
  // It keeps going the way it was last sent until it reaches its end.
  if (platform == control::PlatformCommand::kRaise) platform_motion_ = PlatformMotion::kUp;
  if (platform == control::PlatformCommand::kLower) platform_motion_ = PlatformMotion::kDown;
  platform_position_ =
      std::clamp(platform_position_ + static_cast<int>(platform_motion_) * lift_step, 0.0, 1.0);

  ++frame_;
  t_s_ = frame_ * dt_s_;
  // A contact ends the run at once (the judge stops both robots); the first failure is the
  // one reported.
  if (contact != ContactPart::kNone) {
    finished_ = true;
    if (!ended_) {
      summary_.failure = RunFailure::kCollision;
      summary_.failure_detail = std::string("the child touched the ") + ToString(contact);
      summary_.time_s = t_s_;
      LogEvent(summary_.failure_detail);
    }
  }
  return finished_;
}

}  // namespace mdock::sim
