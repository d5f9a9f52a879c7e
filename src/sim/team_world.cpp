#include "mdock/sim/team_world.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/diff_drive.hpp"
#include "mdock/sim/proximity.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/random.hpp"

namespace mdock::sim {

namespace {

using control::ChildJob;
using control::kMaxTeamChildren;

// Random streams of a team mission: the trial's constants and the mother's, then a block
// per child (so that adding a child does not change another's draws). The robots' links,
// where the caller simulates them, draw from ChildStream(id, 3) and (id, 4); its wheels'
// slip from (id, 5).
enum Stream : std::uint64_t {
  kTrialConstants = 1,
  kMotherWheels = 3,
  kMotherRing = 5,
  kMotherSlip = 9,
  kPixelNoiseBase = 1u << 20,  // + (id << 24) + frame
};

bool TouchesAnother(const CollisionModel& collision, const std::vector<Pose2>& poses, std::size_t i,
                    const std::vector<bool>& present) {
  for (std::size_t j = 0; j < poses.size(); ++j) {
    if (j != i && present[j] && collision.ChildrenTouch(poses[i], poses[j])) return true;
  }
  return false;
}

double MissionMaxTime(const WorldConfig& config, const TeamOptions& options) {
  int jobs = 0;
  for (int i = 0; i < kMaxTeamChildren; ++i) {
    jobs += ((options.mission.retrieve_mask | options.mission.deploy_mask) >> i) & 1u;
  }
  return options.max_time_s > 0 ? options.max_time_s
                                : config.simulation.max_time_s * std::max(1, jobs);
}

enum class Where : std::uint8_t { kFloor, kCapsule };

struct WorldChild {
  TeamChildStart start;
  DriveState drive;
  Where where = Where::kFloor;
  bool carried = false;  // put on the platform by the station, not yet released
  bool active = true;    // its robot runs (the sequential baseline holds the later ones)
  CameraMountError mount;
  double bias_left = 0.0, bias_right = 0.0;
  double radius_left = 0.0, radius_right = 0.0;  // true radius / nominal - 1
  util::Random wheel_noise{0}, ring_noise{0}, wheel_slip{0};
  double odometry_distance_m = 0.0, odometry_yaw_rad = 0.0;
  double path_m = 0.0;
  bool entered_directed = false;
  double final_dxe_cm = 0.0, final_dalpha_deg = 0.0;
  bool collided = false;
  std::string collision_detail;
  control::ParkTarget park;  // latched from her release
  cv::Mat image;
  control::ChildCommand command;  // this step's, for the trajectory
};

}  // namespace

std::uint64_t TeamChildStream(std::uint32_t id, int k) { return 100u + 16u * id + k; }

robot::RobotConfig TeamRobotConfig(const WorldConfig& config, const TeamOptions& options,
                                   double max_time_s) {
  robot::RobotConfig rc = config.robot();
  rc.max_task_time_s = max_time_s;
  rc.pipeline_latency_frames = config.Profile(options.profile).latency_frames;
  return rc;
}

struct TeamWorld::Impl {
  Impl(const WorldConfig& config, const TeamOptions& options, TeamRecord* record)
      : config_(config),
        options_(options),
        profile_(config.Profile(options.profile)),
        record_(record),
        parts_(BuildMotherParts(config.world)),
        collision_(config.world, parts_),
        clutter_W_(config.world.room.ClutterBoxes()),
        tilt_rad_(config.system.camera.tilt_deg * util::kRadPerDeg),
        dt_s_(1.0 / config.simulation.camera_rate_hz),
        child_limits_(ChildDriveLimits(config.world.child)),
        mother_limits_(MotherTurnLimits(config.world.mother)),
        max_time_s_(MissionMaxTime(config, options)),
        renderer_(config.world, config.system.intrinsics(),
                  std::vector<Box>(options.children.size(), ChildBox(config))),
        mother_wheel_noise_(util::MixSeed(options.seed, kMotherWheels)),
        mother_wheel_slip_(util::MixSeed(options.seed, kMotherSlip)),
        mother_ring_noise_(util::MixSeed(options.seed, kMotherRing)),
        children_(options.children.size()) {
    mother_yaw_rad_ = options.mother_yaw_rad;
    mother_encoder_yaw_rad_ = options.mother_yaw_rad;
    start_yaw_rad_ = options.mother_yaw_rad;
    for (std::size_t i = 0; i < options.children.size(); ++i) {
      WorldChild& c = children_[i];
      c.start = options.children[i];
      if (c.start.capsule >= 0) {
        c.where = Where::kCapsule;
        capsule_child_[c.start.capsule] = c.start.id;
      }
      c.drive.X_WB = Compose(X_WM(), c.start.start_M);
      c.active = !options.sequential || i == 0;
    }
    DrawTrial();
  }

