#include "mdock/sim/team_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "mdock/robot/child_robot.hpp"
#include "mdock/robot/station_robot.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/sim/diff_drive.hpp"
#include "mdock/sim/lossy_link.hpp"
#include "mdock/sim/proximity.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/random.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::sim {

namespace {

using control::ChildJob;
using control::kMaxTeamChildren;

// Random streams of a team mission: the trial's constants and the mother's, then a block
// per child (so that adding a child does not change another's draws).
enum Stream : std::uint64_t {
  kTrialConstants = 1,
  kMotherWheels = 3,
  kMotherRing = 5,
  kChildBase = 100,            // + 16 id: constants, wheels, ring, features link, status link
  kPixelNoiseBase = 1u << 20,  // + (id << 24) + frame
};
std::uint64_t ChildStream(std::uint32_t id, int k) { return kChildBase + 16u * id + k; }

bool TouchesAnother(const CollisionModel& collision, const std::vector<Pose2>& poses, std::size_t i,
                    const std::vector<bool>& present) {
  for (std::size_t j = 0; j < poses.size(); ++j) {
    if (j != i && present[j] && collision.ChildrenTouch(poses[i], poses[j])) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> CheckTeam(const WorldConfig& config, const TeamOptions& options) {
  std::vector<std::string> e;
  const int capsules = config.world.station.capsules;
  const int n = static_cast<int>(options.children.size());
  if (n < 1) e.push_back("team: at least one child");
  if (n > capsules) {
    e.push_back("team: " + std::to_string(n) + " children but the mother has " +
                std::to_string(capsules) + " capsules (world.station.capsules)");
  }
  std::uint32_t ids = 0;
  std::array<std::uint32_t, control::kMaxCapsules> capsule_child{};
  const MotherParts parts = BuildMotherParts(config.world);
  const CollisionModel collision(config.world, parts);
  std::vector<Pose2> floor;
  std::vector<std::uint32_t> floor_ids;
  for (const TeamChildStart& c : options.children) {
    const std::string name = "child " + std::to_string(c.id);
    if (c.id < 1 || c.id > static_cast<std::uint32_t>(kMaxTeamChildren)) {
      e.push_back("child id " + std::to_string(c.id) + ": must be in 1.." +
                  std::to_string(kMaxTeamChildren));
      continue;
    }
    if (ids & (1u << (c.id - 1))) {
      e.push_back(name + ": id given twice");
      continue;
    }
    ids |= 1u << (c.id - 1);
    if (c.capsule >= 0) {
      if (c.capsule >= capsules) {
        e.push_back(name + ": capsule " + std::to_string(c.capsule + 1) + " does not exist");
      } else if (capsule_child[c.capsule] != 0) {
        e.push_back(name + ": capsule " + std::to_string(c.capsule + 1) + " holds child " +
                    std::to_string(capsule_child[c.capsule]) + " already");
      } else {
        capsule_child[c.capsule] = c.id;
      }
      continue;
    }
    for (const std::string& p : CheckStartPose(config, c.start_M)) e.push_back(name + ": " + p);
    for (std::size_t j = 0; j < floor.size(); ++j) {
      if (collision.ChildrenTouch(c.start_M, floor[j])) {
        e.push_back(name + ": its start overlaps child " + std::to_string(floor_ids[j]) + "'s");
      }
    }
    floor.push_back(c.start_M);
    floor_ids.push_back(c.id);
  }
  const std::uint32_t asked = options.mission.retrieve_mask | options.mission.deploy_mask;
  for (int i = 0; i < kMaxTeamChildren; ++i) {
    if ((asked & (1u << i)) && !(ids & (1u << i))) {
      e.push_back("mission: child " + std::to_string(i + 1) + " is not in the team");
    }
  }
  if (asked & ~((1u << kMaxTeamChildren) - 1u)) e.push_back("mission: ids must be in 1..8");
  // What the station itself refuses (deploy of an empty capsule, capsules full, ...).
  std::array<int, kMaxTeamChildren> stowed;
  stowed.fill(-1);
  for (const TeamChildStart& c : options.children) {
    if (c.id >= 1 && c.id <= static_cast<std::uint32_t>(kMaxTeamChildren))
      stowed[c.id - 1] = c.capsule;
  }
  control::StationParams station;
  station.capsules = capsules;
  std::vector<std::string> refused;
  control::StartMission(station, options.mission, stowed, &refused);
  for (const std::string& r : refused) {
    if (std::find(e.begin(), e.end(), r) == e.end()) e.push_back(r);
  }
  return e;
}

std::vector<TeamChildStart> RandomTeamStarts(const WorldConfig& config, int n, std::uint64_t seed,
                                             double min_clearance_m, double max_clearance_m) {
  util::Random r(util::MixSeed(seed, 77));
  const CollisionModel collision(config.world, BuildMotherParts(config.world));
  std::vector<TeamChildStart> starts;
  for (int attempt = 0; static_cast<int>(starts.size()) < n && attempt < 10000; ++attempt) {
    const double clearance_m = r.Uniform(min_clearance_m, max_clearance_m);
    const double bearing_rad = r.Uniform(-util::kPi, util::kPi);
    const double heading_rad = r.Uniform(-util::kPi, util::kPi);
    TeamChildStart c;
    c.id = static_cast<std::uint32_t>(starts.size() + 1);
    c.start_M = StartAroundMother(config, clearance_m, bearing_rad, heading_rad);
    if (!CheckStartPose(config, c.start_M).empty()) continue;
    bool clear = true;
    for (const TeamChildStart& o : starts) {
      clear = clear && collision.DistanceBetweenChildren(c.start_M, o.start_M) >= 0.15;
    }
    if (clear) starts.push_back(c);
  }
  return starts;
}

namespace {

enum class Where : std::uint8_t { kFloor, kCapsule };

struct SimChild {
  TeamChildStart start;
  std::unique_ptr<robot::ChildRobot> robot;
  DriveState drive;
  Where where = Where::kFloor;
  bool carried = false;  // put on the platform by the station, not yet released
  bool active = true;    // its robot runs (the sequential baseline holds the later ones)
  CameraMountError mount;
  double bias_left = 0.0, bias_right = 0.0;
  util::Random wheel_noise{0}, ring_noise{0};
  std::unique_ptr<LossyLink<control::FeatureMessage>> features_link;
  std::unique_ptr<LossyLink<control::MotherStatus>> status_link;
  bool status_heard = false;
  control::MotherStatus status;
  control::ChildCommand command;
  double odometry_distance_m = 0.0, odometry_yaw_rad = 0.0;
  double path_m = 0.0;
  bool entered_directed = false;
  double final_dxe_cm = 0.0, final_dalpha_deg = 0.0;
  bool collided = false;
  std::string collision_detail;
  cv::Mat image;
  std::string last_state;
};

class TeamMission {
 public:
  TeamMission(const WorldConfig& config, const control::Calibration& calibration,
              const TeamOptions& options, TeamRecord* record)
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
        renderer_(config.world, config.system.intrinsics(),
                  std::vector<Box>(options.children.size(), ChildBox(config))),
        mother_wheel_noise_(util::MixSeed(options.seed, kMotherWheels)),
        mother_ring_noise_(util::MixSeed(options.seed, kMotherRing)),
        children_(options.children.size()) {
    int jobs = 0;
    for (int i = 0; i < kMaxTeamChildren; ++i) {
      jobs += ((options.mission.retrieve_mask | options.mission.deploy_mask) >> i) & 1u;
    }
    max_time_s_ = options.max_time_s > 0 ? options.max_time_s
                                         : config.simulation.max_time_s * std::max(1, jobs);
    DrawTrial();
    robot::RobotConfig rc = config.robot();
    rc.max_task_time_s = max_time_s_;
    rc.pipeline_latency_frames = profile_.latency_frames;
    std::array<int, kMaxTeamChildren> stowed;
    stowed.fill(-1);
    for (std::size_t i = 0; i < options.children.size(); ++i) {
      SimChild& c = children_[i];
      c.start = options.children[i];
      rc.child_id = static_cast<int>(c.start.id);
      rc.child_priority = c.start.priority;
      c.robot = std::make_unique<robot::ChildRobot>(rc, calibration, options.mode);
      if (c.start.capsule >= 0) {
        c.where = Where::kCapsule;
        stowed[c.start.id - 1] = c.start.capsule;
      }
      c.drive.X_WB = c.start.start_M;
      c.active = !options.sequential || i == 0;
    }
    rc.child_id = 0;
    robot::StationConfig station;
    station.capsules = config.world.station.capsules;
    mother_ = std::make_unique<robot::StationRobot>(rc, calibration, options.mode, station,
                                                    options.mission, stowed);
    for (std::size_t i = 0; i < children_.size(); ++i) {
      children_[i].last_state = ToString(control::ChildState::kLinking);
      RecordState(children_[i].start.id, children_[i].last_state);
    }
    last_station_state_ = ToString(mother_->task().state);
    RecordState(0, last_station_state_);
  }

  // One control step of every robot and the world. True when the mission is over.
  bool Step(const TeamFrameObserver& observer);
  TeamSummary Summarise() const;

 private:
  static Box ChildBox(const WorldConfig& config) {
    Box b = ChildFootprintBox(config.world.child);
    b.colour = config.world.child.colour;
    return b;
  }
  void DrawTrial();
  Pose2 X_WM() const { return {0.0, 0.0, mother_yaw_rad_}; }
  bool PlatformAtTarget() const { return std::abs(platform_position_ - platform_target_) < 1e-9; }
  robot::PlatformReading PlatformFor(const SimChild& c) const;
  void StepChild(std::size_t i, double t_s);
  robot::StationRobotOutputs StepMother(double t_s);
  void Transfer(const robot::StationRobotOutputs& out);
  void Advance(const robot::StationRobotOutputs& out);
  void Activate();
  bool Judge(double t_s);
  void RecordState(std::uint32_t id, const std::string& state);
  void Event(const std::string& robot, const std::string& from, const std::string& to,
             const std::string& cause);
  std::vector<Pose2> Poses() const;
  std::vector<bool> OnFloor() const;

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
  double max_time_s_ = 0.0;
  CameraRenderer renderer_;
  Photometry photometry_;
  double mother_bias_left_ = 0.0, mother_bias_right_ = 0.0;
  util::Random mother_wheel_noise_;
  util::Random mother_ring_noise_;
  std::vector<SimChild> children_;  // in the options' order
  std::unique_ptr<robot::StationRobot> mother_;
  std::array<bool, kMaxTeamChildren> arrived_{};
  std::array<control::FeatureMessage, kMaxTeamChildren> latest_{};
  double mother_yaw_rad_ = 0.0;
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
  std::string last_station_state_;
  std::string last_mother_state_ = "linking";
};

void TeamMission::DrawTrial() {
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
  const double a = p.mount_angle_error_deg * util::kRadPerDeg;
  const double o = p.mount_offset_error_mm / 1000.0;
  for (std::size_t i = 0; i < options_.children.size(); ++i) {
    SimChild& c = children_[i];
    const std::uint32_t id = options_.children[i].id;
    util::Random cr(util::MixSeed(options_.seed, ChildStream(id, 0)));
    c.mount = {cr.Uniform(-a, a), cr.Uniform(-a, a), cr.Uniform(-a, a),
               cr.Uniform(-o, o), cr.Uniform(-o, o), cr.Uniform(-o, o)};
    c.bias_left = cr.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
    c.bias_right = cr.Uniform(-p.wheel_speed_bias, p.wheel_speed_bias);
    c.wheel_noise = util::Random(util::MixSeed(options_.seed, ChildStream(id, 1)));
    c.ring_noise = util::Random(util::MixSeed(options_.seed, ChildStream(id, 2)));
    const double dmin = p.link_delay_min_ms / 1000.0, dmax = p.link_delay_max_ms / 1000.0;
    c.features_link = std::make_unique<LossyLink<control::FeatureMessage>>(
        p.link_loss, dmin, dmax, util::MixSeed(options_.seed, ChildStream(id, 3)));
    c.status_link = std::make_unique<LossyLink<control::MotherStatus>>(
        p.link_loss, dmin, dmax, util::MixSeed(options_.seed, ChildStream(id, 4)));
  }
}

std::vector<Pose2> TeamMission::Poses() const {
  std::vector<Pose2> poses;
  for (const SimChild& c : children_) poses.push_back(c.drive.X_WB);
  return poses;
}

std::vector<bool> TeamMission::OnFloor() const {
  std::vector<bool> on;
  for (const SimChild& c : children_) on.push_back(c.where == Where::kFloor);
  return on;
}

void TeamMission::RecordState(std::uint32_t id, const std::string& state) {
  if (record_) record_->states.push_back({t_s_, id, state});
}

void TeamMission::Event(const std::string& robot, const std::string& from, const std::string& to,
                        const std::string& cause) {
  if (record_) record_->events.push_back({t_s_, robot, from, to, cause});
}

robot::PlatformReading TeamMission::PlatformFor(const SimChild& c) const {
  robot::PlatformReading r;
  r.position = platform_position_;
  r.raised = platform_target_ > 0.0 && PlatformAtTarget();
  r.lowered = platform_position_ <= 0.0;
  r.child_on_platform = c.where == Where::kFloor && collision_.OnPlatform(c.drive.X_WB, X_WM()) &&
                        std::abs(c.drive.v_actual_mps) < 1e-3;
  r.child_held = c.where == Where::kCapsule || c.carried;
  return r;
}

void TeamMission::StepChild(std::size_t i, double t_s) {
  SimChild& c = children_[i];
  c.command = {};
  if (!c.active) return;
  robot::ChildInputs in;
  std::optional<vision::ImageView> view;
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
    view = vision::ImageView::Packed(c.image.data, c.image.cols, c.image.rows,
                                     vision::PixelFormat::kBgr888);
    in.frame = &*view;
    // Its ring sees the others on the floor.
    std::vector<Pose2> floor;
    std::size_t self = 0;
    for (std::size_t j = 0; j < children_.size(); ++j) {
      if (children_[j].where != Where::kFloor) continue;
      if (j == i) self = floor.size();
      floor.push_back(children_[j].drive.X_WB);
    }
    in.proximity =
        ChildRingScan(config_.world.child.proximity, config_.world.child, self, floor, parts_,
                      X_WM(), clutter_W_, config_.world.room.half_size_m, c.ring_noise);
  }
  in.frame_stamp_s = in.stamp_clock_s = in.steady_s = t_s;
  in.dt_s = dt_s_;
  in.odometry = {c.odometry_distance_m, c.odometry_yaw_rad};
  in.platform = PlatformFor(c);
  c.status_link->Deliver(t_s, [&](const control::MotherStatus& s) {
    c.status_heard = true;
    c.status = s;
  });
  in.status_heard = c.status_heard;
  in.status = c.status;
  const robot::ChildOutputs out = c.robot->Step(in);
  if (out.command_new) c.command = out.command;
  if (out.transitioned) {
    const std::string robot = "child_" + std::to_string(c.start.id);
    Event(robot, ToString(out.transition.from), ToString(out.transition.to), out.transition.cause);
    c.last_state = ToString(out.transition.to);
    RecordState(c.start.id, c.last_state);
    if (out.transition.to == control::ChildState::kDirected) {
      const geometry::BenchmarkPose truth =
          TrueBenchmarkPose(config_.world, parts_, c.drive.X_WB, X_WM());
      c.entered_directed = true;
      c.final_dxe_cm = truth.xe_m * 100.0;
      c.final_dalpha_deg = (truth.alpha_rad - util::kPi / 2.0) / util::kRadPerDeg;
    }
  }
  if (out.frame == robot::FrameUse::kActed) c.features_link->Send(t_s, out.message);
}

robot::StationRobotOutputs TeamMission::StepMother(double t_s) {
  robot::StationRobotInputs in;
  for (SimChild& c : children_) {
    const std::size_t k = c.start.id - 1;
    c.features_link->Deliver(t_s, [&](const control::FeatureMessage& m) {
      in.arrived[k] = true;
      in.messages[k] = m;
    });
  }
  in.stamp_clock_s = in.steady_s = t_s;
  in.dt_s = dt_s_;
  in.platform.position = platform_position_;
  in.platform.raised = platform_target_ > 0.0 && PlatformAtTarget();
  in.platform.lowered = platform_position_ <= 0.0;
  in.yaw_rad = mother_yaw_rad_;  // her encoders: the wheels' actual turn
  for (const SimChild& c : children_) {
    in.platform.child_on_platform =
        in.platform.child_on_platform || PlatformFor(c).child_on_platform;
  }
  std::vector<Pose2> floor;
  for (const SimChild& c : children_) {
    if (c.where == Where::kFloor) floor.push_back(c.drive.X_WB);
  }
  in.proximity = MotherRingScan(config_.world.mother.proximity, X_WM(), config_.world.child, floor,
                                mother_ring_noise_);
  const robot::StationRobotOutputs out = mother_->Step(in);
  if (out.sweep_blocked) ++sweep_hold_steps_;
  for (SimChild& c : children_) c.status_link->Send(t_s, out.status);
  if (out.mother_transitioned) {
    Event("mother", ToString(out.mother_transition.from), ToString(out.mother_transition.to),
          out.mother_transition.cause);
  }
  if (out.transitioned) {
    std::string cause = out.transition.cause;
    if (out.transition.child_id != 0)
      cause += " (child " + std::to_string(out.transition.child_id) + ")";
    Event("station", ToString(out.transition.from), ToString(out.transition.to), cause);
  }
  const std::string station_state = ToString(mother_->task().state);
  std::string state = station_state;
  if (mother_->task().state == control::StationState::kServing) {
    state += " " + std::to_string(mother_->task().current) + ": " +
             ToString(mother_->task().mother.state);
  }
  if (state != last_station_state_) {
    last_station_state_ = state;
    RecordState(0, state);
  }
  return out;
}

void TeamMission::Transfer(const robot::StationRobotOutputs& out) {
  if (out.transfer == control::CapsuleTransfer::kPlatformToCapsule) {
    const std::uint32_t id = mother_->task().capsule_child[out.transfer_capsule];
    for (SimChild& c : children_) {
      if (c.start.id != id) continue;
      c.where = Where::kCapsule;
      c.drive.v_mps = c.drive.omega_radps = c.drive.v_actual_mps = c.drive.omega_actual_radps = 0.0;
      Event("world", "", "",
            "child " + std::to_string(id) + " into capsule " +
                std::to_string(out.transfer_capsule + 1));
    }
  } else if (out.transfer == control::CapsuleTransfer::kCapsuleToPlatform) {
    const std::uint32_t id = mother_->task().current;
    for (SimChild& c : children_) {
      if (c.start.id != id) continue;
      c.where = Where::kFloor;
      c.carried = true;
      // On the platform as a docked child stands: its front at the directed stop.
      const double x_M = parts_.rear_x_m - config_.world.benchmark.standoff_m -
                         config_.margins.directed_stop_margin_m -
                         config_.world.child.length_m / 2.0;
      c.drive = DriveState{};
      c.drive.X_WB = Compose(X_WM(), Pose2{x_M, parts_.ih_y_m, 0.0});
      Event("world", "", "",
            "child " + std::to_string(id) + " out of capsule " +
                std::to_string(out.transfer_capsule + 1) + " onto the platform");
    }
  }
  for (SimChild& c : children_) {
    if (c.carried && out.status.release_child_id == c.start.id) c.carried = false;
  }
  // The platform goes to the level commanded, keeps its target otherwise.
  const int capsules = config_.world.station.capsules;
  if (out.platform == control::PlatformCommand::kRaise) {
    platform_target_ =
        out.platform_capsule >= 0 ? static_cast<double>(out.platform_capsule + 1) / capsules : 1.0;
  } else if (out.platform == control::PlatformCommand::kLower) {
    platform_target_ = 0.0;
  }
}

void TeamMission::Advance(const robot::StationRobotOutputs& out) {
  const int substeps = config_.simulation.physics_substeps;
  const double sub_dt_s = dt_s_ / substeps;
  std::vector<WheelErrors> errors;
  for (SimChild& c : children_) {
    errors.push_back({c.bias_left + profile_.wheel_speed_noise * c.wheel_noise.Normal(),
                      c.bias_right + profile_.wheel_speed_noise * c.wheel_noise.Normal()});
    c.odometry_distance_m = c.odometry_yaw_rad = 0.0;
  }
  const double mother_error =
      (mother_bias_left_ + profile_.wheel_speed_noise * mother_wheel_noise_.Normal() +
       mother_bias_right_ + profile_.wheel_speed_noise * mother_wheel_noise_.Normal()) /
      2.0;
  bool contact = false;
  for (int s = 0; s < substeps && !contact; ++s) {
    for (std::size_t i = 0; i < children_.size(); ++i) {
      SimChild& c = children_[i];
      if (c.where != Where::kFloor || c.carried) continue;
      c.drive = StepDrive(child_limits_, c.drive, c.command.v_mps, c.command.omega_radps, errors[i],
                          sub_dt_s);
      c.odometry_distance_m += c.drive.v_actual_mps * sub_dt_s;
      c.odometry_yaw_rad += c.drive.omega_actual_radps * sub_dt_s;
      c.path_m += std::abs(c.drive.v_actual_mps) * sub_dt_s;
    }
    double w = out.omega_radps, unused_v = 0.0;
    LimitCommand(mother_limits_, 0.0, mother_omega_radps_, sub_dt_s, unused_v, w);
    mother_omega_radps_ = w;
    const double turn_rad = w * (1.0 + mother_error) * sub_dt_s;
    mother_yaw_rad_ = util::WrapToPi(mother_yaw_rad_ + turn_rad);
    mother_rotation_rad_ += std::abs(turn_rad);
    // A child carried on the platform turns with her.
    for (SimChild& c : children_) {
      if (c.where == Where::kFloor && c.carried) {
        c.drive.X_WB = Compose(Pose2{0.0, 0.0, turn_rad}, c.drive.X_WB);
      }
    }
    const std::vector<Pose2> poses = Poses();
    const std::vector<bool> present = OnFloor();
    for (std::size_t i = 0; i < children_.size(); ++i) {
      SimChild& c = children_[i];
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
    for (const SimChild& c : children_) {
      if (c.collided) {
        failure_detail_ = c.collision_detail;
        Event("world", "", "", c.collision_detail);
        break;
      }
    }
  }
}

// The sequential baseline: the next child's robot starts when every one before it is done.
void TeamMission::Activate() {
  if (!options_.sequential) return;
  const control::StationTaskState& st = mother_->task();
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

bool TeamMission::Judge(double t_s) {
  if (over_) return true;
  if (mother_->task().state == control::StationState::kDone) {
    over_ = true;
    end_s_ = t_s;
  } else if (t_s + dt_s_ > max_time_s_ + 1e-9) {
    over_ = true;
    end_s_ = t_s;
    failure_ = RunFailure::kTimeout;
    failure_detail_ = "mission exceeded " + std::to_string(max_time_s_) + " s";
    Event("world", "", "", failure_detail_);
  }
  return over_;
}

bool TeamMission::Step(const TeamFrameObserver& observer) {
  const double t_s = t_s_;
  Activate();
  for (std::size_t i = 0; i < children_.size(); ++i) StepChild(i, t_s);
  const robot::StationRobotOutputs mother = StepMother(t_s);
  if (record_) {
    for (const SimChild& c : children_) {
      record_->trajectory.push_back({t_s, c.start.id, c.drive.X_WB, mother_yaw_rad_,
                                     c.command.v_mps, c.command.omega_radps,
                                     c.where == Where::kFloor});
    }
  }
  if (observer) {
    std::vector<cv::Mat> images;
    for (const SimChild& c : children_) images.push_back(c.image);
    const std::vector<Pose2> poses = Poses();
    const std::vector<bool> floor = OnFloor();
    observer(TeamFrameView{t_s, frame_, images, poses, floor, X_WM()});
  }
  if (Judge(t_s)) return true;
  Transfer(mother);
  Advance(mother);
  ++frame_;
  t_s_ = frame_ * dt_s_;
  return over_;
}

TeamSummary TeamMission::Summarise() const {
  TeamSummary s;
  s.time_s = end_s_;
  s.mother_rotation_rad = mother_rotation_rad_;
  s.collisions = collisions_;
  s.frames = static_cast<int>(frame_);
  s.sweep_hold_steps = sweep_hold_steps_;
  s.failure = failure_;
  s.failure_detail = failure_detail_;
  const control::StationTaskState& st = mother_->task();
  bool all = true;
  for (const SimChild& c : children_) {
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
    cs.retries = c.robot->task().retries + std::max(0, r.serves - 1);
    cs.time_s = r.finished_s >= 0.0 ? r.finished_s : end_s_;
    const bool in_mission = options_.mission.retrieve_mask & (1u << (c.start.id - 1)) ||
                            options_.mission.deploy_mask & (1u << (c.start.id - 1));
    cs.success = r.job == ChildJob::kStowed || r.job == ChildJob::kDeployed || !in_mission;
    if (c.collided) {
      cs.success = false;
      cs.failure = RunFailure::kCollision;
      cs.failure_detail = c.collision_detail;
    } else if (r.job == ChildJob::kFailed) {
      const control::ChildTaskState& task = c.robot->task();
      cs.failure = task.state == control::ChildState::kFailed ? RunFailureOf(task.failure)
                                                              : RunFailureOf(r.failure);
      cs.failure_detail =
          task.state == control::ChildState::kFailed ? c.robot->last_cause() : ToString(r.failure);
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

}  // namespace

TeamSummary RunTeam(const WorldConfig& config, const control::Calibration& calibration,
                    const TeamOptions& options, TeamRecord* record,
                    const TeamFrameObserver& observer) {
  const std::vector<std::string> problems = CheckTeam(config, options);
  if (!problems.empty()) {
    std::string message;
    for (const std::string& p : problems) message += (message.empty() ? "" : "; ") + p;
    throw std::invalid_argument(message);
  }
  const auto wall_start = std::chrono::steady_clock::now();
  TeamMission mission(config, calibration, options, record);
  while (!mission.Step(observer)) {
  }
  TeamSummary summary = mission.Summarise();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace mdock::sim
