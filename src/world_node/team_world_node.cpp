#include "mdock/world_node/team_world_node.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mdock/sim/team_world.hpp"
#include "mdock/transport/action_client.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/mission_report.hpp"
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
const char kChildBase[] = "child_base_link";
const char kMotherBase[] = "mother_base_link";

// One child's topics, on its own namespace.
struct ChildIo {
  ChildIo(const tp::Participant& p, const std::string& ns, std::uint32_t id)
      : image(tp::MakeWriter(p, tp::topics::kCameraImage, ns, id)),
        odometry(tp::MakeWriter(p, tp::topics::kChildOdometry, ns, id)),
        platform(tp::MakeWriter(p, tp::topics::kChildPlatformState, ns, id)),
        proximity(tp::MakeWriter(p, tp::topics::kChildProximity, ns, id)),
        cmd_vel(tp::MakeReader(p, tp::topics::kChildCmdVel, ns, id)),
        task_state(tp::MakeReader(p, tp::topics::kChildTaskState, ns, id)) {}

  tp::Writer<wire::Image> image;
  tp::Writer<wire::Odometry> odometry;
  tp::Writer<wire::PlatformState> platform;
  tp::Writer<wire::LaserScan> proximity;
  tp::Reader<wire::Twist> cmd_vel;
  tp::Reader<wire::TaskState> task_state;
  Latest<control::ChildCommand> command;
  Latest<tp::TaskReport> report;
  std::optional<tp::TaskReport> recorded;  // the last report the records saw
  tp::PlanarOdometry pose;                 // its encoders integrated, as its base driver would
  std::array<float, robot::RangeScan::kMaxBeams> scan{};
};

class TeamWorldNode {
 public:
  TeamWorldNode(const sim::WorldConfig& config, const sim::TeamOptions& team,
                const WorldNodeOptions& node, const TeamMissionReport& on_mission,
                TeamWorldNodeResult& result)
      : config_(config),
        team_(team),
        node_(node),
        on_mission_(on_mission),
        log_(node.log_name.c_str()),
        result_(result),
        mother_platform_(tp::MakeWriter(participant_, tp::topics::kPlatformState, node.ns)),
        mother_proximity_(tp::MakeWriter(participant_, tp::topics::kMotherProximity, node.ns)),
        mother_odometry_(tp::MakeWriter(participant_, tp::topics::kMotherOdometry, node.ns)),
        mission_(tp::MakeWriter(participant_, tp::topics::kStationMission, node.ns)),
        mother_cmd_(tp::MakeReader(participant_, tp::topics::kMotherCmdVel, node.ns)),
        platform_cmd_(tp::MakeReader(participant_, tp::topics::kPlatformCommand, node.ns)),
        station_state_(tp::MakeReader(participant_, tp::topics::kStationState, node.ns)),
        status_(tp::MakeReader(participant_, tp::topics::kMotherStatus, node.ns)),
        mother_state_(tp::MakeReader(participant_, tp::topics::kMotherTaskState, node.ns)),
        active_(participant_, node.ns),
        retrieve_(participant_, tp::NamespacedName(tp::RetrieveAction::kRosName, node.ns)),
        deploy_(participant_, tp::NamespacedName(tp::DeployAction::kRosName, node.ns)),
        world_(std::make_unique<sim::TeamWorld>(config, team,
                                                node.record ? &result.record : nullptr)) {
    for (const sim::TeamChildStart& c : team.children)
      children_.push_back(std::make_unique<ChildIo>(participant_, node.ns, c.id));
    mission_msg_.mission = team.mission;
    mission_msg_.stowed = world_->Stowed();
    for (std::size_t i = 0; i < children_.size(); ++i)
      world_->RecordState(world_->id(i), control::ToString(control::ChildState::kLinking));
    step_.child_commands.resize(children_.size());
  }