  static Box ChildBox(const WorldConfig& config) {
    Box b = ChildFootprintBox(config.world.child);
    b.colour = config.world.child.colour;
    return b;
  }
  Pose2 X_WM() const { return {0.0, 0.0, mother_yaw_rad_}; }
  bool PlatformAtTarget() const { return std::abs(platform_position_ - platform_target_) < 1e-9; }

  void DrawTrial();
  std::vector<Pose2> Poses() const;
  std::vector<bool> OnFloor() const;
  robot::PlatformReading PlatformFor(const WorldChild& c) const;
  TeamChildSensors SenseChild(std::size_t i);
  TeamMotherSensors SenseMother();
  void Activate(const control::StationTaskState& st);
  void Transfer(const TeamStepInputs& in);
  void Advance(const TeamMotherCommand& mother);
  bool Judge(const control::StationTaskState& st);
  bool EndStep(const TeamStepInputs& in, const TeamFrameObserver& observer);
  TeamSummary Summarise(const control::StationTaskState& st,
                        const std::vector<TeamChildReport>& reports) const;
  void RecordState(std::uint32_t id, const std::string& state) {
    if (record_) record_->states.push_back({t_s_, id, state});
  }
  void Event(const std::string& robot, const std::string& from, const std::string& to,
             const std::string& cause) {
    if (record_) record_->events.push_back({t_s_, robot, from, to, cause});
  }

