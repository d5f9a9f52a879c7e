#include "mdock/transport/mother_node.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mdock/geometry/pose_from_features.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/robot/mother_robot.hpp"
#include "mdock/robot/robot_config.hpp"
#include "mdock/robot/station_robot.hpp"
#include "mdock/robot/team_geometry.hpp"
#include "mdock/transport/action_server.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/mission_goal.hpp"
#include "mdock/transport/mission_report.hpp"
#include "mdock/transport/node_runtime.hpp"
#include "mdock/transport/team_codec.hpp"
#include "mdock/transport/topics.hpp"

namespace mdock::transport {

namespace {

// What the receive thread hands the mother's loop: the newest features message, when it
// arrived, and the counts, under a lock.
struct FeatureInbox {
  std::uint32_t expected_id = 0;  // a team child's inbox takes that child's messages only
  std::mutex mutex;
  control::FeatureMessage latest;
  bool fresh = false;                    // arrived since the loop last looked
  double latest_arrival_steady_s = 0.0;  // on this computer's monotonic clock
  std::uint32_t taken = 0, malformed = 0, take_errors = 0;
  // Taken and overwritten before the loop looked (her robot steps on the newest alone), or
  // cleared unread when a mission began: what became of every taken message not stepped on.
  std::uint32_t superseded = 0, cleared = 0;
  std::uint32_t stepped = 0;  // read by her station's step (a team child's inbox)
  std::vector<double> latency_ms;

  FeatureInbox() { latency_ms.reserve(1 << 16); }

  static void OnData(const Reader<wire::ImageFeatures>& reader, void* context) {
    auto* inbox = static_cast<FeatureInbox*>(context);
    Sample<wire::ImageFeatures> sample;
    dds_time_t source_ns = 0;
    try {
      while (reader.Take(sample.get(), &source_ns)) inbox->Accept(*sample, source_ns);
    } catch (const std::exception&) {
      // On DDS's thread nothing may escape; the message is lost, and counted.
      const std::lock_guard<std::mutex> lock(inbox->mutex);
      ++inbox->take_errors;
    }
  }

  void Accept(const wire::ImageFeatures& wire, dds_time_t source_ns) {
    const double arrival_s = WallSeconds();
    const double arrival_steady_s = SteadySeconds();
    control::FeatureMessage m;
    const bool ok = FeatureMessageFromWire(wire, &m) && m.child_id == expected_id;
    const std::lock_guard<std::mutex> lock(mutex);
    if (!ok) {
      ++malformed;
      return;
    }
    ++taken;
    if (latency_ms.size() < latency_ms.capacity()) {
      latency_ms.push_back((arrival_s - static_cast<double>(source_ns) * 1e-9) * 1000.0);
    }
    if (fresh) ++superseded;
    latest = m;
    latest_arrival_steady_s = arrival_steady_s;
    fresh = true;
  }
};

// Her team's side: the mission she is given, one features inbox per child (each on its
// own namespace), her heading and her station; she runs robot::StationRobot while the
// world's docking is the mission's, and her single-child robot otherwise.
struct TeamSide {
  TeamSide(const Participant& p, const std::string& ns)
      : mission_in(MakeReader(p, topics::kStationMission, ns)),
        odometry_in(MakeReader(p, topics::kMotherOdometry, ns)),
        status_out(MakeWriter(p, topics::kMotherStatus, ns)),
        station_out(MakeWriter(p, topics::kStationState, ns)),
        active_out(MakeWriter(p, topics::kActiveMission, ns)) {
    for (int i = 0; i < control::kMaxTeamChildren; ++i) {
      const auto id = static_cast<std::uint32_t>(i + 1);
      inboxes[i].expected_id = id;
      features_in.emplace_back(MakeReader(p, topics::kChildFeatures, ns, id));
    }
  }
  std::uint32_t MatchedWriters() const {
    std::uint32_t n = 0;
    for (const auto& r : features_in) n += r.MatchedWriters();
    return n;
  }

