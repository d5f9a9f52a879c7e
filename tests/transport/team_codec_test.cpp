// The team's messages on the wire: the mother's status, her mission, her station's state
// and the proximity rings survive the round trip (through Cyclone too), values we do not
// know are refused; the child's id and priority ride with its features.
#include "mdock/transport/team_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mdock/transport/codec.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/dds_types.hpp"

namespace mdock::transport {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(TeamCodec, MotherStatusRoundTripAndUnknownValuesAreRefused) {
  control::MotherStatus s;
  s.seq = 77;
  s.stamp_s = 1234.5;
  s.state = control::MotherState::kDirecting;
  s.station_state = static_cast<std::uint8_t>(control::StationState::kServing);
  s.served_child_id = 3;
  s.release_child_id = 0;
  s.sweep_blocked = true;
  control::MotherStatus back;
  ASSERT_TRUE(MotherStatusFromWire(WireFromMotherStatus(s), &back));
  EXPECT_EQ(back.seq, 77u);
  EXPECT_NEAR(back.stamp_s, 1234.5, 1e-9);
  EXPECT_EQ(back.state, control::MotherState::kDirecting);
  EXPECT_EQ(back.station_state, s.station_state);
  EXPECT_EQ(back.served_child_id, 3u);
  EXPECT_TRUE(back.sweep_blocked);

