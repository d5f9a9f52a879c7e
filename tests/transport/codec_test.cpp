#include "mdock/transport/codec.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mdock::transport {
namespace {

TEST(Codec, TimeRoundTrip) {
  const builtin_interfaces_msg_dds__Time_ t = TimeFromSeconds(12.345678901);
  EXPECT_EQ(t.sec, 12);
  EXPECT_EQ(t.nanosec, 345678901u);
  EXPECT_NEAR(SecondsFromTime(t), 12.345678901, 1e-9);
  EXPECT_EQ(TimeFromSeconds(-1.0).sec, 0);
  EXPECT_EQ(TimeFromSeconds(1.9999999999).sec, 2);  // rounds up into the next second
  EXPECT_EQ(TimeFromSeconds(1.9999999999).nanosec, 0u);
  EXPECT_EQ(TimeFromSeconds(NAN).nanosec, 0u);
}

TEST(Codec, CommandsFollowRep103) {
  const geometry_msgs_msg_dds__Twist_ t = TwistFromChildCommand({0.2, -0.5});
  EXPECT_EQ(t.linear.x, 0.2);
  EXPECT_EQ(t.angular.z, -0.5);
  EXPECT_EQ(t.linear.y, 0.0);
  const control::ChildCommand c = ChildCommandFromTwist(t);
  EXPECT_EQ(c.v_mps, 0.2);
  EXPECT_EQ(c.omega_radps, -0.5);
  const geometry_msgs_msg_dds__Twist_ m = TwistFromMotherOmega(0.15);
  EXPECT_EQ(m.linear.x, 0.0);
  EXPECT_EQ(m.angular.z, 0.15);
}

TEST(Codec, FeatureMessageRoundTripAndBadState) {
  control::FeatureMessage m;
  m.seq = 41;
  m.capture_time_s = 3.25;
  m.features = {true, 319.5, 150.25, -0.0125, 287.0};
  m.child_state = control::ChildState::kMatching;
  const mdock_msgs_msg_dds__ImageFeatures_ w = WireFromFeatureMessage(m);
  EXPECT_STREQ(w.header.frame_id, "child_camera");
  control::FeatureMessage back;
  ASSERT_TRUE(FeatureMessageFromWire(w, &back));
  EXPECT_EQ(back.seq, 41u);
  EXPECT_DOUBLE_EQ(back.capture_time_s, 3.25);
  EXPECT_EQ(back.features.found, true);
  EXPECT_EQ(back.features.vh_px, 150.25);
  EXPECT_EQ(back.features.kh, -0.0125);
  EXPECT_EQ(back.child_state, control::ChildState::kMatching);
  mdock_msgs_msg_dds__ImageFeatures_ bad = w;
  bad.child_state = 200;
  control::FeatureMessage untouched;
  untouched.seq = 9;
  EXPECT_FALSE(FeatureMessageFromWire(bad, &untouched));
  EXPECT_EQ(untouched.seq, 9u);
}

}  // namespace
}  // namespace mdock::transport
