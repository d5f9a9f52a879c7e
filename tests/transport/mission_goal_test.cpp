// From an action's goal to the mother's mission or its numbered refusal, and the codes of
// the result from her records.
#include "mdock/transport/mission_goal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::transport {
namespace {

MotherKnowledge ThreeChildrenThreeCapsules() {
  MotherKnowledge k;
  k.on_network[0] = k.on_network[1] = k.on_network[2] = true;
  k.platform_heard = true;
  k.capsules = 3;
  return k;
}

MissionRequest Retrieve(std::vector<std::uint32_t> ids) {
  MissionRequest r;
  r.child_ids = std::move(ids);
  return r;
}

TEST(MissionGoal, RetrieveAndDeployBecomeMasksWithTheCapsulesSensorsStowed) {
  MotherKnowledge k = ThreeChildrenThreeCapsules();
  k.capsule_child[1] = 3;  // child 3 in capsule 2
  MissionRequest r = Retrieve({1, 2});
  r.policy = "nearest";
  const MissionPlan p = PlanMission(r, k);
  ASSERT_EQ(p.code, MissionError::kNone) << p.message;
  EXPECT_EQ(p.mission.retrieve_mask, 0x3u);
  EXPECT_EQ(p.mission.policy, control::GrantPolicy::kNearest);
  EXPECT_EQ(p.stowed[2], 1);
  EXPECT_EQ(p.stowed[0], -1);
  MissionRequest all;
  all.kind = MissionKind::kDeploy;
  all.all = true;
  const MissionPlan d = PlanMission(all, k);
  ASSERT_EQ(d.code, MissionError::kNone) << d.message;
  EXPECT_EQ(d.mission.deploy_mask, 0x4u);  // the stowed one only
  MissionRequest undock;
  undock.kind = MissionKind::kUndock;
  undock.child_ids = {3};
  EXPECT_EQ(PlanMission(undock, k).mission.deploy_mask, 0x4u);
}

TEST(MissionGoal, EachRefusalHasItsCode) {
  MotherKnowledge k = ThreeChildrenThreeCapsules();
  EXPECT_EQ(PlanMission(Retrieve({5}), k).code, MissionError::kUnknownChild);  // not on the net
  EXPECT_EQ(PlanMission(Retrieve({9}), k).code, MissionError::kUnknownChild);  // not 1..8
  EXPECT_EQ(PlanMission(Retrieve({1, 1}), k).code, MissionError::kInvalidGoal);
  EXPECT_EQ(PlanMission(Retrieve({}), k).code, MissionError::kInvalidGoal);
  MissionRequest bad_policy = Retrieve({1});
  bad_policy.policy = "random";
  EXPECT_EQ(PlanMission(bad_policy, k).code, MissionError::kInvalidGoal);
  MissionRequest deploy;
  deploy.kind = MissionKind::kDeploy;
  deploy.child_ids = {1};
  EXPECT_EQ(PlanMission(deploy, k).code, MissionError::kCapsuleEmpty);
  deploy.target_poses = {control::ParkTarget{true, 0.0, 5.0, 0.0}};  // beyond her reach
  k.capsule_child[0] = 1;
  EXPECT_EQ(PlanMission(deploy, k).code, MissionError::kInvalidGoal);
  // Two capsules full: one left for two children.
  k.capsule_child[0] = 7;
  k.capsule_child[1] = 8;
  k.on_network[6] = k.on_network[7] = true;
  EXPECT_EQ(PlanMission(Retrieve({1, 2}), k).code, MissionError::kCapsuleFull);
  EXPECT_EQ(PlanMission(Retrieve({1}), k).code, MissionError::kNone);
  EXPECT_EQ(PlanMission(Retrieve({7}), k).code, MissionError::kInvalidGoal);  // already stowed
  MissionRequest alone;
  alone.kind = MissionKind::kDock;
  alone.child_ids = {0};
  EXPECT_EQ(PlanMission(alone, k).code, MissionError::kUnknownChild);
  k.single_child_on_network = true;
  EXPECT_TRUE(PlanMission(alone, k).single);
}

// Deploy target poses: one per id, in order, each reachable on a straight line from the
// entry without coming near her, outside her turn, apart from each other.
TEST(MissionGoal, DeployTargetPosesGoToTheirChildrenAndUnreachableOnesAreRefused) {
  MotherKnowledge k = ThreeChildrenThreeCapsules();
  k.capsule_child[0] = 2;
  k.capsule_child[1] = 3;
  MissionRequest d;
  d.kind = MissionKind::kDeploy;
  d.child_ids = {3, 2};
  d.target_poses = {{true, -1.2, 0.8, 1.0}, {true, -1.2, -0.8, -1.0}};
  MissionPlan p = PlanMission(d, k);
  ASSERT_EQ(p.code, MissionError::kNone) << p.message;
  EXPECT_TRUE(p.mission.park[2].given);
  EXPECT_EQ(p.mission.park[2].y_m, 0.8);  // child 3: the first pose
  EXPECT_EQ(p.mission.park[1].y_m, -0.8);
  EXPECT_FALSE(p.mission.park[0].given);
  auto refused = [&](std::vector<control::ParkTarget> poses, const char* why) {
    MissionRequest r = d;
    r.target_poses = std::move(poses);
    const MissionPlan q = PlanMission(r, k);
    EXPECT_EQ(q.code, MissionError::kInvalidGoal) << why;
    EXPECT_NE(q.message.find("target_poses"), std::string::npos) << q.message;
    return q.message;
  };
  refused({{true, -1.2, 0.8, 0.0}}, "one pose for two ids");
  refused({{true, -1.2, 0.8, 0.0}, {true, -1.2, 0.85, 0.0}}, "too near each other");
  refused({{true, -1.2, 0.8, 0.0}, {true, -0.3, 0.0, 0.0}}, "inside her");
  refused({{true, -1.2, 0.8, 0.0}, {true, 5.0, 0.0, 0.0}}, "beyond max_radius_m");
  refused({{true, -1.2, 0.8, 0.0}, {true, NAN, 0.0, 0.0}}, "not finite");
  // In front of her: the straight path from the entry runs through her body.
  const std::string through = refused({{true, -1.2, 0.8, 0.0}, {true, 1.2, 0.0, 0.0}}, "path");
  EXPECT_NE(through.find("straight path"), std::string::npos) << through;
  MissionRequest all = d;
  all.child_ids.clear();
  all.all = true;
  EXPECT_EQ(PlanMission(all, k).code, MissionError::kInvalidGoal);
  MissionRequest retrieve = Retrieve({1});
  retrieve.target_poses = {{true, -1.2, 0.8, 0.0}};
  EXPECT_EQ(PlanMission(retrieve, k).code, MissionError::kInvalidGoal);
}

TEST(MissionGoal, ParkTargetProblemChecksTheWholePath) {
  const ParkArea a;
  EXPECT_EQ(ParkTargetProblem(a, {true, -1.5, 0.0, 0.0}), "");   // straight back
  EXPECT_EQ(ParkTargetProblem(a, {true, -0.9, 1.2, 0.0}), "");   // beside, well out
  EXPECT_NE(ParkTargetProblem(a, {true, 0.3, 0.85, 0.0}), "");   // grazes her station's corner
  EXPECT_NE(ParkTargetProblem(a, {true, 0.2, -1.2, 0.0}), "");   // ... on the other side
  EXPECT_NE(ParkTargetProblem(a, {true, -0.5, -0.5, 0.0}), "");  // inside min_radius_m
}

// Before her first platform reading she cannot tell a full capsule from an empty one: a
// team mission is refused with its own code, a child alone's docking (no capsule) is not.
TEST(MissionGoal, NoPlatformReadingRefusesTeamMissionsOnly) {
  MotherKnowledge k = ThreeChildrenThreeCapsules();
  k.platform_heard = false;
  const MissionPlan p = PlanMission(Retrieve({1}), k);
  EXPECT_EQ(p.code, MissionError::kNoPlatform);
  EXPECT_NE(p.message.find("rt/platform/state"), std::string::npos) << p.message;
  EXPECT_STREQ(ToString(p.code), "no_platform");
  MissionRequest alone;
  alone.kind = MissionKind::kDock;
  alone.child_ids = {0};
  k.single_child_on_network = true;
  EXPECT_TRUE(PlanMission(alone, k).single);
  k.platform_heard = true;
  EXPECT_EQ(PlanMission(Retrieve({1}), k).code, MissionError::kNone);
}

TEST(MissionReport, ResultCodesComeFromHerRecordsAndTheChildsOwnCause) {
  control::StationTaskState st;
  control::StationMission mission;
  mission.retrieve_mask = 0x7;
  st.children[0].job = control::ChildJob::kStowed;
  st.children[0].capsule = 2;
  st.children[0].serves = 2;
  st.children[1].job = control::ChildJob::kFailed;
  st.children[1].failure = control::FailureCause::kChildFailed;
  st.children[2].job = control::ChildJob::kFailed;
  st.children[2].failure = control::FailureCause::kLost;  // silent: the link
  ChildObservations seen;
  seen.child[1].heard = true;
  seen.child[1].last.failure = control::FailureCause::kCollision;
  seen.child[0].directed_estimate = true;
  seen.child[0].dxe_m = 0.004;
  const MissionResult r = ResultFromStation(st, mission, seen, 42);
  ASSERT_EQ(r.children.size(), 3u);
  EXPECT_TRUE(r.children[0].success);
  EXPECT_EQ(r.children[0].retries, 1);
  EXPECT_DOUBLE_EQ(r.children[0].final_dxe_m, 0.004);
  EXPECT_EQ(r.children[1].code, MissionError::kCollision);
  EXPECT_EQ(r.children[2].code, MissionError::kLinkLost);
  EXPECT_TRUE(std::isnan(r.children[2].final_dxe_m));
  EXPECT_EQ(r.code, MissionError::kCollision);  // the first failed child's
  EXPECT_EQ(r.mission_id, 42u);
  const MissionResult canceled =
      ResultFromStation(control::StationTaskState{}, mission, seen, 1, MissionError::kCanceled);
  EXPECT_EQ(canceled.code, MissionError::kCanceled);
  EXPECT_EQ(canceled.children[0].code, MissionError::kCanceled);
  EXPECT_EQ(static_cast<int>(MissionError::kUnknownChild), 901);
  EXPECT_STREQ(ToString(MissionError::kCapsuleFull), "capsule_full");
}

TEST(MissionReport, AChildAlonesDockingSucceedsHoldingAndFailsWithItsCause) {
  control::MotherTaskState mother;
  mother.state = control::MotherState::kHolding;
  mother.total_time_s = 18.5;
  ChildObservations seen;
  const MissionResult ok = ResultFromDocking(mother, seen, 7);
  ASSERT_EQ(ok.children.size(), 1u);
  EXPECT_TRUE(ok.children[0].success);
  EXPECT_EQ(ok.code, MissionError::kNone);
  EXPECT_DOUBLE_EQ(ok.children[0].time_s, 18.5);
  mother.state = control::MotherState::kFailed;
  mother.failure = control::FailureCause::kChildFailed;
  seen.child[0].heard = true;
  seen.child[0].last.failure = control::FailureCause::kNotFound;
  const MissionResult failed = ResultFromDocking(mother, seen, 7);
  EXPECT_FALSE(failed.children[0].success);
  EXPECT_EQ(failed.code, MissionError::kNotFound);
  mother.state = control::MotherState::kDirecting;
  EXPECT_EQ(ResultFromDocking(mother, seen, 7, MissionError::kCanceled).code,
            MissionError::kCanceled);
  const MissionFeedback f = FeedbackFromDocking(mother, seen, 7);
  EXPECT_EQ(f.station_state, "directing");
  EXPECT_EQ(f.children[0].queue_position, 0);
}

TEST(MissionReport, QueuePositionsFollowTheRequestsAndTheServedIsZero) {
  control::StationTaskState st;
  st.state = control::StationState::kServing;
  st.current = 2;
  st.children[0].requested_at_s = 5.0;
  st.children[2].requested_at_s = 1.0;
  st.children[1].requested_at_s = 0.5;  // served: 0, not in the queue
  const auto q = QueuePositions(st);
  EXPECT_EQ(q[1], 0);
  EXPECT_EQ(q[2], 1);
  EXPECT_EQ(q[0], 2);
  EXPECT_EQ(q[3], -1);
}

}  // namespace
}  // namespace mdock::transport
