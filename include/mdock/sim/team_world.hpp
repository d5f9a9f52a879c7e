// The simulated world of a team mission, without the robots: the bodies (the mother
// turning on the spot, N children on their wheels, her platform and capsules), every
// child's rendered camera and proximity ring, the mother's ring, contact, and the judge.
// The robots' side is the caller's: sim::RunTeam steps robot::ChildRobot and
// robot::StationRobot in this process; `mdock world --children N` hears them over DDS. Both
// judge a mission with this one class, so the two runs are scored alike.
//
// A step: BeginStep, then SenseChild for every active child (in the options' order) and
// SenseMother, then EndStep with what the robots commanded and reported. Where a child is
// (floor, platform, capsule) follows the station's report: a capsule that fills takes the
// child off the platform; one that empties puts its child on the platform.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/control/child_control_law.hpp"
#include "mdock/control/station_task.hpp"
#include "mdock/robot/messages.hpp"
#include "mdock/sim/team_run.hpp"

namespace mdock::sim {

// What a child's sensors read this step.
struct TeamChildSensors {
  bool on_floor = false;           // false: in a capsule (no image, no ring)
  const cv::Mat* image = nullptr;  // bgr8, owned by the world until the next SenseChild(i)
  robot::RangeScan proximity;
  robot::WheelOdometry odometry;  // since the previous step
  robot::PlatformReading platform;
};

struct TeamMotherSensors {
  robot::PlatformReading platform;  // raised: at the capsule level commanded
  double yaw_rad = 0.0;             // her encoders
  robot::RangeScan proximity;
};

// What the world hears of a child robot: its task state.
struct TeamChildReport {
  control::ChildState state = control::ChildState::kLinking;
  control::FailureCause failure = control::FailureCause::kNone;
  std::string cause;  // of its latest transition
  int retries = 0;
};

struct TeamMotherCommand {
  double omega_radps = 0.0;
  control::PlatformCommand platform = control::PlatformCommand::kHold;
  int platform_capsule = -1;  // kRaise goes to this capsule's level (-1: the top)
  std::uint32_t release_child_id = 0;
  control::ParkTarget release_park;  // where the released child is to park (M), if given
  bool sweep_blocked = false;
};

struct TeamStepInputs {
  std::vector<control::ChildCommand> child_commands;  // per child, in the options' order
  std::vector<TeamChildReport> child_reports;
  TeamMotherCommand mother;
  // The station's state as she reports it: state, current, capsule_child and the
  // children's records (job, capsule, wait_s, serves, failure, finished_s) are read.
  const control::StationTaskState* station = nullptr;
  // Per child, what it detected on this step's frame, for the video (empty: not known).
  std::vector<CameraDetection> child_detections;
};

class TeamWorld {
 public:
  // Throws std::invalid_argument for a profile that is not defined. The options must have
  // passed CheckTeam.
  TeamWorld(const WorldConfig& config, const TeamOptions& options, TeamRecord* record);
  ~TeamWorld();
  TeamWorld(const TeamWorld&) = delete;
  TeamWorld& operator=(const TeamWorld&) = delete;

  // The sequential baseline starts the next child when the ones before it are done.
  void BeginStep(const control::StationTaskState& station);
  bool active(std::size_t i) const;
  // The station's state at the start: where each child is (capsule), for StationRobot.
  std::array<int, control::kMaxTeamChildren> Stowed() const;

  TeamChildSensors SenseChild(std::size_t i);
  TeamMotherSensors SenseMother();

  // Records, judges, moves. True when the mission is over (done, timed out, a contact).
  bool EndStep(const TeamStepInputs& in, const TeamFrameObserver& observer = nullptr);

  // Eq. 8's truth at a child's entry into directed (the caller knows when it entered).
  void RecordDirectedEntry(std::size_t i);
  // The records' rows; the robots' transitions are the caller's to log.
  void RecordState(std::uint32_t id, const std::string& state);
  void Event(const std::string& robot, const std::string& from, const std::string& to,
             const std::string& cause);

  TeamSummary Summarise(const control::StationTaskState& station,
                        const std::vector<TeamChildReport>& reports) const;

  // Where the bodies are now, as the starts of a mission that follows in this world: each
  // child in her frame (or its capsule), and her heading.
  std::vector<TeamChildStart> Bodies() const;
  double mother_yaw_rad() const;

  double time_s() const;
  double dt_s() const;
  std::uint32_t frame() const;
  double max_time_s() const;
  std::size_t children() const;
  std::uint32_t id(std::size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The seed stream k of child id's draws (0 its constants, 1 wheels, 2 ring: the world's;
// 3 its features link, 4 the mother's status link: where the caller simulates links).
std::uint64_t TeamChildStream(std::uint32_t id, int k);

// The station's state for the records (control::StationStateName).
using control::StationStateName;

// The robots' parameters of a team mission: the world file's, with the mission's time
// limit and the profile's pipeline latency (the in-process robots and the DDS world
// both use it).
robot::RobotConfig TeamRobotConfig(const WorldConfig& config, const TeamOptions& options,
                                   double max_time_s);

}  // namespace mdock::sim