  WorldNodeEnd Run() {
    WorldNodeEnd e = WaitFor([this] { return RobotsHeard(); }, false, "the robots");
    if (e != WorldNodeEnd::kJudged) return e;
    e = CheckRobots();
    if (e != WorldNodeEnd::kJudged) return e;
    for (;;) {
      if (!node_.serve) {
        Drain();
        active_.ForgetAnnounced(&counts_.bad_messages);  // another's under way: not ours
        if (!StartMission()) return WorldNodeEnd::kNoRobots;
      }
      if (node_.serve) {
        std::fprintf(stderr, "%s: serving: waiting for a mission (mdock request)\n", log_);
      }
      e = WaitForMission();
      if (e != WorldNodeEnd::kJudged) return e;
      e = WaitFor([this] { return RobotsReady(); }, false, "the robots to take up the mission");
      if (e != WorldNodeEnd::kJudged) return e;
      e = WaitFor([this] { return StationReady(); }, true, "the mother's station");
      if (e != WorldNodeEnd::kJudged) return e;
      WarnIfCapsulesDisagree();
      last_station_ = station_->station;
      last_station_state_ = sim::StationStateName(last_station_);
      world_->RecordState(0, last_station_state_);
      const bool interrupted = RunSteps();
      DrainFinalReports();
      Summarise(interrupted);
      if (!node_.serve || interrupted)
        return interrupted ? WorldNodeEnd::kInterrupted : WorldNodeEnd::kJudged;
      if (on_mission_) on_mission_(team_, result_);
      // The next mission starts where this one left the bodies.
      team_.children = world_->Bodies();
      team_.mother_yaw_rad = world_->mother_yaw_rad();
    }
  }

 private:
  // Every robot heard, each child's features link matched, the mother hearing them all.
  bool RobotsHeard() const {
    for (const auto& c : children_) {
      const auto& r = c->report.value;
      if (!r || r->peers == 0) return false;
    }
    const auto& m = mother_report_.value;
    return m && m->peers >= children_.size();
  }

  // The world's own mission: a retrieve only or a deploy only as the mother's action goal
  // (she names the mission), a mixed one on mother/mission with the world's docking id.
  bool StartMission() {
    const control::StationMission& m = team_.mission;
    if (m.retrieve_mask != 0 && m.deploy_mask != 0) {
      docking_id_ = io::NewDockingId();
      mission_msg_.docking_id = docking_id_;
      publish_mission_ = true;
      return true;
    }
    const std::vector<std::uint32_t> children = tp::MissionChildren(m);
    std::vector<std::uint8_t> ids(children.begin(), children.end());
    const tp::GoalId goal_id = tp::detail::RandomGoalId();
    std::optional<bool> accepted;
    const char* action = m.retrieve_mask != 0 ? "mother/retrieve" : "mother/deploy";
    if (m.retrieve_mask != 0) {
      if (!retrieve_.WaitForServer(node_.wait_s)) return NoServer(action);
      tp::RetrieveAction::Goal g{};
      tp::PointChildIds(ids, &g);
      std::string policy = control::ToString(m.policy);
      g.policy = policy.data();
      accepted = retrieve_.SendGoal(goal_id, g, 5.0);
    } else {
      if (!deploy_.WaitForServer(node_.wait_s)) return NoServer(action);
      tp::DeployAction::Goal g{};
      tp::PointChildIds(ids, &g);
      accepted = deploy_.SendGoal(goal_id, g, 5.0);
    }
    if (!accepted || !*accepted) {
      std::fprintf(stderr, "%s: the mother %s the goal on /%s\n", log_,
                   accepted ? "rejected" : "did not answer", action);
      return false;
    }
    docking_id_ = 0;  // hers: adopted from mother/mission/active
    publish_mission_ = false;
    return true;
  }

  bool NoServer(const char* action) const {
    std::fprintf(stderr, "%s: no action server /%s after %g s (an older `mdock mother`?)\n", log_,
                 action, node_.wait_s);
    return false;
  }

