#include "mdock/sim/team_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "mdock/sim/calibration_run.hpp"
#include "mdock/sim/collision.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::sim {
namespace {

const WorldConfig& World() {
  static const WorldConfig w = WorldConfig::Defaults();
  return w;
}
const control::Calibration& Calibration() {
  static const control::Calibration c = CalibrateInSimulation(World()).calibration;
  return c;
}

TeamOptions Retrieve(int n, std::uint64_t seed) {
  TeamOptions o;
  o.children = RandomTeamStarts(World(), n, seed, 0.3, 2.0);
  o.mission.retrieve_mask = (1u << n) - 1u;
  o.seed = seed;
  return o;
}

TEST(RunTeam, ThreeChildrenAreStowedEachInItsOwnCapsuleWithoutContact) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const TeamOptions o = Retrieve(3, seed);
    const TeamSummary s = RunTeam(World(), Calibration(), o);
    ASSERT_TRUE(s.success) << "seed " << seed << ": " << s.failure_detail;
    EXPECT_EQ(s.collisions, 0);
    std::set<int> capsules;
    for (const TeamChildSummary& c : s.children) {
      EXPECT_EQ(c.job, control::ChildJob::kStowed);
      capsules.insert(c.capsule);
      EXPECT_TRUE(c.entered_directed);
      EXPECT_LT(std::fabs(c.final_dxe_cm), 2.0);
    }
    EXPECT_EQ(capsules, (std::set<int>{0, 1, 2}));
  }
}

TEST(RunTeam, SameSeedSameMissionBitForBit) {
  const TeamOptions o = Retrieve(2, 4);
  TeamRecord ra, rb;
  const TeamSummary a = RunTeam(World(), Calibration(), o, &ra);
  const TeamSummary b = RunTeam(World(), Calibration(), o, &rb);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.mother_rotation_rad, b.mother_rotation_rad);
  ASSERT_EQ(ra.trajectory.size(), rb.trajectory.size());
  for (std::size_t i = 0; i < ra.trajectory.size(); ++i) {
    EXPECT_EQ(ra.trajectory[i].X_WK.x_m, rb.trajectory[i].X_WK.x_m);
    EXPECT_EQ(ra.trajectory[i].X_WK.yaw_rad, rb.trajectory[i].X_WK.yaw_rad);
  }
  ASSERT_EQ(ra.events.size(), rb.events.size());
}

// Sweep safety, from the truth: while any child on the floor stands (footprint) inside the
// circle her station sweeps, her yaw does not change from one step to the next.
TEST(RunTeam, TheMotherNeverTurnsWithARobotInsideHerSweep) {
  const CollisionModel collision(World().world, BuildMotherParts(World().world));
  robot::RobotConfig rc = World().robot();
  const double sweep_m = robot::SweepRadiusM(rc);
  int checked = 0;
  for (std::uint64_t seed : {5u, 6u}) {
    TeamRecord record;
    RunTeam(World(), Calibration(), Retrieve(3, seed), &record);
    const std::size_t n = 3;
    for (std::size_t k = n; k < record.trajectory.size(); k += n) {
      bool inside = false;
      for (std::size_t i = k - n; i < k; ++i) {
        const TeamTrajectoryRow& r = record.trajectory[i];
        if (!r.on_floor) continue;
        for (const Point2& p : collision.ChildFootprint(r.X_WK)) {
          inside = inside || std::hypot(p.x_m, p.y_m) < sweep_m;
        }
      }
      if (!inside) continue;
      ++checked;
      // The yaw commanded at the step where a robot stood inside: her turn between this
      // row and the next (allow only her deceleration from the step before).
      if (k + n < record.trajectory.size()) {
        const double turned = std::fabs(record.trajectory[k + n - 1].mother_yaw_rad -
                                        record.trajectory[k - 1].mother_yaw_rad);
        EXPECT_LT(turned, 0.04) << "seed " << seed << " t " << record.trajectory[k].t_s;
      }
    }
  }
  EXPECT_GT(checked, 50);  // the children do come inside: to dock
}