  const WorldConfig& config_;
  const TeamOptions& options_;
  const NoiseProfile& profile_;
  TeamRecord* record_;
  MotherParts parts_;
  CollisionModel collision_;
  std::vector<Box> clutter_W_;
  double tilt_rad_;
  double dt_s_;
  DriveLimits child_limits_, mother_limits_;
  double max_time_s_;
  CameraRenderer renderer_;
  Photometry photometry_;
  double mother_bias_left_ = 0.0, mother_bias_right_ = 0.0;
  double mother_radius_left_ = 0.0, mother_radius_right_ = 0.0;
  util::Random mother_wheel_noise_;
  util::Random mother_wheel_slip_;
  util::Random mother_ring_noise_;
  std::vector<WorldChild> children_;                                  // in the options' order
  std::array<std::uint32_t, control::kMaxCapsules> capsule_child_{};  // as the world has them
  double mother_yaw_rad_ = 0.0;
  double mother_encoder_yaw_rad_ = 0.0;  // her heading as her encoders see it
  double start_yaw_rad_ = 0.0;           // M0, her frame as the mission began: park targets' frame
  double mother_omega_radps_ = 0.0;
  double mother_rotation_rad_ = 0.0;
  double platform_position_ = 0.0;
  double platform_target_ = 0.0;
  std::uint32_t frame_ = 0;
  double t_s_ = 0.0;
  bool over_ = false;
  double end_s_ = 0.0;
  int collisions_ = 0;
  int sweep_hold_steps_ = 0;
  RunFailure failure_ = RunFailure::kNone;
  std::string failure_detail_;
};

void TeamWorld::Impl::DrawTrial() {
  const NoiseProfile& p = profile_;
  util::Random r(util::MixSeed(options_.seed, kTrialConstants));
  photometry_.gain = r.Uniform(p.gain_min, p.gain_max);
  photometry_.cast_r = r.Uniform(1.0 - p.colour_cast, 1.0 + p.colour_cast);
  photometry_.cast_g = r.Uniform(1.0 - p.colour_cast, 1.0 + p.colour_cast);
  photometry_.cast_b = r.Uniform(1.0 - p.colour_cast, 1.0 + p.colour_cast);
  photometry_.blur_sigma_px = r.Uniform(0.0, p.blur_max_px);
  photometry_.noise_sigma = p.pixel_noise_sigma;
  mother_bias_left_ = r.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
  mother_bias_right_ = r.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
  // The radii last, so that the draws before do not depend on whether the profile has them.
  const double e = p.wheel_radius_error_fraction;
  mother_radius_left_ = r.Uniform(-e, e);
  mother_radius_right_ = r.Uniform(-e, e);
  const double a = p.mount_angle_error_deg * util::kRadPerDeg;
  const double o = p.mount_offset_error_mm / 1000.0;
  for (WorldChild& c : children_) {
    const std::uint32_t id = c.start.id;
    util::Random cr(util::MixSeed(options_.seed, TeamChildStream(id, 0)));
    c.mount = {cr.Uniform(-a, a), cr.Uniform(-a, a), cr.Uniform(-a, a),
               cr.Uniform(-o, o), cr.Uniform(-o, o), cr.Uniform(-o, o)};
    c.bias_left = cr.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
    c.bias_right = cr.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
    c.radius_left = cr.Uniform(-e, e);
    c.radius_right = cr.Uniform(-e, e);
    c.wheel_noise = util::Random(util::MixSeed(options_.seed, TeamChildStream(id, 1)));
    c.ring_noise = util::Random(util::MixSeed(options_.seed, TeamChildStream(id, 2)));
    c.wheel_slip = util::Random(util::MixSeed(options_.seed, TeamChildStream(id, 5)));
  }
}

std::vector<Pose2> TeamWorld::Impl::Poses() const {
  std::vector<Pose2> poses;
  for (const WorldChild& c : children_) poses.push_back(c.drive.X_WB);
  return poses;
}

std::vector<bool> TeamWorld::Impl::OnFloor() const {
  std::vector<bool> on;
  for (const WorldChild& c : children_) on.push_back(c.where == Where::kFloor);
  return on;
}

robot::PlatformReading TeamWorld::Impl::PlatformFor(const WorldChild& c) const {
  robot::PlatformReading r;
  r.position = platform_position_;
  r.raised = platform_target_ > 0.0 && PlatformAtTarget();
  r.lowered = platform_position_ <= 0.0;
  r.child_on_platform = c.where == Where::kFloor && collision_.OnPlatform(c.drive.X_WB, X_WM()) &&
                        std::abs(c.drive.v_actual_mps) < 1e-3;
  r.child_held = c.where == Where::kCapsule || c.carried;
  return r;
}

TeamChildSensors TeamWorld::Impl::SenseChild(std::size_t i) {
  WorldChild& c = children_[i];
  TeamChildSensors s;
  if (c.where == Where::kFloor) {
    std::vector<bool> shown = OnFloor();
    shown[i] = false;
    renderer_.SetMovingPoses(Poses(), shown);
    const Eigen::Isometry3d X_WC =
        ChildCameraPose(config_.world.child, tilt_rad_, c.drive.X_WB, c.mount);
    renderer_.Render(
        X_WC, X_WM(), photometry_,
        util::MixSeed(options_.seed, kPixelNoiseBase + (std::uint64_t{c.start.id} << 24) + frame_),
        c.image);
    s.on_floor = true;
    s.image = &c.image;
    // Its ring sees the others on the floor.
    std::vector<Pose2> floor;
    std::size_t self = 0;
    for (std::size_t j = 0; j < children_.size(); ++j) {
      if (children_[j].where != Where::kFloor) continue;
      if (j == i) self = floor.size();
      floor.push_back(children_[j].drive.X_WB);
    }
    s.proximity =
        ChildRingScan(config_.world.child.proximity, config_.world.child, self, floor, parts_,
                      X_WM(), clutter_W_, config_.world.room.half_size_m, c.ring_noise);
  }
  s.odometry = {c.odometry_distance_m, c.odometry_yaw_rad};
  s.platform = PlatformFor(c);
  return s;
}

TeamMotherSensors TeamWorld::Impl::SenseMother() {
  TeamMotherSensors s;
  s.platform.position = platform_position_;
  s.platform.raised = platform_target_ > 0.0 && PlatformAtTarget();
  s.platform.lowered = platform_position_ <= 0.0;
  s.yaw_rad = mother_encoder_yaw_rad_;  // her encoders: blind to her wheels' slip and radii
  for (int k = 0; k < control::kMaxCapsules; ++k)
    s.platform.capsule_child[k] = static_cast<std::uint8_t>(capsule_child_[k]);
  for (const WorldChild& c : children_) {
    s.platform.child_on_platform = s.platform.child_on_platform || PlatformFor(c).child_on_platform;
  }
  std::vector<Pose2> floor;
  for (const WorldChild& c : children_) {
    if (c.where == Where::kFloor) floor.push_back(c.drive.X_WB);
  }
  s.proximity = MotherRingScan(config_.world.mother.proximity, X_WM(), config_.world.child, floor,
                               mother_ring_noise_);
  return s;
}

// The sequential baseline: the next child's robot starts when every one before it is done.
void TeamWorld::Impl::Activate(const control::StationTaskState& st) {
  if (!options_.sequential) return;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    if (children_[i].active) continue;
    bool before_done = true;
    for (std::size_t j = 0; j < i; ++j) {
      const ChildJob job = st.children[children_[j].start.id - 1].job;
      before_done = before_done && job != ChildJob::kToRetrieve && job != ChildJob::kToDeploy;
    }
    if (before_done) {
      children_[i].active = true;
      Event("world", "", "",
            "sequential: child " + std::to_string(children_[i].start.id) + " starts");
    }
    break;
  }
}