  Reader<wire::StationMission> mission_in;
  Reader<wire::Odometry> odometry_in;
  Writer<wire::MotherStatus> status_out;
  Writer<wire::StationState> station_out;
  Writer<wire::StationMission> active_out;
  std::array<FeatureInbox, control::kMaxTeamChildren> inboxes;
  std::vector<Reader<wire::ImageFeatures>> features_in;
  Sample<wire::StationMission> mission_msg;
  Sample<wire::Odometry> odometry_msg;
  std::optional<MissionMessage> mission;  // the latest taken up
  std::optional<robot::StationRobot> station;
  double yaw_rad = 0.0;
  std::string cause = "mission started";
  std::uint32_t steps = 0;
};

// Each action's goal as the mission request she plans from (mission_goal.hpp).
std::vector<std::uint32_t> ChildIds(const dds_sequence_uint8& ids) {
  return std::vector<std::uint32_t>(ids._buffer, ids._buffer + ids._length);
}

MissionRequest RequestOf(const RetrieveAction::Goal& g) {
  MissionRequest r;
  r.kind = MissionKind::kRetrieve;
  r.child_ids = ChildIds(g.child_ids);
  r.all = g.all;
  r.policy = g.policy ? g.policy : "";
  return r;
}

// Her geometry's park area: outside her gate by the child's half diagonal (she turns after
// a release), reached from the undock point without coming within that of her footprint.
ParkArea ParkAreaOf(const robot::RobotConfig& config, const control::Calibration& calibration) {
  const robot::TeamGeometry& t = config.team;
  const control::ChildTaskParams child =
      robot::ChildTaskParamsFor(config, calibration, control::DockingMode::kCoordinated);
  const double half_diagonal_m = std::hypot(t.child_length_m, t.child_width_m) / 2.0;
  ParkArea a;
  a.clearance_m = half_diagonal_m + config.margins.gate_margin_m;
  a.min_radius_m = robot::GateRadiusM(config) + half_diagonal_m;
  a.undock_x_m = child.docked_x_M_m - child.undock_distance_m;
  a.footprint_min_x_m = robot::LayOutStation(t).entrance_x_m;
  a.footprint_max_x_m = t.mother_body_length_m / 2.0;
  a.footprint_half_width_m = std::max(t.mother_body_width_m, t.station_entrance_width_m +
                                                                 2.0 * t.station_wall_thickness_m) /
                             2.0;
  return a;
}

MissionRequest RequestOf(const DeployAction::Goal& g) {
  MissionRequest r;
  r.kind = MissionKind::kDeploy;
  r.child_ids = ChildIds(g.child_ids);
  r.all = g.all;
  for (std::uint32_t i = 0; i < g.target_poses._length; ++i) {
    const auto& p = g.target_poses._buffer[i];
    r.target_poses.push_back({true, p.x, p.y, p.theta});
  }
  return r;
}

template <class OneChildGoal>
MissionRequest OneChildRequest(MissionKind kind, const OneChildGoal& g) {
  MissionRequest r;
  r.kind = kind;
  r.child_ids = {g.child_id};
  return r;
}
MissionRequest RequestOf(const DockAction::Goal& g) {
  return OneChildRequest(MissionKind::kDock, g);
}
MissionRequest RequestOf(const UndockAction::Goal& g) {
  return OneChildRequest(MissionKind::kUndock, g);
}

// The four actions she serves, and the one goal she runs (a second is rejected: busy).
struct ActionSide {
  ActionSide(const Participant& p, const std::string& ns)
      : retrieve(p, NamespacedName(RetrieveAction::kRosName, ns)),
        deploy(p, NamespacedName(DeployAction::kRosName, ns)),
        dock(p, NamespacedName(DockAction::kRosName, ns)),
        undock(p, NamespacedName(UndockAction::kRosName, ns)) {}