  auto w = WireFromMotherStatus(s);
  w.served_child_id = 9;  // ids are 1..8
  EXPECT_FALSE(MotherStatusFromWire(w, &back));
  w = WireFromMotherStatus(s);
  w.station_state = 10;
  EXPECT_FALSE(MotherStatusFromWire(w, &back));
  w = WireFromMotherStatus(s);
  w.mother_state = 8;
  EXPECT_FALSE(MotherStatusFromWire(w, &back));
  EXPECT_EQ(back.served_child_id, 3u) << "a refused message leaves *out untouched";
}

TEST(TeamCodec, AReleaseCarriesItsParkTargetAndANonFiniteOneIsRefused) {
  control::MotherStatus s;
  s.release_child_id = 2;
  s.release_park = {true, -1.25, 0.75, 1.5};
  control::MotherStatus back;
  ASSERT_TRUE(MotherStatusFromWire(WireFromMotherStatus(s), &back));
  EXPECT_EQ(back.release_child_id, 2u);
  EXPECT_TRUE(back.release_park.given);
  EXPECT_EQ(back.release_park.x_m, -1.25);
  EXPECT_EQ(back.release_park.y_m, 0.75);
  EXPECT_EQ(back.release_park.yaw_rad, 1.5);
  auto w = WireFromMotherStatus(s);
  w.release_park.y = kInf;
  EXPECT_FALSE(MotherStatusFromWire(w, &back));
  w.release_park_given = false;  // not given: its pose is not read
  ASSERT_TRUE(MotherStatusFromWire(w, &back));
  EXPECT_FALSE(back.release_park.given);
}

TEST(TeamCodec, MissionRoundTripAndUnknownValuesAreRefused) {
  MissionMessage m;
  m.docking_id = 99;
  m.mission.retrieve_mask = 0b0110;
  m.mission.deploy_mask = 0b0001;
  m.mission.policy = control::GrantPolicy::kPriority;
  m.stowed.fill(-1);
  m.stowed[0] = 2;
  MissionMessage back;
  ASSERT_TRUE(MissionFromWire(WireFromMission(m, 5.0), &back));
  EXPECT_EQ(back.docking_id, 99u);
  EXPECT_EQ(back.mission.retrieve_mask, 0b0110u);
  EXPECT_EQ(back.mission.deploy_mask, 0b0001u);
  EXPECT_EQ(back.mission.policy, control::GrantPolicy::kPriority);
  EXPECT_EQ(back.stowed[0], 2);
  EXPECT_EQ(back.stowed[1], -1);

  auto w = WireFromMission(m, 5.0);
  w.retrieve_mask = 1u << 8;  // child 9
  EXPECT_FALSE(MissionFromWire(w, &back));
  w = WireFromMission(m, 5.0);
  w.policy = 3;
  EXPECT_FALSE(MissionFromWire(w, &back));
  w = WireFromMission(m, 5.0);
  w.stowed_capsule[4] = 8;  // capsules are 0..7
  EXPECT_FALSE(MissionFromWire(w, &back));
}

TEST(TeamCodec, StationStateCarriesTheCapsulesAndRecords) {
  control::StationTaskState s;
  s.state = control::StationState::kServing;
  s.current = 2;
  s.mother.state = control::MotherState::kAligning;
  s.capsule_child[0] = 3;
  s.children[2].job = control::ChildJob::kStowed;
  s.children[2].capsule = 0;
  s.children[2].finished_s = 41.5;
  s.children[1].job = control::ChildJob::kToRetrieve;
  s.children[1].serves = 2;
  s.children[1].wait_s = 7.25;
  s.children[0].job = control::ChildJob::kFailed;
  s.children[0].failure = control::FailureCause::kLost;
  auto w = WireFromStation(s, 3, 1234, "granted by the policy", 9.0);
  w.peers = 3;
  StationReport r;
  ASSERT_TRUE(StationFromWire(w, &r));
  EXPECT_EQ(r.docking_id, 1234u);
  EXPECT_EQ(r.peers, 3u);
  EXPECT_EQ(r.cause, "granted by the policy");
  EXPECT_EQ(r.station.state, control::StationState::kServing);
  EXPECT_EQ(r.station.current, 2u);
  EXPECT_EQ(r.station.mother.state, control::MotherState::kAligning);
  EXPECT_EQ(r.station.capsule_child[0], 3u);
  EXPECT_EQ(r.station.children[2].job, control::ChildJob::kStowed);
  EXPECT_EQ(r.station.children[2].capsule, 0);
  EXPECT_DOUBLE_EQ(r.station.children[2].finished_s, 41.5);
  EXPECT_EQ(r.station.children[1].serves, 2);
  EXPECT_DOUBLE_EQ(r.station.children[1].wait_s, 7.25);
  EXPECT_EQ(r.station.children[0].failure, control::FailureCause::kLost);
  EXPECT_DOUBLE_EQ(r.station.children[5].finished_s, -1.0);

  auto bad = w;
  bad.job[3] = 6;
  EXPECT_FALSE(StationFromWire(bad, &r));
  bad = w;
  bad.capsule_child[1] = 9;
  EXPECT_FALSE(StationFromWire(bad, &r));
  bad = w;
  bad.wait_s[0] = std::nan("");
  EXPECT_FALSE(StationFromWire(bad, &r));
  bad = w;
  bad.state = 10;
  EXPECT_FALSE(StationFromWire(bad, &r));
}

TEST(TeamCodec, RingsAsLaserScansAndUnreadableBeamsCountAsObstacles) {
  robot::RangeScan scan;
  scan.beams = 4;
  scan.range_m = {0.5, kInf, 0.25, 0.75};
  std::array<float, robot::RangeScan::kMaxBeams> storage{};
  const auto w = WireFromRangeScan(scan, 1.0, "mother_base_link", 3.0, &storage);
  EXPECT_FLOAT_EQ(w.angle_min, 0.0f);
  EXPECT_FLOAT_EQ(w.angle_increment, static_cast<float>(M_PI / 2));
  EXPECT_FLOAT_EQ(w.angle_max, static_cast<float>(3 * M_PI / 2));
  EXPECT_FLOAT_EQ(w.range_max, 1.0f);
  ASSERT_EQ(w.ranges._length, 4u);
  robot::RangeScan back;
  ASSERT_TRUE(RangeScanFromWire(w, &back));
  EXPECT_EQ(back.beams, 4);
  EXPECT_NEAR(back.range_m[0], 0.5, 1e-7);
  EXPECT_TRUE(std::isinf(back.range_m[1]));
  EXPECT_NEAR(back.range_m[2], 0.25, 1e-7);
  // A NaN (invalid) and a -inf (too near) reading: an obstacle at 0, never a clear beam.
  storage[1] = std::numeric_limits<float>::quiet_NaN();
  storage[3] = -std::numeric_limits<float>::infinity();
  ASSERT_TRUE(RangeScanFromWire(w, &back));
  EXPECT_EQ(back.range_m[1], 0.0);
  EXPECT_EQ(back.range_m[3], 0.0);
  // Beams not spread evenly from 0 around the circle, or more than a ring holds: refused.
  auto bad = w;
  bad.angle_increment = 0.1f;
  EXPECT_FALSE(RangeScanFromWire(bad, &back));
  bad = w;
  bad.angle_min = 1.0f;
  EXPECT_FALSE(RangeScanFromWire(bad, &back));
  std::array<float, 40> many{};
  bad = w;
  bad.ranges._buffer = many.data();
  bad.ranges._length = 40;
  EXPECT_FALSE(RangeScanFromWire(bad, &back));
}

TEST(TeamCodec, TheMessagesCrossCycloneIntact) {
  ::unsetenv("CYCLONEDDS_URI");
  UseLoopbackUnlessConfigured();
  const Participant a(78), b(78);
  const Reader<wire::LaserScan> scan_in(b, "mother/proximity", QosProfile::kReliable10);
  const Writer<wire::LaserScan> scan_out(a, "mother/proximity", QosProfile::kReliable10);
  const Reader<wire::StationState> station_in(b, "mother/station/state", QosProfile::kReliable10);
  const Writer<wire::StationState> station_out(a, "mother/station/state", QosProfile::kReliable10);
  for (int i = 0; i < 200 && (scan_out.MatchedReaders() == 0 || station_out.MatchedReaders() == 0);
       ++i) {
    scan_in.Wait(DDS_MSECS(10));
  }
  robot::RangeScan scan;
  scan.beams = 36;
  for (int i = 0; i < 36; ++i) scan.range_m[i] = i % 3 == 0 ? kInf : 0.1 * i;
  std::array<float, robot::RangeScan::kMaxBeams> storage{};
  scan_out.Write(WireFromRangeScan(scan, 1.0, "mother_base_link", 1.0, &storage));
  control::StationTaskState s;
  s.state = control::StationState::kStowing;
  s.capsule_child[2] = 1;
  s.children[0].job = control::ChildJob::kStowed;
  station_out.Write(WireFromStation(s, 3, 5, "child docked", 2.0));

  Sample<wire::LaserScan> scan_sample;
  ASSERT_TRUE(scan_in.Wait(DDS_SECS(5)));
  ASSERT_TRUE(scan_in.Take(scan_sample.get()));
  robot::RangeScan back;
  ASSERT_TRUE(RangeScanFromWire(*scan_sample, &back));
  ASSERT_EQ(back.beams, 36);
  for (int i = 0; i < 36; ++i) {
    if (i % 3 == 0) {
      EXPECT_TRUE(std::isinf(back.range_m[i])) << i;
    } else {
      EXPECT_NEAR(back.range_m[i], 0.1 * i, 1e-6) << i;
    }
  }
  Sample<wire::StationState> station_sample;
  ASSERT_TRUE(station_in.Wait(DDS_SECS(5)));
  ASSERT_TRUE(station_in.Take(station_sample.get()));
  StationReport r;
  ASSERT_TRUE(StationFromWire(*station_sample, &r));
  EXPECT_EQ(r.station.state, control::StationState::kStowing);
  EXPECT_EQ(r.station.capsule_child[2], 1u);
  EXPECT_EQ(r.cause, "child docked");
}

TEST(TeamCodec, FeaturesCarryTheChildsIdAndPriority) {
  control::FeatureMessage m;
  m.seq = 4;
  m.child_id = 8;
  m.priority = -3;
  m.child_state = control::ChildState::kWaiting;
  control::FeatureMessage back;
  ASSERT_TRUE(FeatureMessageFromWire(WireFromFeatureMessage(m), &back));
  EXPECT_EQ(back.child_id, 8u);
  EXPECT_EQ(back.priority, -3);
  EXPECT_EQ(back.child_state, control::ChildState::kWaiting);
  auto w = WireFromFeatureMessage(m);
  w.child_id = 9;
  EXPECT_FALSE(FeatureMessageFromWire(w, &back));
  // A raise's capsule rides in the platform command.
  control::PlatformCommand c = control::PlatformCommand::kHold;
  int capsule = -5;
  ASSERT_TRUE(PlatformCommandFromWire(
      WireFromPlatformCommand(control::PlatformCommand::kRaise, 1.0, 2), &c, &capsule));
  EXPECT_EQ(c, control::PlatformCommand::kRaise);
  EXPECT_EQ(capsule, 2);
  auto pw = WireFromPlatformCommand(control::PlatformCommand::kRaise, 1.0, 2);
  pw.capsule = 8;
  EXPECT_FALSE(PlatformCommandFromWire(pw, &c, &capsule));
}

}  // namespace
}  // namespace mdock::transport
