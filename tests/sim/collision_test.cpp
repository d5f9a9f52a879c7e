#include "mdock/sim/collision.hpp"

#include <gtest/gtest.h>

namespace mdock::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

class CollisionTest : public ::testing::Test {
 protected:
  WorldSpec world;
  MotherParts parts = BuildMotherParts(world);
  CollisionModel model{world, parts};
};

TEST_F(CollisionTest, ChildCentredInTheStationTouchesNothingAndIsOnThePlatform) {
  // Platform from x = -0.56 to -0.30; the child (0.20 long) centred at x = -0.42.
  const Pose2 inside{-0.42, 0.0, 0.0};
  EXPECT_EQ(model.FirstContact(inside, {}), ContactPart::kNone);
  EXPECT_TRUE(model.OnPlatform(inside, {}));
  // Half way in: not on the platform yet.
  EXPECT_FALSE(model.OnPlatform({-0.56, 0.0, 0.0}, {}));
}

TEST_F(CollisionTest, OneCentimetreClearanceEachSide) {
  // be = 19 cm, bc = 17 cm: 1.1 cm to the side touches the left wall, 0.9 cm does not.
  EXPECT_EQ(model.FirstContact({-0.42, 0.009, 0.0}, {}), ContactPart::kNone);
  EXPECT_EQ(model.FirstContact({-0.42, 0.011, 0.0}, {}), ContactPart::kLeftWall);
  EXPECT_EQ(model.FirstContact({-0.42, -0.011, 0.0}, {}), ContactPart::kRightWall);
  // Turned by t, the child's half width is 0.10 sin t + 0.085 cos t: 9.36 cm at 5 deg
  // (clear), 9.66 cm at 7 deg (touches the 9.5 cm half entrance).
  EXPECT_EQ(model.FirstContact({-0.42, 0.0, 5.0 * kPi / 180.0}, {}), ContactPart::kNone);
  EXPECT_NE(model.FirstContact({-0.42, 0.0, 7.0 * kPi / 180.0}, {}), ContactPart::kNone);
}

TEST_F(CollisionTest, FollowsTheMothersTurn) {
  // Mother turned by 90 deg: her station now points to -y.
  const Pose2 X_WM{0.0, 0.0, kPi / 2.0};
  EXPECT_TRUE(model.OnPlatform({0.0, -0.42, kPi / 2.0}, X_WM));
  EXPECT_EQ(model.FirstContact({0.0, 0.0, 0.0}, X_WM), ContactPart::kBody);
}

TEST_F(CollisionTest, StartPosesInsideTheMotherAreFound) {
  EXPECT_TRUE(model.OverlapsMother({0.0, 0.0, 0.0}, {}));
  EXPECT_TRUE(model.OverlapsMother({-0.42, 0.0, 0.0}, {}));  // on the platform
  EXPECT_FALSE(model.OverlapsMother({-1.5, 0.5, 0.0}, {}));
  EXPECT_EQ(model.FirstContact({3.95, 0.0, 0.0}, {}), ContactPart::kRoomWall);
}

}  // namespace
}  // namespace mdock::sim