  ActionServer<RetrieveAction> retrieve;
  ActionServer<DeployAction> deploy;
  ActionServer<DockAction> dock;
  ActionServer<UndockAction> undock;
  struct Running {
    MissionKind kind = MissionKind::kRetrieve;
    GoalId id{};
    std::uint32_t mission_id = 0;
    bool single = false;  // a child alone's docking (Dock of child 0)
    bool begun = false;   // single: her robot took the docking up
    double accepted_steady_s = 0.0;
  };
  // A child alone's docking not taken up by then (no platform reading with its id) ends.
  static constexpr double kTakeUpS = 30.0;
  std::optional<Running> running;
  // A goal accepted and not yet begun. A goal naming a child or a capsule she has not heard
  // of yet is planned again each step for kDiscoveryGraceS after it arrived: processes
  // started together discover each other within a second or two, and a request sent at
  // once should not be refused for that.
  static constexpr double kDiscoveryGraceS = 3.0;
  std::optional<std::pair<Running, MissionRequest>> arrived;
  bool arrived_cancel_asked = false;
  bool cancel_asked = false;
  double last_feedback_s = -1e9;
  ChildObservations seen;
};

class MotherNode {
 public:
  MotherNode(const robot::RobotConfig& config, const control::Calibration& calibration,
             control::DockingMode mode, const MotherNodeOptions& options)
      : config_(config),
        calibration_(calibration),
        park_area_(ParkAreaOf(config, calibration)),
        robot_(config, calibration, mode),
        options_(options),
        log_(options_.log_name.c_str()),
        period_s_(1.0 / config.camera_rate_hz),
        cmd_vel_(MakeWriter(participant_, topics::kMotherCmdVel, options.ns)),
        platform_out_(MakeWriter(participant_, topics::kPlatformCommand, options.ns)),
        state_(MakeWriter(participant_, topics::kMotherTaskState, options.ns)),
        features_in_(MakeReader(participant_, topics::kChildFeatures, options.ns)),
        platform_in_(MakeReader(participant_, topics::kPlatformState, options.ns)),
        proximity_in_(MakeReader(participant_, topics::kMotherProximity, options.ns)),
        team_(participant_, options.ns),
        actions_(participant_, options.ns) {}

  void Run(MotherNodeReport* report) {
    const ZeroOnExit zero_on_exit(cmd_vel_);
    features_in_.SetDataAvailable(&FeatureInbox::OnData, &inbox_);
    FeatureInbox::OnData(features_in_, &inbox_);  // what arrived before the callback was set
    for (int i = 0; i < control::kMaxTeamChildren; ++i) {
      team_.features_in[i].SetDataAvailable(&FeatureInbox::OnData, &team_.inboxes[i]);
      FeatureInbox::OnData(team_.features_in[i], &team_.inboxes[i]);
    }
    double next_step_s = SteadySeconds();
    while (!StopRequested()) {
      SleepSeconds(std::min(0.02, next_step_s - SteadySeconds()));
      const double now = SteadySeconds();
      if (now < next_step_s) continue;
      next_step_s = std::max(next_step_s + period_s_, now);  // no burst after a stall
      StepOnce(now);
    }
    // A goal still running ends: she stops (preempted), and says so to its client.
    if (actions_.running) EndGoal(GoalEvent::kAbort, MissionError::kPreempted);
    // Zero velocity (zero_on_exit, at the end of this scope) and the platform held.
    platform_out_.Write(WireFromPlatformCommand(control::PlatformCommand::kHold, WallSeconds()));
    platform_out_.WaitForAcks(DDS_MSECS(200));
    features_in_.SetDataAvailable(nullptr, nullptr);
    for (auto& r : team_.features_in) r.SetDataAvailable(nullptr, nullptr);
    Report(report);
    if (TeamMode()) {
      std::fprintf(stderr, "%s: stopped in %s; zero velocity\n", log_,
                   control::ToString(team_.station->task().state));
    } else {
      std::fprintf(stderr, "%s: stopped in %s; zero velocity\n", log_,
                   control::ToString(robot_.task().state));
    }
  }

 private:
  // A team's mission is under way while the world's docking is the mission's.
  bool TeamMode() const {
    return team_.station && active_ && active_->docking_id == team_.mission->docking_id &&
           (platform_.docking_id == 0 || platform_.docking_id == team_.mission->docking_id);
  }

  void StepOnce(double now) {
    DrainSensors();
    PollActions(now);
    if (halted_) {
      StepHalted();
    } else if (TeamMode()) {
      StepStation(now);
    } else {
      StepSingle(now);
    }
    UpdateGoal(now);
    if (MissionUnderWay()) team_.active_out.Write(WireFromMission(*active_, WallSeconds()));
  }

  // Her mission is announced while it is under way (a world adopts what it hears): its
  // goal running, or her station on it and not done, and not canceled.
  bool MissionUnderWay() const {
    if (!active_ || halted_) return false;
    if (actions_.running && actions_.running->mission_id == active_->docking_id) return true;
    return team_.station && team_.mission && team_.mission->docking_id == active_->docking_id &&
           team_.station->task().state != control::StationState::kDone;
  }

  // ---- the actions ----

