#include "mdock/sim/proximity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mdock/sim/world_config.hpp"

namespace mdock::sim {
namespace {

TEST(RayToBox, HitsMissesAndStartsInside) {
  Box b;
  b.length_m = 0.2;
  b.width_m = 0.1;
  const Pose2 at{1.0, 0.0, 0.0};
  EXPECT_NEAR(RayToBoxM({0.0, 0.0}, 0.0, b, at), 0.9, 1e-12);
  EXPECT_TRUE(std::isinf(RayToBoxM({0.0, 0.0}, M_PI / 2.0, b, at)));
  EXPECT_TRUE(std::isinf(RayToBoxM({0.0, 0.0}, M_PI, b, at)));  // behind the ray
  EXPECT_EQ(RayToBoxM({1.0, 0.0}, 1.0, b, at), 0.0);
  // Turned by 90 deg the box is 0.1 m long along x.
  EXPECT_NEAR(RayToBoxM({0.0, 0.0}, 0.0, b, {1.0, 0.0, M_PI / 2.0}), 0.95, 1e-12);
  EXPECT_NEAR(RayToRoomWallM({1.0, 0.5}, 0.0, 4.0), 3.0, 1e-12);
  EXPECT_NEAR(RayToRoomWallM({1.0, 0.5}, -M_PI / 2.0, 4.0), 4.5, 1e-12);
}

TEST(MotherRing, SeesAChildAtItsRangeFromHerCentreOnTheRightBeam) {
  const WorldConfig w = WorldConfig::Defaults();
  config::RangeRingSpec ring = w.world.mother.proximity;
  ring.noise_sigma_m = 0.0;
  util::Random noise(1);
  // A child straight to her left, its near side 0.5 m from her centre.
  const Pose2 child{0.0, 0.5 + w.world.child.width_m / 2.0, 0.0};
  const robot::RangeScan scan = MotherRingScan(ring, Pose2{}, w.world.child, {child}, noise);
  ASSERT_EQ(scan.beams, 36);
  double bearing = 0.0;
  EXPECT_NEAR(scan.NearestM(&bearing), 0.5, 1e-9);
  EXPECT_NEAR(bearing, M_PI / 2.0, 1e-9);
  EXPECT_TRUE(std::isinf(scan.range_m[0]));  // nothing ahead of her
  // Turned, she sees it on another beam: her ring turns with her.
  const robot::RangeScan turned =
      MotherRingScan(ring, Pose2{0, 0, M_PI / 2.0}, w.world.child, {child}, noise);
  turned.NearestM(&bearing);
  EXPECT_NEAR(bearing, 0.0, 1e-9);
}

TEST(ChildRing, MeasuresClearanceFromItsFootprintToTheMotherAndToAnotherChild) {
  const WorldConfig w = WorldConfig::Defaults();
  config::RangeRingSpec ring = w.world.child.proximity;
  ring.noise_sigma_m = 0.0;
  util::Random noise(1);
  const MotherParts parts = BuildMotherParts(w.world);
  // Facing her front from 0.2 m: body front at x = 0.3, child's front 0.2 m from it.
  const Pose2 me{0.3 + 0.2 + w.world.child.length_m / 2.0, 0.0, M_PI};
  const robot::RangeScan alone = ChildRingScan(ring, w.world.child, 0, {me}, parts, Pose2{}, {},
                                               w.world.room.half_size_m, noise);
  EXPECT_NEAR(alone.range_m[0], 0.2, 1e-9);
  // Another child 0.1 m behind it (footprint to footprint).
  const Pose2 other{me.x_m + w.world.child.length_m + 0.1, 0.0, M_PI};
  const robot::RangeScan two = ChildRingScan(ring, w.world.child, 0, {me, other}, parts, Pose2{},
                                             {}, w.world.room.half_size_m, noise);
  double bearing = 0.0;
  EXPECT_NEAR(two.NearestM(&bearing), 0.1, 1e-9);
  EXPECT_NEAR(std::fabs(bearing), M_PI, 1e-9);
  // The same poses and seed give the same noisy readings.
  util::Random a(7), b(7);
  ring.noise_sigma_m = 0.01;
  const robot::RangeScan ra = ChildRingScan(ring, w.world.child, 0, {me, other}, parts, Pose2{}, {},
                                            w.world.room.half_size_m, a);
  const robot::RangeScan rb = ChildRingScan(ring, w.world.child, 0, {me, other}, parts, Pose2{}, {},
                                            w.world.room.half_size_m, b);
  for (int i = 0; i < ra.beams; ++i) EXPECT_EQ(ra.range_m[i], rb.range_m[i]);
}

}  // namespace
}  // namespace mdock::sim
