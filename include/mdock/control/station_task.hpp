// The mother's station in a team of children: her storing capsules, the mission (deploy
// some children, retrieve others), the queue of dock requests and the one grant, as a pure
// function (params, state, inputs) -> (next state, command). She serves one child at a
// time through her one entrance: the single-child machine (mother_task.hpp) runs afresh
// for each served child and hears that child's features only.
//
//   idle --deploy job--> fetching (platform up, empty, to the child's capsule; it is put on)
//        --> lowering (down with it) --> releasing (it backs out along the entry axis)
//        --> turning (the entry away from it, sweep clear) --> idle
//   idle --retrieve jobs--> queueing (turning slowly until a child asks) --grant i-->
//        serving i (aligning, directing, lifting to the capsule) --> stowing (into capsule k)
//        --> returning (platform down, empty) --> idle
//   idle --nothing left--> done
// A served child that fails ends its job; one that times out (or its machine does) goes to
// the back of the queue up to max_retries, then fails. A child silent for lost_s after it
// has spoken fails,
// lost. Done, and every state but the turning ones, command zero turn.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mdock/control/mother_task.hpp"
#include "mdock/geometry/camera.hpp"

namespace mdock::control {

inline constexpr int kMaxTeamChildren = 8;  // ids 1..8
inline constexpr int kMaxCapsules = 8;

enum class StationState : std::uint8_t {
  kIdle,
  kFetching,
  kLowering,
  kReleasing,
  kTurning,
  kQueueing,
  kServing,
  kStowing,
  kReturning,
  kDone,
};
const char* ToString(StationState s);

enum class GrantPolicy : std::uint8_t { kFifo, kNearest, kPriority };
const char* ToString(GrantPolicy p);
// False for a name ToString does not give.
bool GrantPolicyFromString(const std::string& name, GrantPolicy* p);

// What the mission asks of a child, and what became of it.
enum class ChildJob : std::uint8_t {
  kNone,        // not in the mission
  kToRetrieve,  // on the floor, to be docked and stowed
  kStowed,      // in its capsule (retrieved, or there from the start)
  kToDeploy,    // in its capsule, to be put down
  kDeployed,    // backed out and clear
  kFailed,
};
const char* ToString(ChildJob j);

// The station's mission: bit i - 1 of a mask is child id i.
struct StationMission {
  std::uint32_t retrieve_mask = 0;
  std::uint32_t deploy_mask = 0;
  GrantPolicy policy = GrantPolicy::kFifo;
  // Child i + 1's park target when deployed, in her frame as the mission began (M0): she
  // only turns, so M0 is fixed while her own frame turns with her.
  std::array<ParkTarget, kMaxTeamChildren> park{};
};

struct StationParams {
  MotherTaskParams mother;  // the single-child machine, run for each served child
  // The children's camera (from the features a child sends she estimates where it stood
  // relative to her entry, eqs. 1-6 inverted, to turn back to it when she grants it).
  geometry::CameraIntrinsics camera = geometry::IntrinsicsFromDiagonalFov(640, 480, 1.0646);
  geometry::CameraMount mount{0.2618, 0.12};
  double turn_to_gain_per_s = 1.5;  // turning to a granted child's remembered bearing
  double turn_to_max_radps = 0.5;
  double turn_to_give_up_s = 8.0;  // at the bearing this long unseen: turn as linking
  // The corridor: a child asking to dock that stands nearer to her entry than the one she
  // serves, within the corridor's half width of its line, is served first (the other could
  // not pass it). Estimates older than corridor_fresh_s do not count, but for a waiting
  // child (it stands still once it has lost the benchmark).
  double mother_centre_behind_ih_m = 0.305;
  double corridor_half_width_m = 0.2;
  double corridor_fresh_s = 1.0;
  int capsules = 3;
  int max_retries = 2;         // serves of one child that may time out before it fails
  double serve_s = 150.0;      // one serve, grant to stowed
  double lost_s = 20.0;        // a child to retrieve silent this long fails, lost
  double grant_heard_s = 1.0;  // only a child heard this recently is granted
  double fetch_s = 20.0;       // platform to a capsule and back, each way
  double release_s = 30.0;     // a released child reports undocked
  double turn_rad = 2.0;       // after a release, before the next: the entry turned away
  double turn_omega_radps = 0.3;
  double turn_s = 60.0;

