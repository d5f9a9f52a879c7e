#include "mdock/control/station_task.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace mdock::control {
namespace {

constexpr double kDt = 1.0 / 15.0;

std::array<int, kMaxTeamChildren> NoneStowed() {
  std::array<int, kMaxTeamChildren> s;
  s.fill(-1);
  return s;
}

bool Mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& p : problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

// A station and its children's messages, stepped by hand.
struct Harness {
  StationParams p;
  StationTaskState s;
  StationStep last;
  std::array<std::uint32_t, kMaxTeamChildren> seq{};
  std::vector<StationTransition> transitions;
  StationInputs in;

  Harness(std::uint32_t retrieve, std::uint32_t deploy = 0,
          std::array<int, kMaxTeamChildren> stowed = NoneStowed(),
          GrantPolicy policy = GrantPolicy::kFifo) {
    EXPECT_TRUE(p.Validate().empty());
    std::vector<std::string> problems;
    s = StartMission(p, {retrieve, deploy, policy}, stowed, &problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
    in.dt_s = kDt;
    Step();  // idle: to its first job
  }
  // Child id says it is in `state`, seeing the benchmark with su (0: not seeing it).
  void Say(std::uint32_t id, ChildState state, double su_px = 0.0, int priority = 0) {
    StationLink& l = in.links[id - 1];
    l.arrived = true;
    l.message.seq = ++seq[id - 1];
    l.message.child_id = id;
    l.message.child_state = state;
    l.message.priority = priority;
    l.message.features = su_px > 0 ? Features{true, 319.5, 300.0, 0.0, su_px} : Features{};
  }
  const StationStep& Step() {
    last = StepStation(p, s, in);
    if (last.transitioned) transitions.push_back(last.transition);
    s = last.next;
    for (StationLink& l : in.links) l.arrived = false;
    return last;
  }
  // Steps with every listed child repeating its state, until `until` holds or t_s passes.
  template <class Until>
  bool Run(double t_s, const std::vector<std::pair<std::uint32_t, ChildState>>& talk, Until until) {
    for (int k = 0; k < static_cast<int>(t_s / kDt); ++k) {
      for (const auto& [id, state] : talk) Say(id, state, 150.0);
      Step();
      if (until()) return true;
    }
    return false;
  }
};

TEST(StartMission, RefusesEveryImpossibleMissionInOneList) {
  StationParams p;
  std::array<int, kMaxTeamChildren> stowed = NoneStowed();
  stowed[0] = 0;  // child 1 in capsule 1
  stowed[1] = 0;  // child 2 claims the same capsule
  stowed[2] = 5;  // capsule 6 does not exist (3 capsules)
  std::vector<std::string> problems;
  StartMission(p, {/*retrieve=*/0b1'0001u, /*deploy=*/0b1000u | 0b0001u}, stowed, &problems);
  EXPECT_TRUE(Mentions(problems, "capsule 1: holds child 1 already, not also child 2"));
  EXPECT_TRUE(Mentions(problems, "child 3: capsule 6 does not exist"));
  EXPECT_TRUE(Mentions(problems, "child 1: cannot be both deployed and retrieved"));
  EXPECT_TRUE(Mentions(problems, "child 4: deploy refused, no capsule holds it (capsule empty)"));
}

TEST(StartMission, RefusesARetrieveOfAStowedChildAndMoreChildrenThanCapsules) {
  StationParams p;
  p.capsules = 2;
  std::array<int, kMaxTeamChildren> stowed = NoneStowed();
  stowed[0] = 1;
  std::vector<std::string> problems;
  StartMission(p, {0b0001u, 0}, stowed, &problems);
  EXPECT_TRUE(Mentions(problems, "child 1: retrieve refused, it is stowed in capsule 2"));
  StartMission(p, {0b0010u, 0}, stowed, &problems);
  EXPECT_TRUE(problems.empty());
  StartMission(p, {0b0110u, 0}, stowed, &problems);
  EXPECT_TRUE(Mentions(problems, "2 children to retrieve but 1 capsules free (capsules full)"));
  // A deploy frees its capsule for the retrieves.
  StartMission(p, {0b0110u, 0b0001u}, stowed, &problems);
  EXPECT_TRUE(problems.empty());
  StartMission(p, {1u << 9, 0}, NoneStowed(), &problems);
  EXPECT_TRUE(Mentions(problems, "ids must be in 1..8"));
}

TEST(ChooseNextChild, FifoNearestAndPriority) {
  for (GrantPolicy policy : {GrantPolicy::kFifo, GrantPolicy::kNearest, GrantPolicy::kPriority}) {
    Harness h(0b111u, 0, NoneStowed(), policy);
    // Child 3 asks first (far: small su), then 1 (near), then 2 (priority 5).
    h.Say(3, ChildState::kWaiting, 60.0);
    h.Step();
    ASSERT_EQ(h.s.state, StationState::kServing) << ToString(policy);
    // The first request is granted at once whatever the policy: nobody else asks.
    EXPECT_EQ(h.s.current, 3u);
    h.s.state = StationState::kQueueing;  // take the grant back to compare the others
    h.Say(1, ChildState::kWaiting, 180.0);
    h.Say(2, ChildState::kWaiting, 90.0, /*priority=*/5);
    h.Say(3, ChildState::kWaiting, 60.0);
    h.Step();
    const std::uint32_t expected =
        policy == GrantPolicy::kFifo ? 3u : (policy == GrantPolicy::kNearest ? 1u : 2u);
    EXPECT_EQ(ChooseNextChild(h.p, h.s), expected) << ToString(policy);
  }
}

TEST(StepStation, ServesOneChildAtATimeStowsEachInItsOwnCapsuleAndEnds) {
  Harness h(0b011u);
  EXPECT_EQ(h.s.state, StationState::kQueueing);
  EXPECT_EQ(h.Step().command.omega_radps, h.p.mother.link_omega_radps);  // turns to be found
  h.Say(1, ChildState::kApproaching, 120.0);
  h.Say(2, ChildState::kWaiting, 100.0);
  h.Step();
  ASSERT_EQ(h.s.state, StationState::kServing);
  EXPECT_EQ(h.last.command.served_child_id, 1u);
  // Child 1 docks: directed, on the platform, raised.
  ASSERT_TRUE(h.Run(5.0, {{1, ChildState::kDirected}, {2, ChildState::kWaiting}},
                    [&] { return h.s.mother.state == MotherState::kDirecting; }));
  h.in.child_on_platform = true;
  ASSERT_TRUE(h.Run(5.0, {{1, ChildState::kDirected}, {2, ChildState::kWaiting}},
                    [&] { return h.s.mother.state == MotherState::kLifting; }));
  EXPECT_EQ(h.last.command.platform, PlatformCommand::kRaise);
  EXPECT_EQ(h.last.command.platform_capsule, 0);
  h.in.platform_raised = true;
  h.in.platform_lowered = false;
  ASSERT_TRUE(h.Run(1.0, {{1, ChildState::kDocked}, {2, ChildState::kWaiting}},
                    [&] { return h.s.state == StationState::kReturning; }));
  EXPECT_EQ(h.s.capsule_child[0], 1u);
  EXPECT_EQ(h.s.children[0].job, ChildJob::kStowed);
  EXPECT_EQ(h.s.children[0].capsule, 0);
  // Child 2 waited all this while, and is served next into the next capsule.
  EXPECT_GT(h.s.children[1].wait_s, 0.5);
  h.in.child_on_platform = false;
  h.in.platform_raised = false;
  h.in.platform_lowered = true;
  ASSERT_TRUE(
      h.Run(1.0, {{2, ChildState::kWaiting}}, [&] { return h.s.state == StationState::kServing; }));
  EXPECT_EQ(h.s.current, 2u);
  EXPECT_EQ(h.s.target_capsule, 1);
  EXPECT_EQ(h.last.command.served_child_id, 2u);
}

TEST(StepStation, AFailedChildEndsItsJobAndTheNextIsServed) {
  Harness h(0b011u);
  h.Say(1, ChildState::kApproaching, 120.0);
  h.Say(2, ChildState::kWaiting, 100.0);
  h.Step();
  ASSERT_EQ(h.s.current, 1u);
  h.Say(1, ChildState::kFailed);
  h.Say(2, ChildState::kWaiting, 100.0);
  h.Step();
  EXPECT_EQ(h.s.children[0].job, ChildJob::kFailed);
  EXPECT_EQ(h.s.children[0].failure, FailureCause::kChildFailed);
  ASSERT_TRUE(
      h.Run(1.0, {{2, ChildState::kWaiting}}, [&] { return h.s.state == StationState::kServing; }));
  EXPECT_EQ(h.s.current, 2u);
}

TEST(StepStation, AChildLostWhileWaitingFailsLostAndDoesNotBlockTheQueue) {
  Harness h(0b011u);
  h.Say(1, ChildState::kApproaching, 120.0);
  h.Say(2, ChildState::kWaiting, 100.0);
  h.Step();
  ASSERT_EQ(h.s.current, 1u);
  // Child 2 falls silent; child 1 keeps talking.
  ASSERT_TRUE(h.Run(h.p.lost_s + 1.0, {{1, ChildState::kMatching}},
                    [&] { return h.s.children[1].job == ChildJob::kFailed; }));
  EXPECT_EQ(h.s.children[1].failure, FailureCause::kLost);
  EXPECT_EQ(h.s.current, 1u);  // the serve goes on
}

TEST(StepStation, AServeThatTimesOutRetriesThenFailsAfterMaxRetries) {
  Harness h(0b001u);
  h.p.serve_s = 2.0;
  h.p.max_retries = 1;
  for (int serve = 1; serve <= 2; ++serve) {
    ASSERT_TRUE(h.Run(3.0, {{1, ChildState::kWaiting}},
                      [&] { return h.s.state == StationState::kServing; }));
    ASSERT_TRUE(h.Run(3.0, {{1, ChildState::kLinking}},
                      [&] { return h.s.state == StationState::kReturning; }));
    EXPECT_EQ(h.s.children[0].serves, serve);
  }
  EXPECT_EQ(h.s.children[0].job, ChildJob::kFailed);
  EXPECT_EQ(h.s.children[0].failure, FailureCause::kTimeout);
  ASSERT_TRUE(h.Run(1.0, {}, [&] { return h.s.state == StationState::kDone; }));
  EXPECT_EQ(h.last.command.omega_radps, 0.0);
  EXPECT_EQ(h.last.command.platform, PlatformCommand::kHold);
}

TEST(StepStation, DeploysFetchLowerReleaseTurnAndFreeTheCapsule) {
  std::array<int, kMaxTeamChildren> stowed = NoneStowed();
  stowed[1] = 2;  // child 2 in capsule 3
  Harness h(0, 0b010u, stowed);
  ASSERT_EQ(h.s.state, StationState::kFetching);
  h.Step();
  EXPECT_EQ(h.last.command.platform, PlatformCommand::kRaise);
  EXPECT_EQ(h.last.command.platform_capsule, 2);
  h.in.platform_raised = true;
  h.in.platform_lowered = false;
  h.Step();
  EXPECT_EQ(h.last.command.transfer, CapsuleTransfer::kCapsuleToPlatform);
  EXPECT_EQ(h.last.command.transfer_capsule, 2);
  EXPECT_EQ(h.s.capsule_child[2], 0u);
  ASSERT_EQ(h.s.state, StationState::kLowering);
  h.in.platform_raised = false;
  h.in.platform_lowered = true;
  h.Step();
  ASSERT_EQ(h.s.state, StationState::kReleasing);
  h.Say(2, ChildState::kUndocking);
  h.Step();
  EXPECT_EQ(h.last.command.release_child_id, 2u);
  h.Say(2, ChildState::kUndocked);
  h.Step();
  ASSERT_EQ(h.s.state, StationState::kTurning);
  EXPECT_EQ(h.s.children[1].job, ChildJob::kDeployed);
  ASSERT_TRUE(h.Run(20.0, {}, [&] { return h.s.state == StationState::kDone; }));
}

TEST(StepStation, AChildInTheEntryCorridorIsServedFirst) {
  Harness h(0b011u);
  h.Say(1, ChildState::kApproaching, 60.0);  // far
  h.Step();
  ASSERT_EQ(h.s.current, 1u);
  // Child 2 asks from nearer on nearly the same line: it would block child 1's way in.
  h.s.children[0].bearing_known = true;
  h.s.children[0].entry_yaw_rad = 0.30;
  h.s.children[0].centre_distance_m = 1.6;
  h.Say(2, ChildState::kWaiting);
  h.Step();
  h.s.children[1].bearing_known = true;
  h.s.children[1].entry_yaw_rad = 0.35;
  h.s.children[1].centre_distance_m = 0.9;
  h.s.children[1].bearing_seen_s = h.s.time_s;
  h.Step();
  EXPECT_EQ(h.s.current, 2u);
  ASSERT_FALSE(h.transitions.empty());
  EXPECT_STREQ(h.transitions.back().cause,
               "pre-empted: another child stands in the entry corridor");
  EXPECT_EQ(h.s.children[0].serves, 0);  // not a retry
  // One far off the line does not pre-empt.
  Harness g(0b011u);
  g.Say(1, ChildState::kApproaching, 60.0);
  g.Step();
  g.s.children[0].bearing_known = true;
  g.s.children[0].entry_yaw_rad = 0.30;
  g.s.children[0].centre_distance_m = 1.6;
  g.Say(2, ChildState::kWaiting);
  g.Step();
  g.s.children[1].bearing_known = true;
  g.s.children[1].entry_yaw_rad = 1.5;
  g.s.children[1].centre_distance_m = 0.9;
  g.s.children[1].bearing_seen_s = g.s.time_s;
  g.Step();
  EXPECT_EQ(g.s.current, 1u);
}

TEST(StationParams, ValidateNamesTheField) {
  StationParams p;
  p.capsules = 0;
  p.serve_s = -1.0;
  const std::vector<std::string> e = p.Validate();
  EXPECT_TRUE(Mentions(e, "capsules"));
  EXPECT_TRUE(Mentions(e, "serve_s"));
}

TEST(GrantPolicy, NamesRoundTrip) {
  for (GrantPolicy g : {GrantPolicy::kFifo, GrantPolicy::kNearest, GrantPolicy::kPriority}) {
    GrantPolicy back = GrantPolicy::kFifo;
    ASSERT_TRUE(GrantPolicyFromString(ToString(g), &back));
    EXPECT_EQ(back, g);
  }
  GrantPolicy unused;
  EXPECT_FALSE(GrantPolicyFromString("random", &unused));
}

}  // namespace
}  // namespace mdock::control