// Where the children are follows her capsules: one that fills takes its child off the
// platform, one that empties puts its child on the platform.
void TeamWorld::Impl::Transfer(const TeamStepInputs& in) {
  const control::StationTaskState& st = *in.station;
  for (int k = 0; k < config_.world.station.capsules && k < control::kMaxCapsules; ++k) {
    const std::uint32_t before = capsule_child_[k], after = st.capsule_child[k];
    if (before == after) continue;
    capsule_child_[k] = after;
    for (WorldChild& c : children_) {
      if (after != 0 && c.start.id == after) {
        c.where = Where::kCapsule;
        c.carried = false;
        c.drive.v_mps = c.drive.omega_radps = c.drive.v_actual_mps = c.drive.omega_actual_radps =
            0.0;
        Event("world", "", "",
              "child " + std::to_string(after) + " into capsule " + std::to_string(k + 1));
      } else if (after == 0 && c.start.id == before) {
        c.where = Where::kFloor;
        c.carried = true;
        // On the platform as a docked child stands: its front at the directed stop.
        const double x_M = parts_.rear_x_m - config_.world.benchmark.standoff_m -
                           config_.margins.directed_stop_margin_m -
                           config_.world.child.length_m / 2.0;
        c.drive = DriveState{};
        c.drive.X_WB = Compose(X_WM(), Pose2{x_M, parts_.ih_y_m, 0.0});
        Event("world", "", "",
              "child " + std::to_string(before) + " out of capsule " + std::to_string(k + 1) +
                  " onto the platform");
      }
    }
  }
  for (WorldChild& c : children_) {
    if (c.carried && in.mother.release_child_id == c.start.id) c.carried = false;
    if (in.mother.release_child_id == c.start.id && in.mother.release_park.given) {
      // Hers is in her frame now; back into M0 by how far she has truly turned.
      const control::ParkTarget& t = in.mother.release_park;
      const double turned = mother_yaw_rad_ - start_yaw_rad_;
      const double co = std::cos(turned), si = std::sin(turned);
      c.park = {true, co * t.x_m - si * t.y_m, si * t.x_m + co * t.y_m,
                util::WrapToPi(t.yaw_rad + turned)};
    }
  }
  // The platform goes to the level commanded, keeps its target otherwise.
  const int capsules = config_.world.station.capsules;
  if (in.mother.platform == control::PlatformCommand::kRaise) {
    platform_target_ = in.mother.platform_capsule >= 0
                           ? static_cast<double>(in.mother.platform_capsule + 1) / capsules
                           : 1.0;
  } else if (in.mother.platform == control::PlatformCommand::kLower) {
    platform_target_ = 0.0;
  }
}