  // The mission she announces on mother/mission/active: a new one (or, for the world's
  // mixed mission, the one it published) is adopted: its docking id stamps every platform
  // reading from now on, and the world is set up for its jobs.
  WorldNodeEnd WaitForMission() {
    const double wait_until = tp::SteadySeconds() + node_.wait_s;
    for (;;) {
      if (tp::StopRequested()) {
        std::fprintf(stderr, "%s: interrupted while waiting for a mission\n", log_);
        return WorldNodeEnd::kInterruptedWaiting;
      }
      if (!node_.serve && tp::SteadySeconds() > wait_until) {
        std::fprintf(stderr, "%s: the mother announced no mission on rt/%s after %g s\n", log_,
                     tp::TopicName(tp::topics::kActiveMission, node_.ns).c_str(), node_.wait_s);
        return WorldNodeEnd::kNoRobots;
      }
      PublishWaiting();
      tp::SleepSeconds(0.05);
      Drain();
      const std::optional<tp::MissionMessage> m =
          active_.TakeNew(publish_mission_ ? docking_id_ : 0, &counts_.bad_messages);
      if (m) {
        Adopt(*m);
        return WorldNodeEnd::kJudged;
      }
    }
  }

  void Adopt(const tp::MissionMessage& m) {
    docking_id_ = m.docking_id;
    if (missions_ > 0) counts_ = TransportCounts{};  // each served mission's own
    counts_.docking_id = docking_id_;
    mission_msg_ = m;
    station_.reset();
    if (m.mission.retrieve_mask != team_.mission.retrieve_mask ||
        m.mission.deploy_mask != team_.mission.deploy_mask ||
        m.mission.policy != team_.mission.policy || missions_ > 0) {
      team_.mission = m.mission;
      result_.record = sim::TeamRecord{};
      world_ = std::make_unique<sim::TeamWorld>(config_, team_,
                                                node_.record ? &result_.record : nullptr);
      for (std::size_t i = 0; i < children_.size(); ++i) {
        world_->RecordState(world_->id(i), control::ToString(control::ChildState::kLinking));
        children_[i]->recorded.reset();
      }
    }
    ++missions_;
    std::fprintf(stderr, "%s: mission %u: retrieve 0x%x, deploy 0x%x, %s\n", log_, docking_id_,
                 m.mission.retrieve_mask, m.mission.deploy_mask,
                 control::ToString(m.mission.policy));
  }
  // Every child on this docking and heard by the mother's features readers, the mother
  // on it too (her platform reading carries its id) with every child's writer matched.
  bool RobotsReady() const {
    for (const auto& c : children_) {
      const auto& r = c->report.value;
      if (!r || r->docking_id != docking_id_ || r->peers == 0) return false;
    }
    const auto& m = mother_report_.value;
    return m && m->docking_id == docking_id_ && m->peers >= children_.size();
  }

  bool StationReady() const { return station_ && station_->docking_id == docking_id_; }

  // Her capsule sensors' reading of the bodies: the child in each capsule, 0 empty.
  static std::array<std::uint8_t, control::kMaxCapsules> CapsulesSensed(
      const std::vector<sim::TeamChildStart>& bodies) {
    std::array<std::uint8_t, control::kMaxCapsules> sensed{};
    for (const sim::TeamChildStart& b : bodies)
      if (b.capsule >= 0) sensed[b.capsule] = static_cast<std::uint8_t>(b.id);
    return sensed;
  }

  // The world follows her capsule records (a capsule she empties puts its child on the
  // platform), so records that start unlike her sensors move children: said, once.
  void WarnIfCapsulesDisagree() const {
    const auto sensed = CapsulesSensed(world_->Bodies());
    const auto& recorded = station_->station.capsule_child;
    for (int k = 0; k < config_.world.station.capsules && k < control::kMaxCapsules; ++k) {
      if (recorded[k] == sensed[k]) continue;
      std::fprintf(stderr,
                   "%s: mission %u: her station records capsule %d holding child %u, her sensors "
                   "read child %u (0: empty); the world follows her records\n",
                   log_, docking_id_, k + 1, recorded[k], static_cast<unsigned>(sensed[k]));
    }
  }