  template <class A>
  void PollServer(ActionServer<A>& server) {
    server.Poll(
        [&](const GoalId& id, const typename A::Goal& goal) {
          const MissionRequest request = RequestOf(goal);
          if (actions_.running || actions_.arrived) {
            std::fprintf(stderr, "%s: %s goal %s rejected: busy with another goal\n", log_,
                         ToString(request.kind), ToString(id).c_str());
            return false;
          }
          ActionSide::Running r;
          r.kind = request.kind;
          r.id = id;
          r.accepted_steady_s = SteadySeconds();
          actions_.arrived = std::make_pair(r, request);
          actions_.arrived_cancel_asked = false;
          return true;
        },
        [&](const GoalId& id) {
          if (actions_.arrived && actions_.arrived->first.id == id) {
            actions_.arrived_cancel_asked = true;
            return true;
          }
          const bool ours = actions_.running && actions_.running->id == id;
          if (ours) actions_.cancel_asked = true;
          return ours;
        });
  }

  void PollActions(double now) {
    PollServer(actions_.retrieve);
    PollServer(actions_.deploy);
    PollServer(actions_.dock);
    PollServer(actions_.undock);
    if (!actions_.arrived) return;
    // Copies, not a structured binding: C++17 lambdas cannot capture those (clang refuses).
    const ActionSide::Running goal = actions_.arrived->first;
    const MissionRequest request = actions_.arrived->second;
    if (actions_.arrived_cancel_asked) {
      actions_.arrived.reset();
      WithServer(goal.kind, [&](auto& server) {
        server.Finish(goal.id, GoalEvent::kCanceled,
                      RefusedResult(MissionError::kCanceled, "canceled before it began"));
      });
      std::fprintf(stderr, "%s: %s goal %s canceled before it began\n", log_, ToString(goal.kind),
                   ToString(goal.id).c_str());
      return;
    }
    MissionPlan plan = PlanMission(request, Knowledge());
    if (AwaitingDiscovery(plan.code) &&
        now - goal.accepted_steady_s < ActionSide::kDiscoveryGraceS) {
      if (FeedbackDue(now)) PublishFeedback(goal, DiscoveringFeedback(request));
      return;  // planned again next step
    }
    actions_.arrived.reset();
    BeginGoal(goal, plan);
  }

  // While a goal waits for the robots it names: "discovering", its children not heard.
  static MissionFeedback DiscoveringFeedback(const MissionRequest& request) {
    MissionFeedback f;
    f.station_state = "discovering";  // elapsed_s 0: the mission has not begun
    for (std::uint32_t id : request.child_ids) {
      ChildProgress c;
      c.child_id = id;
      c.job = "-";
      f.children.push_back(c);
    }
    return f;
  }

  // The refusals a robot or a capsule reading not yet discovered may cause.
  static bool AwaitingDiscovery(MissionError code) {
    // kCapsuleEmpty: `deploy all` before any stowed child's features writer is matched.
    return code == MissionError::kUnknownChild || code == MissionError::kCapsuleEmpty ||
           code == MissionError::kNoPlatform;
  }

  MotherKnowledge Knowledge() const {
    MotherKnowledge k;
    for (int i = 0; i < control::kMaxTeamChildren; ++i)
      k.on_network[i] = team_.features_in[i].MatchedWriters() > 0;
    k.single_child_on_network = features_in_.MatchedWriters() > 0;
    k.platform_heard = platform_heard_;
    k.capsule_child = platform_.capsule_child;
    k.capsules = options_.capsules;
    k.park_area = park_area_;
    return k;
  }

  // Calls f(server) with the server of the goal's action.
  template <class F>
  void WithServer(MissionKind kind, F f) {
    switch (kind) {
      case MissionKind::kRetrieve: f(actions_.retrieve); break;
      case MissionKind::kDeploy: f(actions_.deploy); break;
      case MissionKind::kDock: f(actions_.dock); break;
      case MissionKind::kUndock: f(actions_.undock); break;
    }
  }