void TeamWorld::Impl::Advance(const TeamMotherCommand& mother) {
  const int substeps = config_.simulation.physics_substeps;
  const double sub_dt_s = dt_s_ / substeps;
  std::vector<WheelErrors> errors;
  for (WorldChild& c : children_) {
    errors.push_back(DrawWheelErrors(profile_,
                                     {c.bias_left, c.bias_right, c.radius_left, c.radius_right},
                                     c.wheel_noise, c.wheel_slip));
    c.odometry_distance_m = c.odometry_yaw_rad = 0.0;
  }
  // Her turn over the floor relative to her encoders' (her wheels' radii and slip).
  const WheelErrors mother_errors = DrawWheelErrors(
      profile_, {mother_bias_left_, mother_bias_right_, mother_radius_left_, mother_radius_right_},
      mother_wheel_noise_, mother_wheel_slip_);
  const double mother_error = (mother_errors.left + mother_errors.right) / 2.0;
  const double mother_ground_gain = TurnOnTheSpotGroundGain(mother_errors);
  bool contact = false;
  for (int s = 0; s < substeps && !contact; ++s) {
    for (std::size_t i = 0; i < children_.size(); ++i) {
      WorldChild& c = children_[i];
      if (c.where != Where::kFloor || c.carried) continue;
      c.drive = StepDrive(child_limits_, c.drive, c.command.v_mps, c.command.omega_radps, errors[i],
                          sub_dt_s);
      c.odometry_distance_m += c.drive.v_encoder_mps * sub_dt_s;
      c.odometry_yaw_rad += c.drive.omega_encoder_radps * sub_dt_s;
      c.path_m += std::abs(c.drive.v_actual_mps) * sub_dt_s;
    }
    double w = mother.omega_radps, unused_v = 0.0;
    LimitCommand(mother_limits_, 0.0, mother_omega_radps_, sub_dt_s, unused_v, w);
    mother_omega_radps_ = w;
    const double encoder_turn_rad = w * (1.0 + mother_error) * sub_dt_s;
    const double turn_rad = encoder_turn_rad * mother_ground_gain;
    mother_encoder_yaw_rad_ = util::WrapToPi(mother_encoder_yaw_rad_ + encoder_turn_rad);
    mother_yaw_rad_ = util::WrapToPi(mother_yaw_rad_ + turn_rad);
    mother_rotation_rad_ += std::abs(turn_rad);
    // A child carried on the platform turns with her.
    for (WorldChild& c : children_) {
      if (c.where == Where::kFloor && c.carried) {
        c.drive.X_WB = Compose(Pose2{0.0, 0.0, turn_rad}, c.drive.X_WB);
      }
    }
    const std::vector<Pose2> poses = Poses();
    const std::vector<bool> present = OnFloor();
    for (std::size_t i = 0; i < children_.size(); ++i) {
      WorldChild& c = children_[i];
      if (c.where != Where::kFloor) continue;
      const ContactPart part = collision_.FirstContact(c.drive.X_WB, X_WM());
      std::string detail;
      if (part != ContactPart::kNone) {
        detail =
            std::string("child ") + std::to_string(c.start.id) + " touched the " + ToString(part);
      } else if (TouchesAnother(collision_, poses, i, present)) {
        detail = "child " + std::to_string(c.start.id) + " touched another child";
      }
      if (!detail.empty()) {
        c.collided = true;
        c.collision_detail = detail;
        contact = true;
      }
    }
  }
  const double lift_step = config_.simulation.platform_lift_time_s > 0
                               ? dt_s_ / config_.simulation.platform_lift_time_s
                               : 1.0;
  if (platform_position_ < platform_target_) {
    platform_position_ = std::min(platform_target_, platform_position_ + lift_step);
  } else {
    platform_position_ = std::max(platform_target_, platform_position_ - lift_step);
  }
  if (contact) {
    ++collisions_;
    over_ = true;
    end_s_ = t_s_ + dt_s_;
    failure_ = RunFailure::kCollision;
    for (const WorldChild& c : children_) {
      if (c.collided) {
        failure_detail_ = c.collision_detail;
        Event("world", "", "", c.collision_detail);
        break;
      }
    }
  }
}