  template <class Ready>
  // for_station: what is awaited is her station's report of the mission (else the robots).
  WorldNodeEnd WaitFor(Ready ready, bool for_station, const char* what) {
    const double wait_until = tp::SteadySeconds() + node_.wait_s;
    while (!ready()) {
      if (tp::StopRequested()) {
        std::fprintf(stderr, "%s: interrupted while waiting for %s\n", log_, what);
        return WorldNodeEnd::kInterruptedWaiting;
      }
      if (tp::SteadySeconds() > wait_until) {
        ReportMissing(for_station);
        return WorldNodeEnd::kNoRobots;
      }
      PublishWaiting();
      tp::SleepSeconds(0.05);
      Drain();
    }
    return WorldNodeEnd::kJudged;
  }

  // While no step runs: the platform readings (her capsule sensors among them), with the
  // docking id, and the world's own mission when it has one to give.
  void PublishWaiting() {
    tp::PlatformReading waiting;
    waiting.docking_id = docking_id_;
    const std::vector<sim::TeamChildStart> bodies = world_->Bodies();
    waiting.capsule_child = CapsulesSensed(bodies);
    const double stamp_s = tp::WallSeconds();
    mother_platform_.Write(tp::WireFromPlatformReading(waiting, stamp_s));
    for (std::size_t i = 0; i < children_.size(); ++i) {
      tp::PlatformReading r = waiting;
      r.child_held = bodies[i].capsule >= 0;
      children_[i]->platform.Write(tp::WireFromPlatformReading(r, stamp_s));
    }
    if (publish_mission_) mission_.Write(tp::WireFromMission(mission_msg_, stamp_s));
  }

  void ReportMissing(bool for_station) const {
    char after[32];
    std::snprintf(after, sizeof after, "%g s", node_.wait_s);
    if (for_station) {
      std::fprintf(stderr,
                   "%s: the mother's station did not report mission %u on rt/%s after %s (her "
                   "log says why)\n",
                   log_, docking_id_, tp::TopicName(tp::topics::kStationState, node_.ns).c_str(),
                   after);
      return;
    }
    // The processes not there first, then those not on this docking, then the links.
    for (std::size_t i = 0; i < children_.size(); ++i) {
      const std::uint32_t id = world_->id(i);
      if (children_[i]->report.value) continue;
      std::fprintf(stderr,
                   "%s: no child %u after %s (no task state on rt/%s; start `mdock child --id %u` "
                   "on the same ROS_DOMAIN_ID)\n",
                   log_, id, after,
                   tp::TopicName(tp::topics::kChildTaskState, node_.ns, id).c_str(), id);
      return;
    }
    const auto& m = mother_report_.value;
    if (!m) {
      std::fprintf(stderr,
                   "%s: no mother after %s (no task state on rt/%s; start `mdock mother` on the "
                   "same ROS_DOMAIN_ID)\n",
                   log_, after, tp::TopicName(tp::topics::kMotherTaskState, node_.ns).c_str());
      return;
    }
    for (std::size_t i = 0; i < children_.size(); ++i) {
      const std::uint32_t id = world_->id(i);
      if (children_[i]->report.value->docking_id == docking_id_) continue;
      std::fprintf(stderr, "%s: child %u did not take up this docking (no rt/%s?) after %s\n", log_,
                   id, tp::TopicName(tp::topics::kChildPlatformState, node_.ns, id).c_str(), after);
      return;
    }
    if (m->docking_id != docking_id_) {
      std::fprintf(stderr, "%s: the mother did not take up this docking (no rt/%s?) after %s\n",
                   log_, tp::TopicName(tp::topics::kPlatformState, node_.ns).c_str(), after);
      return;
    }
    for (std::size_t i = 0; i < children_.size(); ++i) {
      const std::uint32_t id = world_->id(i);
      if (children_[i]->report.value->peers > 0) continue;
      std::fprintf(stderr, "%s: child %u and the mother do not see each other on rt/%s after %s\n",
                   log_, id, tp::TopicName(tp::topics::kChildFeatures, node_.ns, id).c_str(),
                   after);
      return;
    }
    std::fprintf(stderr, "%s: the mother hears %u of the %zu children's features after %s\n", log_,
                 m->peers, children_.size(), after);
  }