  void BeginGoal(const ActionSide::Running& goal, const MissionPlan& plan) {
    if (plan.code != MissionError::kNone) {
      std::fprintf(stderr, "%s: %s goal %s aborted: %s (%u)\n", log_, ToString(goal.kind),
                   ToString(goal.id).c_str(), plan.message.c_str(),
                   static_cast<unsigned>(plan.code));
      WithServer(goal.kind, [&](auto& server) {
        server.Execute(goal.id);
        server.Finish(goal.id, GoalEvent::kAbort, RefusedResult(plan.code, plan.message));
      });
      return;
    }
    MissionMessage m;
    m.docking_id = NewDockingId(active_ ? active_->docking_id : 0);
    m.mission = plan.mission;
    m.stowed = plan.stowed;
    if (plan.single) {
      // A child alone: her single-child robot takes the docking up when the platform
      // reading carries its id (the world adopts it from mother/mission/active).
      active_ = m;
      halted_ = false;
    } else {
      TakeUpMission(m);
    }
    if (!plan.single && !team_.station) {
      WithServer(goal.kind, [&](auto& server) {
        server.Execute(goal.id);
        server.Finish(goal.id, GoalEvent::kAbort,
                      RefusedResult(MissionError::kInvalidGoal, "her station refused the mission"));
      });
      return;
    }
    actions_.running = goal;
    actions_.running->mission_id = m.docking_id;
    actions_.running->single = plan.single;
    actions_.cancel_asked = false;
    actions_.seen = ChildObservations{};
    actions_.last_feedback_s = -1e9;
    WithServer(goal.kind, [&](auto& server) { server.Execute(goal.id); });
    std::fprintf(stderr, "%s: %s goal %s accepted: mission %u\n", log_, ToString(goal.kind),
                 ToString(goal.id).c_str(), m.docking_id);
  }

  // Ends the running goal: event kSucceed, kAbort or kCanceled.
  void EndGoal(GoalEvent event, MissionError ended) {
    const ActionSide::Running goal = *actions_.running;
    actions_.running.reset();
    MissionResult result;
    if (goal.single) {
      result = ResultFromDocking(robot_.task(), actions_.seen, goal.mission_id, ended);
    } else if (team_.station && team_.mission && team_.mission->docking_id == goal.mission_id) {
      result = ResultFromStation(team_.station->task(), team_.mission->mission, actions_.seen,
                                 goal.mission_id, ended);
    } else {
      result = RefusedResult(ended, "another mission took over");  // her records are gone
      result.mission_id = goal.mission_id;
    }
    WithServer(goal.kind, [&](auto& server) { server.Finish(goal.id, event, result); });
    std::fprintf(stderr, "%s: %s goal %s %s: %s (%u)\n", log_, ToString(goal.kind),
                 ToString(goal.id).c_str(),
                 event == GoalEvent::kSucceed    ? "succeeded"
                 : event == GoalEvent::kCanceled ? "canceled"
                                                 : "aborted",
                 ToString(result.code), static_cast<unsigned>(result.code));
  }

  void UpdateGoal(double now) {
    if (!actions_.running) return;
    if (actions_.cancel_asked) {
      actions_.cancel_asked = false;
      halted_ = true;  // every robot holds still from this step on
      StepHalted();
      EndGoal(GoalEvent::kCanceled, MissionError::kCanceled);
      return;
    }
    if (actions_.running->single) {
      UpdateDocking(now);
      return;
    }
    if (!team_.station || !team_.mission ||
        team_.mission->docking_id != actions_.running->mission_id) {
      EndGoal(GoalEvent::kAbort, MissionError::kPreempted);  // another mission took over
      return;
    }
    const control::StationTaskState& st = team_.station->task();
    if (st.state == control::StationState::kDone) {
      const MissionResult r = ResultFromStation(st, team_.mission->mission, actions_.seen,
                                                actions_.running->mission_id);
      EndGoal(r.code == MissionError::kNone ? GoalEvent::kSucceed : GoalEvent::kAbort,
              MissionError::kNone);
      return;
    }
    if (FeedbackDue(now)) {
      PublishFeedback(
          *actions_.running,
          FeedbackFromStation(st, team_.mission->mission, actions_.seen,
                              control::StationStateName(st), actions_.running->mission_id));
    }
  }

  // A child alone's docking: done when her robot holds the child on the raised platform,
  // failed with her machine; preempted when the platform moves on to another docking.
  void UpdateDocking(double now) {
    ActionSide::Running& goal = *actions_.running;
    const bool on_it = robot_.docking_id() == goal.mission_id;
    if (!on_it) {
      if (goal.begun) {
        EndGoal(GoalEvent::kAbort, MissionError::kPreempted);
      } else if (now - goal.accepted_steady_s > ActionSide::kTakeUpS) {
        // Nothing stamps its id on the platform reading (no world, no platform driver).
        EndGoal(GoalEvent::kAbort, MissionError::kTimeout);
      }
      return;
    }
    goal.begun = true;
    const control::MotherState state = robot_.task().state;
    if (state == control::MotherState::kHolding || state == control::MotherState::kFailed) {
      EndGoal(state == control::MotherState::kHolding ? GoalEvent::kSucceed : GoalEvent::kAbort,
              MissionError::kNone);
      return;
    }
    if (FeedbackDue(now))
      PublishFeedback(goal, FeedbackFromDocking(robot_.task(), actions_.seen, goal.mission_id));
  }