bool TeamWorld::Impl::Judge(const control::StationTaskState& st) {
  if (over_) return true;
  if (st.state == control::StationState::kDone) {
    over_ = true;
    end_s_ = t_s_;
  } else if (t_s_ + dt_s_ > max_time_s_ + 1e-9) {
    over_ = true;
    end_s_ = t_s_;
    failure_ = RunFailure::kTimeout;
    failure_detail_ = "mission exceeded " + std::to_string(max_time_s_) + " s";
    Event("world", "", "", failure_detail_);
  }
  return over_;
}

bool TeamWorld::Impl::EndStep(const TeamStepInputs& in, const TeamFrameObserver& observer) {
  for (std::size_t i = 0; i < children_.size(); ++i) {
    children_[i].command = children_[i].active && i < in.child_commands.size()
                               ? in.child_commands[i]
                               : control::ChildCommand{};
  }
  if (in.mother.sweep_blocked) ++sweep_hold_steps_;
  if (record_) {
    for (const WorldChild& c : children_) {
      record_->trajectory.push_back({t_s_, c.start.id, c.drive.X_WB, mother_yaw_rad_,
                                     c.command.v_mps, c.command.omega_radps,
                                     c.where == Where::kFloor});
    }
  }
  if (observer) {
    std::vector<cv::Mat> images;
    for (const WorldChild& c : children_) images.push_back(c.image);
    const std::vector<Pose2> poses = Poses();
    const std::vector<bool> floor = OnFloor();
    observer(TeamFrameView{t_s_, frame_, images, poses, floor, X_WM(),
                           in.child_detections.empty() ? nullptr : &in.child_detections});
  }
  if (Judge(*in.station)) return true;
  Transfer(in);
  Advance(in.mother);
  ++frame_;
  t_s_ = frame_ * dt_s_;
  return over_;
}

TeamSummary TeamWorld::Impl::Summarise(const control::StationTaskState& st,
                                       const std::vector<TeamChildReport>& reports) const {
  TeamSummary s;
  s.time_s = end_s_;
  s.mother_rotation_rad = mother_rotation_rad_;
  s.collisions = collisions_;
  s.frames = static_cast<int>(frame_);
  s.sweep_hold_steps = sweep_hold_steps_;
  s.failure = failure_;
  s.failure_detail = failure_detail_;
  bool all = true;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    const WorldChild& c = children_[i];
    const TeamChildReport report = i < reports.size() ? reports[i] : TeamChildReport{};
    const control::ChildRecord& r = st.children[c.start.id - 1];
    TeamChildSummary cs;
    cs.id = c.start.id;
    cs.job = r.job;
    cs.capsule = c.where == Where::kCapsule ? r.capsule : -1;
    cs.path_m = c.path_m;
    cs.wait_s = r.wait_s;
    cs.entered_directed = c.entered_directed;
    cs.final_dxe_cm = c.final_dxe_cm;
    cs.final_dalpha_deg = c.final_dalpha_deg;
    cs.retries = report.retries + std::max(0, r.serves - 1);
    if (c.park.given && c.where == Where::kFloor) {
      const Pose2 X_M0K = Compose(Inverse(Pose2{0.0, 0.0, start_yaw_rad_}), c.drive.X_WB);
      cs.park = c.park;
      cs.park_error_m = std::hypot(X_M0K.x_m - c.park.x_m, X_M0K.y_m - c.park.y_m);
      cs.park_yaw_error_deg = util::WrapToPi(X_M0K.yaw_rad - c.park.yaw_rad) / util::kRadPerDeg;
    }
    cs.time_s = r.finished_s >= 0.0 ? r.finished_s : end_s_;
    const bool in_mission = options_.mission.retrieve_mask & (1u << (c.start.id - 1)) ||
                            options_.mission.deploy_mask & (1u << (c.start.id - 1));
    cs.success = r.job == ChildJob::kStowed || r.job == ChildJob::kDeployed || !in_mission;
    if (c.collided) {
      cs.success = false;
      cs.failure = RunFailure::kCollision;
      cs.failure_detail = c.collision_detail;
    } else if (r.job == ChildJob::kFailed) {
      const bool child_failed = report.state == control::ChildState::kFailed;
      cs.failure = child_failed ? RunFailureOf(report.failure) : RunFailureOf(r.failure);
      cs.failure_detail = child_failed ? report.cause : ToString(r.failure);
    } else if (!cs.success) {
      cs.failure = failure_ == RunFailure::kNone ? RunFailure::kTimeout : failure_;
      cs.failure_detail = failure_ == RunFailure::kCollision ? "the mission ended by a collision"
                                                             : "not done when the mission ended";
      if (failure_ == RunFailure::kCollision) cs.failure = RunFailure::kInterrupted;
    }
    all = all && cs.success;
    s.children.push_back(cs);
  }
  s.success = all && failure_ == RunFailure::kNone;
  if (!s.success && s.failure == RunFailure::kNone) {
    for (const TeamChildSummary& cs : s.children) {
      if (!cs.success) {
        s.failure = cs.failure;
        s.failure_detail = "child " + std::to_string(cs.id) + ": " + cs.failure_detail;
        break;
      }
    }
  }
  return s;
}