  WorldNodeEnd CheckRobots() const {
    for (std::size_t i = 0; i <= children_.size(); ++i) {
      const bool is_child = i < children_.size();
      const tp::TaskReport& r = is_child ? *children_[i]->report.value : *mother_report_.value;
      const std::string robot = is_child ? "child --id " + std::to_string(world_->id(i)) : "mother";
      if (r.mode != team_.mode) {
        std::fprintf(stderr, "%s: --mode %s, but mdock %s runs %s (give all the same --mode)\n",
                     log_, control::ToString(team_.mode), robot.c_str(), control::ToString(r.mode));
        return WorldNodeEnd::kRobotsRefused;
      }
      if (is_child && r.child_state() != control::ChildState::kLinking) {
        std::fprintf(stderr, "%s: mdock %s is in %s, not linking, on a new docking\n", log_,
                     robot.c_str(), control::ToString(r.child_state()));
        return WorldNodeEnd::kRobotsRefused;
      }
    }
    return WorldNodeEnd::kJudged;
  }

  void Drain() {
    const double now = tp::SteadySeconds();
    wire::Twist twist{};
    for (auto& c : children_) {
      while (c->cmd_vel.Take(&twist)) c->command = {tp::ChildCommandFromTwist(twist), now};
      io::TakeTaskReports(c->task_state, tp::Robot::kChild, now, c->report, counts_.bad_messages);
    }
    while (mother_cmd_.Take(&twist)) mother_omega_ = {twist.angular.z, now};
    while (platform_cmd_.Take(platform_cmd_msg_.get())) {
      PlatformOrder order;
      if (tp::PlatformCommandFromWire(*platform_cmd_msg_, &order.command, &order.capsule)) {
        platform_ = {order, now};
      } else {
        ++counts_.bad_messages;
      }
    }
    while (station_state_.Take(station_msg_.get())) {
      tp::StationReport report;
      if (tp::StationFromWire(*station_msg_, &report)) {
        if (report.docking_id == docking_id_) station_ = std::move(report);
      } else {
        ++counts_.bad_messages;
      }
    }
    while (status_.Take(status_msg_.get())) {
      control::MotherStatus st;
      if (tp::MotherStatusFromWire(*status_msg_, &st)) {
        mother_status_ = {st, now};
      } else {
        ++counts_.bad_messages;
      }
    }
    io::TakeTaskReports(mother_state_, tp::Robot::kMother, now, mother_report_,
                        counts_.bad_messages);
  }

  bool RunSteps() {
    start_s_ = tp::SteadySeconds();
    for (;;) {
      if (tp::StopRequested()) return true;
      PublishStep();
      const double step_end_s = start_s_ + (world_->frame() + 1) * world_->dt_s();
      if (tp::SteadySeconds() > step_end_s) ++counts_.late_steps;
      do {
        tp::SleepSeconds(std::max(0.0, std::min(0.002, step_end_s - tp::SteadySeconds())));
        Drain();
      } while (tp::SteadySeconds() < step_end_s && !tp::StopRequested());
      if (EndStep()) return false;
      if (mother_status_.value && mother_status_.value->halted) {
        std::fprintf(stderr, "%s: mission %u canceled: every robot holds still\n", log_,
                     docking_id_);
        canceled_ = true;
        return false;
      }
    }
  }

  void PublishStep() {
    world_->BeginStep(station_->station);
    const double stamp_s = tp::WallSeconds();
    for (std::size_t i = 0; i < children_.size(); ++i) {
      if (!world_->active(i)) continue;
      ChildIo& c = *children_[i];
      const sim::TeamChildSensors s = world_->SenseChild(i);
      const control::OdometryPose pose = control::IntegrateOdometry(
          {c.pose.x_m, c.pose.y_m, c.pose.yaw_rad}, s.odometry.distance_m, s.odometry.yaw_rad);
      c.pose = {pose.x_m, pose.y_m, util::WrapToPi(pose.yaw_rad),
                s.odometry.distance_m / world_->dt_s(), s.odometry.yaw_rad / world_->dt_s()};
      c.odometry.Write(tp::WireFromOdometry(c.pose, stamp_s));
      tp::PlatformReading platform = s.platform;
      platform.docking_id = docking_id_;
      c.platform.Write(tp::WireFromPlatformReading(platform, stamp_s));
      if (!s.on_floor) continue;  // in a capsule: no camera, no ring
      c.proximity.Write(tp::WireFromRangeScan(
          s.proximity, config_.world.child.proximity.max_range_m, kChildBase, stamp_s, &c.scan));
      PublishImage(c, *s.image, stamp_s);
    }
    const sim::TeamMotherSensors m = world_->SenseMother();
    tp::PlanarOdometry yaw;
    yaw.yaw_rad = m.yaw_rad;
    mother_odometry_.Write(tp::WireFromOdometry(yaw, stamp_s));
    tp::PlatformReading platform = m.platform;
    platform.docking_id = docking_id_;
    mother_platform_.Write(tp::WireFromPlatformReading(platform, stamp_s));
    mother_proximity_.Write(tp::WireFromRangeScan(m.proximity,
                                                  config_.world.mother.proximity.max_range_m,
                                                  kMotherBase, stamp_s, &mother_scan_));
  }