  bool FeedbackDue(double now) {
    if (now - actions_.last_feedback_s < 0.2) return false;  // 5 Hz
    actions_.last_feedback_s = now;
    return true;
  }

  void PublishFeedback(const ActionSide::Running& goal, const MissionFeedback& f) {
    WithServer(goal.kind, [&](auto& server) { server.PublishFeedback(goal.id, f); });
  }

  // Her mission's goal was canceled: zero turn, the platform held, every child told to
  // hold still (MotherStatus.halted), until a new mission.
  void StepHalted() {
    const double stamp_s = WallSeconds();
    cmd_vel_.Write(TwistFromMotherOmega(0.0));
    platform_out_.Write(WireFromPlatformCommand(control::PlatformCommand::kHold, stamp_s));
    control::MotherStatus status;
    status.seq = ++single_status_seq_;
    status.stamp_s = stamp_s;
    status.halted = true;
    status.station_state =
        team_.station ? static_cast<std::uint8_t>(team_.station->task().state) : 0;
    team_.status_out.Write(WireFromMotherStatus(status));
  }

  // What she knows of each child beside her records: its latest features, their age, and
  // her estimate of its pose (eqs. 1-6 inverted) when it entered directed.
  void Observe(int i, const control::FeatureMessage& m, double arrival_steady_s, double now) {
    ChildObservations::One& o = actions_.seen.child[i];
    const bool entered_directed =
        m.child_state == control::ChildState::kDirected &&
        (!o.heard || o.last.child_state != control::ChildState::kDirected);
    if (entered_directed) {
      const geometry::PoseEstimate pose = geometry::EstimatePose(
          config_.camera, config_.mount(), m.features.uh_px, m.features.vh_px, m.features.kh);
      if (pose.valid) {
        o.directed_estimate = true;
        o.dxe_m = pose.xe_m;
        o.dalpha_rad = pose.alpha_rad - 1.5707963267948966;  // eq. 8: off the entry axis
      }
    }
    o.heard = true;
    o.last = m;
    o.age_s = now - arrival_steady_s;
  }

  void DrainSensors() {
    while (platform_in_.Take(platform_msg_.get())) {
      platform_ = PlatformReadingFromWire(*platform_msg_);
      platform_heard_ = true;
    }
    while (proximity_in_.Take(proximity_msg_.get())) {
      if (!RangeScanFromWire(*proximity_msg_, &proximity_)) ++bad_messages_;
    }
    while (team_.odometry_in.Take(team_.odometry_msg.get()))
      team_.yaw_rad = OdometryFromWire(*team_.odometry_msg).yaw_rad;
    while (team_.mission_in.Take(team_.mission_msg.get())) {
      MissionMessage m;
      if (!MissionFromWire(*team_.mission_msg, &m)) {
        ++bad_messages_;
      } else if (m.docking_id != 0 &&
                 (!team_.mission || m.docking_id != team_.mission->docking_id)) {
        TakeUpMission(m);
      }
    }
  }

  // A new mission: her station afresh, or a one-line refusal (the mission stays unserved).
  void TakeUpMission(const MissionMessage& m) {
    team_.mission = m;
    team_.station.reset();
    robot::StationConfig station;
    station.capsules = options_.capsules;
    try {
      team_.station.emplace(config_, calibration_, robot_.mode(), station, m.mission, m.stowed);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "%s: mission %u refused: %s\n", log_, m.docking_id, e.what());
      return;
    }
    team_.steps = 0;
    halted_ = false;
    active_ = m;
    team_.cause = "mission started";
    have_last_step_ = false;
    for (FeatureInbox& inbox : team_.inboxes) {
      const std::lock_guard<std::mutex> lock(inbox.mutex);
      if (inbox.fresh) ++inbox.cleared;
      inbox.fresh = false;
    }
    std::fprintf(stderr, "%s: mission %u: retrieve 0x%x, deploy 0x%x, %s\n", log_, m.docking_id,
                 m.mission.retrieve_mask, m.mission.deploy_mask,
                 control::ToString(m.mission.policy));
  }