TeamWorld::TeamWorld(const WorldConfig& config, const TeamOptions& options, TeamRecord* record)
    : impl_(std::make_unique<Impl>(config, options, record)) {}
TeamWorld::~TeamWorld() = default;

void TeamWorld::BeginStep(const control::StationTaskState& station) { impl_->Activate(station); }
bool TeamWorld::active(std::size_t i) const { return impl_->children_[i].active; }

std::array<int, control::kMaxTeamChildren> TeamWorld::Stowed() const {
  std::array<int, kMaxTeamChildren> stowed;
  stowed.fill(-1);
  for (const WorldChild& c : impl_->children_) {
    if (c.start.capsule >= 0) stowed[c.start.id - 1] = c.start.capsule;
  }
  return stowed;
}

TeamChildSensors TeamWorld::SenseChild(std::size_t i) { return impl_->SenseChild(i); }
TeamMotherSensors TeamWorld::SenseMother() { return impl_->SenseMother(); }

bool TeamWorld::EndStep(const TeamStepInputs& in, const TeamFrameObserver& observer) {
  return impl_->EndStep(in, observer);
}

void TeamWorld::RecordDirectedEntry(std::size_t i) {
  WorldChild& c = impl_->children_[i];
  const geometry::BenchmarkPose truth =
      TrueBenchmarkPose(impl_->config_.world, impl_->parts_, c.drive.X_WB, impl_->X_WM());
  c.entered_directed = true;
  c.final_dxe_cm = truth.xe_m * 100.0;
  c.final_dalpha_deg = (truth.alpha_rad - util::kPi / 2.0) / util::kRadPerDeg;
}

void TeamWorld::RecordState(std::uint32_t id, const std::string& state) {
  impl_->RecordState(id, state);
}
void TeamWorld::Event(const std::string& robot, const std::string& from, const std::string& to,
                      const std::string& cause) {
  impl_->Event(robot, from, to, cause);
}

TeamSummary TeamWorld::Summarise(const control::StationTaskState& station,
                                 const std::vector<TeamChildReport>& reports) const {
  return impl_->Summarise(station, reports);
}

double TeamWorld::time_s() const { return impl_->t_s_; }
double TeamWorld::dt_s() const { return impl_->dt_s_; }
std::uint32_t TeamWorld::frame() const { return impl_->frame_; }
double TeamWorld::max_time_s() const { return impl_->max_time_s_; }
std::size_t TeamWorld::children() const { return impl_->children_.size(); }
std::uint32_t TeamWorld::id(std::size_t i) const { return impl_->children_[i].start.id; }

std::vector<TeamChildStart> TeamWorld::Bodies() const {
  std::vector<TeamChildStart> out;
  const Pose2 X_MW = Inverse(impl_->X_WM());
  for (const auto& c : impl_->children_) {
    TeamChildStart s = c.start;
    s.capsule = -1;
    if (c.where == Where::kCapsule) {
      for (int k = 0; k < control::kMaxCapsules; ++k)
        if (impl_->capsule_child_[k] == c.start.id) s.capsule = k;
    } else {
      s.start_M = Compose(X_MW, c.drive.X_WB);
    }
    out.push_back(s);
  }
  return out;
}

double TeamWorld::mother_yaw_rad() const { return impl_->mother_yaw_rad_; }

}  // namespace mdock::sim