  // One line per bad field; empty when usable.
  std::vector<std::string> Validate() const;
};

// The mother's record of one child.
struct ChildRecord {
  ChildJob job = ChildJob::kNone;
  bool heard = false;
  double last_heard_s = -1e9;  // station time
  std::uint32_t last_seq = 0;
  FeatureMessage last;
  double requested_at_s = -1.0;  // its request's place in the queue; < 0 none
  double wait_s = 0.0;           // requesting, not served
  int serves = 0;                // grants so far
  int capsule = -1;
  ParkTarget park;  // deployed: where it is asked to park
  FailureCause failure = FailureCause::kNone;
  double finished_s = -1.0;  // stowed, deployed or failed at
  // Her yaw (by her encoders) that turns her entry to it, from its last features seen.
  bool bearing_known = false;
  double entry_yaw_rad = 0.0;
  double centre_distance_m = 0.0;  // its camera from her centre, then
  double bearing_seen_s = -1e9;    // station time of that estimate
};

struct StationTaskState {
  StationState state = StationState::kIdle;
  double time_s = 0.0;  // since the mission began
  double time_in_state_s = 0.0;
  bool start_yaw_known = false;  // her encoders' yaw at the first step: M0's heading
  double start_yaw_rad = 0.0;
  std::array<ChildRecord, kMaxTeamChildren> children{};
  std::array<std::uint32_t, kMaxCapsules> capsule_child{};  // 0: empty
  GrantPolicy policy = GrantPolicy::kFifo;
  std::uint32_t current = 0;  // the child served, fetched or released; 0 none
  int target_capsule = -1;
  double turned_rad = 0.0;
  double at_bearing_s = 0.0;  // serving: at the remembered bearing, the child unseen
  bool bearing_given_up = false;
  MotherTaskState mother;  // the single-child machine of the current serve
};

// Her state in words, for records and an action's feedback: "queueing", or "serving 2:
// aligning" (the served child and her machine's state).
std::string StationStateName(const StationTaskState& station);

struct StationLink {
  bool arrived = false;  // a message from this child arrived during this step
  FeatureMessage message;
  double age_s = 0.0;  // now - its capture stamp
};

struct StationInputs {
  double dt_s = 0.0;
  std::array<StationLink, kMaxTeamChildren> links{};  // index id - 1
  bool child_on_platform = false;
  bool platform_raised = false;  // at the level commanded
  bool platform_lowered = true;
  double yaw_rad = 0.0;  // her heading by her wheel encoders (any fixed origin)
};

enum class CapsuleTransfer : std::uint8_t { kNone, kPlatformToCapsule, kCapsuleToPlatform };

struct StationCommand {
  double omega_radps = 0.0;
  PlatformCommand platform = PlatformCommand::kHold;
  int platform_capsule = -1;  // kRaise goes to this capsule's level
  CapsuleTransfer transfer = CapsuleTransfer::kNone;
  int transfer_capsule = -1;
  std::uint32_t served_child_id = 0;   // granted: it may come in
  std::uint32_t release_child_id = 0;  // lowered: it may back out
  ParkTarget release_park;             // ... and park there (her frame now), if given
};

struct StationTransition {
  StationState from = StationState::kIdle;
  StationState to = StationState::kIdle;
  std::uint32_t child_id = 0;
  const char* cause = "";
};

struct StationStep {
  StationTaskState next;
  StationCommand command;
  bool transitioned = false;
  StationTransition transition;
  bool mother_transitioned = false;  // the serve's single-child machine
  MotherTransition mother_transition;
};

// The state a mission starts from, or the reasons it cannot (one line each): an id out of
// 1..kMaxTeamChildren, a child both deployed and retrieved, a deploy of a child not in a
// capsule, a retrieve of one already stowed, more children to retrieve than empty
// capsules. stowed[i] is the capsule child i + 1 is in, -1 none.
StationTaskState StartMission(const StationParams& p, const StationMission& mission,
                              const std::array<int, kMaxTeamChildren>& stowed,
                              std::vector<std::string>* problems);

// The child the policy grants next among those asking (0 none): fifo by request time,
// nearest by the largest su seen, priority by the request's priority; ties by request time,
// then by id.
std::uint32_t ChooseNextChild(const StationParams& p, const StationTaskState& s);

StationStep StepStation(const StationParams& p, const StationTaskState& s, const StationInputs& in);

// True for a child state that asks to dock: captured the benchmark and not yet directed.
bool ChildAsksToDock(ChildState s);

}  // namespace mdock::control