  void StepSingle(double now) {
    robot::MotherInputs in;
    {
      const std::lock_guard<std::mutex> lock(inbox_.mutex);
      if (inbox_.fresh) {
        in.message_arrived = true;
        in.message = inbox_.latest;
        in.message_arrival_steady_s = inbox_.latest_arrival_steady_s;
        inbox_.fresh = false;
        Observe(0, inbox_.latest, inbox_.latest_arrival_steady_s, now);
      } else if (actions_.seen.child[0].heard) {
        actions_.seen.child[0].age_s = now - inbox_.latest_arrival_steady_s;
      }
      taken_ = inbox_.taken;
    }
    in.platform = platform_;
    in.proximity = proximity_;
    in.stamp_clock_s = WallSeconds();
    in.steady_s = now;
    in.dt_s = robot::StepInterval(have_last_step_, last_step_s_, now, period_s_);
    const robot::MotherOutputs out = robot_.Step(in);
    Handle(out, now);
    // A child alone hears her status too: only its halt (after a cancel) matters to it.
    control::MotherStatus status;
    status.seq = ++single_status_seq_;
    status.stamp_s = WallSeconds();
    status.state = robot_.task().state;
    team_.status_out.Write(WireFromMotherStatus(status));
  }

  void StepStation(double now) {
    robot::StationRobot& station = *team_.station;
    robot::StationRobotInputs in;
    std::uint32_t taken = 0;
    for (int i = 0; i < control::kMaxTeamChildren; ++i) {
      FeatureInbox& inbox = team_.inboxes[i];
      const std::lock_guard<std::mutex> lock(inbox.mutex);
      if (inbox.fresh) {
        in.arrived[i] = true;
        in.messages[i] = inbox.latest;
        inbox.fresh = false;
        ++inbox.stepped;
        Observe(i, inbox.latest, inbox.latest_arrival_steady_s, now);
      } else if (actions_.seen.child[i].heard) {
        actions_.seen.child[i].age_s = now - inbox.latest_arrival_steady_s;
      }
      taken += inbox.taken;
    }
    in.stamp_clock_s = WallSeconds();
    in.steady_s = now;
    in.dt_s = robot::StepInterval(have_last_step_, last_step_s_, now, period_s_);
    have_last_step_ = true;
    last_step_s_ = now;
    in.platform = platform_;
    in.yaw_rad = team_.yaw_rad;
    in.proximity = proximity_;
    const robot::StationRobotOutputs out = station.Step(in);
    ++team_.steps;
    // The serve's machine first: when both change in one step, the station's cause stands.
    if (out.mother_transitioned) {
      team_.cause = out.mother_transition.cause;
      std::fprintf(stderr, "%s: serving %u: %s -> %s (%s)\n", log_, station.task().current,
                   control::ToString(out.mother_transition.from),
                   control::ToString(out.mother_transition.to), out.mother_transition.cause);
    }
    if (out.transitioned) {
      team_.cause = out.transition.cause;
      std::fprintf(stderr, "%s: station %s -> %s (%s", log_, control::ToString(out.transition.from),
                   control::ToString(out.transition.to), out.transition.cause);
      if (out.transition.child_id != 0) std::fprintf(stderr, ", child %u", out.transition.child_id);
      std::fprintf(stderr, ")\n");
    }
    const double stamp_s = WallSeconds();
    cmd_vel_.Write(TwistFromMotherOmega(out.omega_radps));
    platform_out_.Write(WireFromPlatformCommand(out.platform, stamp_s, out.platform_capsule));
    team_.status_out.Write(WireFromMotherStatus(out.status));
    const std::uint32_t peers = team_.MatchedWriters();
    wire::StationState st = WireFromStation(
        station.task(), options_.capsules, team_.mission->docking_id, team_.cause.c_str(), stamp_s);
    st.peers = peers;
    team_.station_out.Write(st);
    wire::TaskState state = WireFromMotherTask(station.task().mother, robot_.mode(),
                                               team_.cause.c_str(), team_.steps, taken, stamp_s);
    state.peers = peers;
    state.docking_id = team_.mission->docking_id;
    state_.Write(state);
  }