TEST(RunTeam, DeploysAChildFromItsCapsuleAndRetrievesAnotherInOneMission) {
  TeamOptions o = Retrieve(2, 8);
  o.children[0].capsule = 1;  // child 1 starts in capsule 2
  o.mission.retrieve_mask = 0b10u;
  o.mission.deploy_mask = 0b01u;
  const TeamSummary s = RunTeam(World(), Calibration(), o);
  ASSERT_TRUE(s.success) << s.failure_detail;
  EXPECT_EQ(s.children[0].job, control::ChildJob::kDeployed);
  EXPECT_EQ(s.children[0].capsule, -1);
  EXPECT_EQ(s.children[1].job, control::ChildJob::kStowed);
  EXPECT_GE(s.children[1].capsule, 0);
}

// Two children deployed to target poses in her frame, with the noise of the realistic
// profile (wheels, encoders): each ends near its target, judged by the world's truth.
TEST(RunTeam, DeployedToTargetPosesEachChildParksWhereAsked) {
  TeamOptions o;
  o.children = {{1, {-1.5, 1.0, 0.0}}, {2, {-1.5, -1.0, 0.0}}};
  o.children[0].capsule = 0;
  o.children[1].capsule = 1;
  o.mission.deploy_mask = 0b11u;
  o.mission.park[0] = {true, -1.3, 0.9, util::kPi / 2.0};
  o.mission.park[1] = {true, -1.6, -0.7, -util::kPi};
  o.seed = 5;
  const TeamSummary s = RunTeam(World(), Calibration(), o);
  ASSERT_TRUE(s.success) << s.failure_detail;
  EXPECT_EQ(s.collisions, 0);
  for (const TeamChildSummary& c : s.children) {
    EXPECT_EQ(c.job, control::ChildJob::kDeployed) << c.id;
    ASSERT_TRUE(c.park.given) << c.id;
    EXPECT_NEAR(c.park.x_m, o.mission.park[c.id - 1].x_m, 1e-9);  // back in M0
    // Dead reckoning over about 2 m with the profile's wheel and encoder errors.
    EXPECT_LT(c.park_error_m, 0.10) << c.id;
    EXPECT_LT(std::fabs(c.park_yaw_error_deg), 8.0) << c.id;
  }
}

TEST(RunTeam, TheSequentialBaselineStartsEachChildAfterTheOneBefore) {
  TeamOptions o = Retrieve(2, 3);
  o.sequential = true;
  TeamRecord record;
  const TeamSummary s = RunTeam(World(), Calibration(), o, &record);
  ASSERT_TRUE(s.success) << s.failure_detail;
  EXPECT_LT(s.children[0].time_s, s.children[1].time_s);
  // Child 2 did not move before child 1 was stowed.
  for (const TeamTrajectoryRow& r : record.trajectory) {
    if (r.id == 2 && r.t_s < s.children[0].time_s) {
      EXPECT_EQ(r.X_WK.x_m, o.children[1].start_M.x_m);
    }
  }
}

TEST(CheckTeam, NamesEveryBadStartAndMission) {
  TeamOptions o;
  o.children = {{1, {-1.5, 0.0, 0.0}},
                {1, {-1.5, 1.0, 0.0}},
                {2, {-1.5, 0.05, 0.0}},
                {3, {0.0, 0.0, 0.0}},
                {4, {-1.0, -1.0, 0.0}}};
  o.mission.retrieve_mask = 0b1'0001u;  // child 5 is not in the team
  const std::vector<std::string> e = CheckTeam(World(), o);
  auto has = [&](const std::string& text) {
    for (const std::string& p : e) {
      if (p.find(text) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("children but the mother has 3 capsules"));
  EXPECT_TRUE(has("child 1: id given twice"));
  EXPECT_TRUE(has("child 2: its start overlaps child 1's"));
  EXPECT_TRUE(has("child 3: child start: the child's footprint"));
  EXPECT_TRUE(has("mission: child 5 is not in the team"));
  EXPECT_THROW(RunTeam(World(), Calibration(), o), std::invalid_argument);
}

TEST(RandomTeamStarts, SeededApartAndPossible) {
  const auto a = RandomTeamStarts(World(), 3, 11, 0.3, 2.0);
  const auto b = RandomTeamStarts(World(), 3, 11, 0.3, 2.0);
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start_M.x_m, b[i].start_M.x_m);
    EXPECT_TRUE(CheckStartPose(World(), a[i].start_M).empty());
  }
  TeamOptions o;
  o.children = a;
  o.mission.retrieve_mask = 0b111u;
  EXPECT_TRUE(CheckTeam(World(), o).empty());
}

}  // namespace
}  // namespace mdock::sim