  void PublishImage(ChildIo& c, const cv::Mat& bgr, double stamp_s) {
    const wire::Image image = io::ImageMessage(bgr, stamp_s);
    c.image.Write(image);
    counts_.image_bytes += image.data._length;
    ++counts_.images_published;
  }

  // The step's commands (zero for a silent robot), the records, the judge, the move.
  bool EndStep() {
    const double now = tp::SteadySeconds();
    for (std::size_t i = 0; i < children_.size(); ++i) {
      ChildIo& c = *children_[i];
      const std::optional<control::ChildCommand> cmd =
          c.command.Fresh(now, node_.command_timeout_s);
      if (!cmd && world_->active(i)) ++counts_.stale_child_command_steps;
      step_.child_commands[i] = cmd.value_or(control::ChildCommand{});
      RecordChild(i);
    }
    const std::optional<double> omega = mother_omega_.Fresh(now, node_.command_timeout_s);
    if (!omega) ++counts_.stale_mother_command_steps;
    step_.mother.omega_radps = omega.value_or(0.0);
    // The platform keeps the level of the last order (a held order changes nothing).
    step_.mother.platform =
        platform_.value ? platform_.value->command : control::PlatformCommand::kHold;
    step_.mother.platform_capsule = platform_.value ? platform_.value->capsule : -1;
    // What she tells the children: whom she releases, and whether her ring holds her turn.
    const std::optional<control::MotherStatus> status =
        mother_status_.Fresh(now, node_.command_timeout_s);
    step_.mother.release_child_id = status ? status->release_child_id : 0;
    step_.mother.release_park = status ? status->release_park : control::ParkTarget{};
    step_.mother.sweep_blocked = status && status->sweep_blocked;
    step_.station = &station_->station;
    RecordStation();
    return world_->EndStep(step_);
  }

  // A child's transitions as its reports show them, and eq. 8's truth at its entry into
  // directed (up to a step after its decision: the report's transit).
  void RecordChild(std::size_t i) {
    ChildIo& c = *children_[i];
    if (!c.report.value) return;
    const tp::TaskReport& r = *c.report.value;
    if (c.recorded && r.state != c.recorded->state) {
      const std::uint32_t id = world_->id(i);
      world_->Event("child_" + std::to_string(id), control::ToString(c.recorded->child_state()),
                    control::ToString(r.child_state()), r.cause);
      world_->RecordState(id, control::ToString(r.child_state()));
      if (r.child_state() == control::ChildState::kDirected) world_->RecordDirectedEntry(i);
    }
    c.recorded = r;
  }

  // Her transitions as her reports show them: the station's, and the serve's machine's
  // (as "mother", as `mdock team` logs them); the states' rows for the Gantt chart.
  void RecordStation() {
    const control::StationTaskState& st = station_->station;
    if (st.state != last_station_.state) {
      std::string cause = station_->cause;
      if (st.current != 0) cause += " (child " + std::to_string(st.current) + ")";
      world_->Event("station", control::ToString(last_station_.state), control::ToString(st.state),
                    cause);
    } else if (st.state == control::StationState::kServing &&
               st.mother.state != last_station_.mother.state) {
      world_->Event("mother", control::ToString(last_station_.mother.state),
                    control::ToString(st.mother.state), station_->cause);
    }
    last_station_ = st;
    const std::string state = sim::StationStateName(st);
    if (state == last_station_state_) return;
    world_->RecordState(0, state);
    last_station_state_ = state;
  }