  void Handle(const robot::MotherOutputs& out, double now) {
    if (out.restarted) {
      if (out.restarted_after_steps > 0) {
        std::fprintf(stderr, "%s: docking %u: starting afresh (was %s)\n", log_,
                     robot_.docking_id(), control::ToString(out.restarted_from));
      }
      taken_base_ = taken_;
      stale_logged_ = false;
    }
    // Her timeouts do not run while she waits for the child.
    have_last_step_ = !out.waiting;
    last_step_s_ = now;
    if (out.transitioned) {
      std::fprintf(stderr, "%s: %s -> %s (%s)\n", log_, control::ToString(out.transition.from),
                   control::ToString(out.transition.to), out.transition.cause);
    }
    if (out.stale && !stale_logged_) {
      std::fprintf(stderr, "%s: no features for more than %.2f s: not turning\n", log_,
                   robot_.params().feature_timeout_s);
    }
    stale_logged_ = out.stale || (stale_logged_ && out.omega_radps == 0.0);
    cmd_vel_.Write(TwistFromMotherOmega(out.omega_radps));
    if (!out.waiting) platform_out_.Write(WireFromPlatformCommand(out.platform, WallSeconds()));
    wire::TaskState state =
        WireFromMotherTask(robot_.task(), robot_.mode(),
                           out.waiting ? "waiting for the child's features" : robot_.last_cause(),
                           robot_.steps(), taken_ - taken_base_, WallSeconds());
    // A team's children on their own namespaces count too: the world waits for them.
    state.peers = features_in_.MatchedWriters() + team_.MatchedWriters();
    state.docking_id = robot_.docking_id();
    state_.Write(state);
  }

  void Report(MotherNodeReport* report) {
    if (!report) return;
    const std::lock_guard<std::mutex> lock(inbox_.mutex);
    report->state = robot_.task().state;
    report->messages_taken = inbox_.taken;
    report->superseded = inbox_.superseded;
    report->pending = inbox_.fresh ? 1 : 0;
    const robot::MotherMessageCounts& counts = robot_.message_counts();
    report->accepted = counts.accepted;
    report->rejected = counts.rejected;
    report->dropped_at_restart = counts.dropped_at_restart;
    report->malformed = inbox_.malformed;
    report->take_errors = inbox_.take_errors;
    report->latency_ms = inbox_.latency_ms;
    report->bad_messages = bad_messages_;
    for (FeatureInbox& inbox : team_.inboxes) {
      const std::lock_guard<std::mutex> team_lock(inbox.mutex);
      report->team_messages_taken += inbox.taken;
      report->team_superseded += inbox.superseded;
      report->team_cleared += inbox.cleared;
      report->team_pending += inbox.fresh ? 1 : 0;
      report->team_stepped += inbox.stepped;
      report->malformed += inbox.malformed;
      report->take_errors += inbox.take_errors;
    }
    if (team_.station) {
      report->station_state = team_.station->task().state;
      report->mission_id = team_.mission->docking_id;
    }
  }

  robot::RobotConfig config_;
  control::Calibration calibration_;
  ParkArea park_area_;  // from her geometry, once
  robot::MotherRobot robot_;
  MotherNodeOptions options_;
  const char* log_;
  double period_s_;
  Participant participant_;
  Writer<wire::Twist> cmd_vel_;
  Writer<wire::PlatformCommand> platform_out_;
  Writer<wire::TaskState> state_;
  FeatureInbox inbox_;  // outlives nothing that fills it: the reader's callback is cleared in Run
  Reader<wire::ImageFeatures> features_in_;
  Reader<wire::PlatformState> platform_in_;
  Reader<wire::LaserScan> proximity_in_;
  Sample<wire::PlatformState> platform_msg_;
  Sample<wire::LaserScan> proximity_msg_;
  PlatformReading platform_;
  bool platform_heard_ = false;
  robot::RangeScan proximity_;
  TeamSide team_;
  ActionSide actions_;
  std::uint32_t taken_ = 0, taken_base_ = 0;
  std::uint64_t bad_messages_ = 0;
  bool have_last_step_ = false;
  double last_step_s_ = 0.0;
  bool stale_logged_ = false;
  std::uint32_t single_status_seq_ = 0;
  // The mission she announces on mother/mission/active (a team's, or a child alone's
  // docking), and whether its goal was canceled: then every robot holds still until the
  // next mission.
  std::optional<MissionMessage> active_;
  bool halted_ = false;
};

}  // namespace

int RunMotherNode(const robot::RobotConfig& config, const control::Calibration& calibration,
                  control::DockingMode mode, const MotherNodeOptions& options,
                  MotherNodeReport* report) {
  return RunNodeUntilStopped<MotherNode>(options.log_name, report, config, calibration, mode,
                                         options);
}

}  // namespace mdock::transport
