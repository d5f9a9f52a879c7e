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
#include "mdock/sim/team_world.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/util/random.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::sim {

using control::kMaxTeamChildren;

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

// The robots of a team mission in this process, on simulated lossy links.
struct LocalChild {
  std::unique_ptr<robot::ChildRobot> robot;
  std::unique_ptr<LossyLink<control::FeatureMessage>> features_link;
  std::unique_ptr<LossyLink<control::MotherStatus>> status_link;
  bool status_heard = false;
  control::MotherStatus status;
};

class TeamMission {
 public:
  TeamMission(const WorldConfig& config, const control::Calibration& calibration,
              const TeamOptions& options, TeamRecord* record)
      : world_(config, options, record), children_(options.children.size()) {
    const robot::RobotConfig rc = TeamRobotConfig(config, options, world_.max_time_s());
    const NoiseProfile& p = config.Profile(options.profile);
    const double dmin = p.link_delay_min_ms / 1000.0, dmax = p.link_delay_max_ms / 1000.0;
    for (std::size_t i = 0; i < options.children.size(); ++i) {
      LocalChild& c = children_[i];
      const TeamChildStart& start = options.children[i];
      robot::RobotConfig child = rc;
      child.child_id = static_cast<int>(start.id);
      child.child_priority = start.priority;
      c.robot = std::make_unique<robot::ChildRobot>(child, calibration, options.mode);
      c.features_link = std::make_unique<LossyLink<control::FeatureMessage>>(
          p.link_loss, dmin, dmax, util::MixSeed(options.seed, TeamChildStream(start.id, 3)));
      c.status_link = std::make_unique<LossyLink<control::MotherStatus>>(
          p.link_loss, dmin, dmax, util::MixSeed(options.seed, TeamChildStream(start.id, 4)));
    }
    robot::StationConfig station;
    station.capsules = config.world.station.capsules;
    mother_ = std::make_unique<robot::StationRobot>(rc, calibration, options.mode, station,
                                                    options.mission, world_.Stowed());
    for (std::size_t i = 0; i < children_.size(); ++i)
      world_.RecordState(world_.id(i), ToString(control::ChildState::kLinking));
    last_station_state_ = ToString(mother_->task().state);
    world_.RecordState(0, last_station_state_);
    step_.child_commands.resize(children_.size());
    step_.child_detections.resize(children_.size());
    detections_.resize(children_.size());
  }

  // One control step of every robot and the world. True when the mission is over.
  bool Step(const TeamFrameObserver& observer) {
    world_.BeginStep(mother_->task());
    for (std::size_t i = 0; i < children_.size(); ++i) StepChild(i);
    const robot::StationRobotOutputs out = StepMother();
    step_.mother = {out.omega_radps,         out.platform,
                    out.platform_capsule,    out.status.release_child_id,
                    out.status.release_park, out.sweep_blocked};
    step_.station = &mother_->task();
    return world_.EndStep(step_, observer);
  }

  TeamSummary Summarise() const {
    std::vector<TeamChildReport> reports;
    for (const LocalChild& c : children_) {
      const control::ChildTaskState& task = c.robot->task();
      reports.push_back({task.state, task.failure, c.robot->last_cause(), task.retries});
    }
    return world_.Summarise(mother_->task(), reports);
  }

 private:
  void StepChild(std::size_t i) {
    LocalChild& c = children_[i];
    step_.child_commands[i] = {};
    step_.child_detections[i] = {};
    if (!world_.active(i)) return;
    const double t_s = world_.time_s();
    const TeamChildSensors sensors = world_.SenseChild(i);
    robot::ChildInputs in;
    std::optional<vision::ImageView> view;
    if (sensors.on_floor) {
      view = vision::ImageView::Packed(sensors.image->data, sensors.image->cols,
                                       sensors.image->rows, vision::PixelFormat::kBgr888);
      in.frame = &*view;
      in.proximity = sensors.proximity;
    }
    in.frame_stamp_s = in.stamp_clock_s = in.steady_s = t_s;
    in.dt_s = world_.dt_s();
    in.odometry = sensors.odometry;
    in.platform = sensors.platform;
    c.status_link->Deliver(t_s, [&](const control::MotherStatus& s) {
      c.status_heard = true;
      c.status = s;
    });
    in.status_heard = c.status_heard;
    in.status = c.status;
    const robot::ChildOutputs out = c.robot->Step(in);
    if (out.command_new) step_.child_commands[i] = out.command;
    if (out.transitioned) {
      const std::uint32_t id = world_.id(i);
      world_.Event("child_" + std::to_string(id), ToString(out.transition.from),
                   ToString(out.transition.to), out.transition.cause);
      world_.RecordState(id, ToString(out.transition.to));
      if (out.transition.to == control::ChildState::kDirected) world_.RecordDirectedEntry(i);
    }
    if (out.frame == robot::FrameUse::kActed) {
      c.features_link->Send(t_s, out.message);
      // For the video: the detector's points stay valid until this child's next step.
      detections_[i] = out.detection;
      const vision::Detector& detector = c.robot->perception().detector();
      step_.child_detections[i] = {&detections_[i], &detector.border_points(),
                                   &detector.vertical_border_points(), out.measured.kh};
    }
  }

  robot::StationRobotOutputs StepMother() {
    const double t_s = world_.time_s();
    robot::StationRobotInputs in;
    for (std::size_t i = 0; i < children_.size(); ++i) {
      const std::size_t k = world_.id(i) - 1;
      children_[i].features_link->Deliver(t_s, [&](const control::FeatureMessage& m) {
        in.arrived[k] = true;
        in.messages[k] = m;
      });
    }
    in.stamp_clock_s = in.steady_s = t_s;
    in.dt_s = world_.dt_s();
    const TeamMotherSensors sensors = world_.SenseMother();
    in.platform = sensors.platform;
    in.yaw_rad = sensors.yaw_rad;
    in.proximity = sensors.proximity;
    const robot::StationRobotOutputs out = mother_->Step(in);
    for (LocalChild& c : children_) c.status_link->Send(t_s, out.status);
    if (out.mother_transitioned) {
      world_.Event("mother", ToString(out.mother_transition.from),
                   ToString(out.mother_transition.to), out.mother_transition.cause);
    }
    if (out.transitioned) {
      std::string cause = out.transition.cause;
      if (out.transition.child_id != 0)
        cause += " (child " + std::to_string(out.transition.child_id) + ")";
      world_.Event("station", ToString(out.transition.from), ToString(out.transition.to), cause);
    }
    const std::string state = StationStateName(mother_->task());
    if (state != last_station_state_) {
      last_station_state_ = state;
      world_.RecordState(0, state);
    }
    return out;
  }

  TeamWorld world_;
  std::vector<LocalChild> children_;  // in the options' order
  std::unique_ptr<robot::StationRobot> mother_;
  TeamStepInputs step_;
  std::vector<vision::Detection> detections_;  // this step's, per child (step_ points here)
  std::string last_station_state_;
};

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