  void DrainFinalReports() {
    const double drain_until = tp::SteadySeconds() + 0.5;
    while (tp::SteadySeconds() < drain_until) {
      tp::SleepSeconds(0.02);
      Drain();
    }
  }

  void Summarise(bool interrupted) {
    counts_.wall_s = tp::SteadySeconds() - start_s_;
    std::vector<sim::TeamChildReport> reports;
    for (const auto& c : children_) {
      const tp::TaskReport& r = *c->report.value;
      reports.push_back({r.child_state(), r.failure, r.cause, static_cast<int>(r.retries)});
    }
    result_.summary = world_->Summarise(station_->station, reports);
    result_.summary.wall_time_s = counts_.wall_s;
    if (canceled_) {
      result_.summary.success = false;
      result_.summary.failure = sim::RunFailure::kInterrupted;
      result_.summary.failure_detail = "the mission's goal was canceled";
      canceled_ = false;
    }
    if (interrupted) {
      result_.summary.success = false;
      result_.summary.failure = sim::RunFailure::kInterrupted;
      result_.summary.failure_detail = "mdock world stopped by a signal";
      result_.summary.time_s = world_->time_s();
    }
    result_.simulated_s = world_->time_s();
    result_.transport = counts_;
  }

  struct PlatformOrder {
    control::PlatformCommand command = control::PlatformCommand::kHold;
    int capsule = -1;
  };

  const sim::WorldConfig& config_;
  sim::TeamOptions team_;  // the mission under way, from where the bodies are
  const WorldNodeOptions& node_;
  TeamMissionReport on_mission_;
  const char* log_;
  TeamWorldNodeResult& result_;
  tp::Participant participant_;
  tp::Writer<wire::PlatformState> mother_platform_;
  tp::Writer<wire::LaserScan> mother_proximity_;
  tp::Writer<wire::Odometry> mother_odometry_;
  tp::Writer<wire::StationMission> mission_;
  tp::Reader<wire::Twist> mother_cmd_;
  tp::Reader<wire::PlatformCommand> platform_cmd_;
  tp::Reader<wire::StationState> station_state_;
  tp::Reader<wire::MotherStatus> status_;
  tp::Reader<wire::TaskState> mother_state_;
  tp::Sample<wire::MotherStatus> status_msg_;
  Latest<control::MotherStatus> mother_status_;
  tp::Sample<wire::PlatformCommand> platform_cmd_msg_;
  tp::Sample<wire::StationState> station_msg_;
  io::ActiveMission active_;
  tp::ActionClient<tp::RetrieveAction> retrieve_;
  tp::ActionClient<tp::DeployAction> deploy_;
  bool publish_mission_ = false;
  int missions_ = 0;
  bool canceled_ = false;
  std::unique_ptr<sim::TeamWorld> world_;
  std::vector<std::unique_ptr<ChildIo>> children_;
  std::array<float, robot::RangeScan::kMaxBeams> mother_scan_{};
  Latest<double> mother_omega_;
  Latest<PlatformOrder> platform_;
  Latest<tp::TaskReport> mother_report_;
  std::optional<tp::StationReport> station_;
  control::StationTaskState last_station_;  // as the records last saw it
  std::string last_station_state_;
  tp::MissionMessage mission_msg_;
  sim::TeamStepInputs step_;
  TransportCounts counts_;
  std::uint32_t docking_id_ = 0;
  double start_s_ = 0.0;
};

}  // namespace

TeamWorldNodeResult RunTeamWorldNode(const sim::WorldConfig& config, const sim::TeamOptions& team,
                                     const WorldNodeOptions& node_options,
                                     const TeamMissionReport& on_mission) {
  return io::RunNode<TeamWorldNode, TeamWorldNodeResult>(node_options.log_name, config, team,
                                                         node_options, on_mission);
}

}  // namespace mdock::world_node
