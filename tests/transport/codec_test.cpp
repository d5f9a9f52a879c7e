#include "mdock/transport/codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  EXPECT_EQ(TimeFromSeconds(NAN).sec, 0);
}

TEST(Codec, StampsStayOrderedPast2038AndSaturateWithoutUndefinedBehaviour) {
  // 2038-01-19T03:14:08Z is 2^31 s: an int32 count of seconds would turn negative there.
  const double after_2038_s = 2147483648.0 + 12.25;
  const builtin_interfaces_msg_dds__Time_ t = TimeFromSeconds(after_2038_s);
  EXPECT_NEAR(SecondsFromTime(t), after_2038_s, 1e-6);
  EXPECT_GT(SecondsFromTime(t), SecondsFromTime(TimeFromSeconds(2147483647.0)));
  EXPECT_EQ(t.nanosec, 250000000u);
  // Beyond 2106, or infinite: the last second, never a wrapped or undefined one.
  for (double far : {4294967296.0, 1e20, HUGE_VAL}) {
    EXPECT_DOUBLE_EQ(SecondsFromTime(TimeFromSeconds(far)), 4294967295.0) << far;
  }
  EXPECT_DOUBLE_EQ(SecondsFromTime(TimeFromSeconds(-HUGE_VAL)), 0.0);
  // A stamp from a ROS 2 node with int32 sec -1 reads as the last second, not 1969.
  builtin_interfaces_msg_dds__Time_ w{};
  w.sec = -1;
  EXPECT_DOUBLE_EQ(SecondsFromTime(w), 4294967295.0);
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

// Found by fuzzing (tests/fuzz/corpus/dds_messages): a NaN or infinite feature on the wire
// was passed on to the mother's task machine.
TEST(Codec, AFeatureThatIsNotFiniteIsRefused) {
  control::FeatureMessage m;
  m.seq = 3;
  m.features = {true, 319.5, 150.25, -0.0125, 287.0};
  const mdock_msgs_msg_dds__ImageFeatures_ w = WireFromFeatureMessage(m);
  const double kBad[] = {std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()};
  for (double bad : kBad) {
    for (int field = 0; field < 4; ++field) {
      mdock_msgs_msg_dds__ImageFeatures_ x = w;
      double* fields[] = {&x.uh_px, &x.vh_px, &x.kh, &x.su_px};
      *fields[field] = bad;
      control::FeatureMessage untouched;
      untouched.seq = 9;
      EXPECT_FALSE(FeatureMessageFromWire(x, &untouched)) << "field " << field << " = " << bad;
      EXPECT_EQ(untouched.seq, 9u);
    }
  }
}

TEST(Codec, TaskStatesRoundTripAndUnknownValuesAreRefused) {
  control::ChildTaskState child;
  child.state = control::ChildState::kDirected;
  child.c4_events = 2;
  child.retries = 1;
  const mdock_msgs_msg_dds__TaskState_ w =
      WireFromChildTask(child, control::DockingMode::kIndependent,
                        "C3: entry condition (eq. 7) holds", 120, 118, 90, 12.5);
  EXPECT_STREQ(w.state_name, "directed");
  TaskReport r;
  ASSERT_TRUE(TaskReportFromWire(w, &r));
  EXPECT_EQ(r.robot, Robot::kChild);
  EXPECT_EQ(r.mode, control::DockingMode::kIndependent);
  EXPECT_EQ(r.child_state(), control::ChildState::kDirected);
  EXPECT_EQ(r.cause, "C3: entry condition (eq. 7) holds");
  EXPECT_EQ(r.steps, 120u);
  EXPECT_EQ(r.frames, 118u);
  EXPECT_EQ(r.frames_found, 90u);
  EXPECT_EQ(r.c4_events, 2u);
  EXPECT_EQ(r.retries, 1u);
  EXPECT_DOUBLE_EQ(r.stamp_s, 12.5);

  control::MotherTaskState mother;
  mother.state = control::MotherState::kHolding;
  mother.accepted = 280;
  mother.rejected = 3;
  const mdock_msgs_msg_dds__TaskState_ m =
      WireFromMotherTask(mother, control::DockingMode::kCoordinated, nullptr, 300, 283, 1.0);
  ASSERT_TRUE(TaskReportFromWire(m, &r));
  EXPECT_EQ(r.robot, Robot::kMother);
  EXPECT_EQ(r.mother_state(), control::MotherState::kHolding);
  EXPECT_EQ(r.cause, "");
  EXPECT_EQ(r.frames, 283u);
  EXPECT_EQ(r.frames_found, 280u);
  EXPECT_EQ(r.rejected, 3u);

  // A mother state beyond failed, a child state beyond failed, a robot, mode or failure we
  // do not know: refused, the report untouched.
  TaskReport untouched;
  untouched.steps = 7;
  for (int field = 0; field < 5; ++field) {
    mdock_msgs_msg_dds__TaskState_ bad = field == 0 ? m : w;
    if (field == 0) bad.state = static_cast<uint8_t>(control::MotherState::kFailed) + 1;
    if (field == 1) bad.state = static_cast<uint8_t>(control::ChildState::kFailed) + 1;
    if (field == 2) bad.robot = 2;
    if (field == 3) bad.mode = 2;
    if (field == 4) bad.failure = 7;
    EXPECT_FALSE(TaskReportFromWire(bad, &untouched)) << field;
    EXPECT_EQ(untouched.steps, 7u);
  }
}

TEST(Codec, PlatformStateAndCommand) {
  const PlatformReading r{0.5, false, false, true, true};
  const PlatformReading back = PlatformReadingFromWire(WireFromPlatformReading(r, 2.0));
  EXPECT_EQ(back.position, 0.5);
  EXPECT_FALSE(back.raised);
  EXPECT_FALSE(back.lowered);
  EXPECT_TRUE(back.child_on_platform);
  EXPECT_TRUE(back.undock_request);
  for (auto c : {control::PlatformCommand::kHold, control::PlatformCommand::kRaise,
                 control::PlatformCommand::kLower}) {
    control::PlatformCommand got = control::PlatformCommand::kHold;
    ASSERT_TRUE(PlatformCommandFromWire(WireFromPlatformCommand(c, 0.0), &got));
    EXPECT_EQ(got, c);
  }
  mdock_msgs_msg_dds__PlatformCommand_ bad =
      WireFromPlatformCommand(control::PlatformCommand::kLower, 0.0);
  bad.command = 3;
  control::PlatformCommand got = control::PlatformCommand::kRaise;
  EXPECT_FALSE(PlatformCommandFromWire(bad, &got));
  EXPECT_EQ(got, control::PlatformCommand::kRaise);
}

TEST(Codec, OdometryPoseAndIncrements) {
  const PlanarOdometry o{1.25, -0.5, 2.8, 0.1, -0.2};
  const nav_msgs_msg_dds__Odometry_ w = WireFromOdometry(o, 3.0);
  EXPECT_STREQ(w.header.frame_id, "odom");
  EXPECT_STREQ(w.child_frame_id, "child_base_link");
  // A unit quaternion about z.
  const auto& q = w.pose.pose.orientation;
  EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-15);
  const PlanarOdometry back = OdometryFromWire(w);
  EXPECT_DOUBLE_EQ(back.x_m, 1.25);
  EXPECT_NEAR(back.yaw_rad, 2.8, 1e-12);
  EXPECT_EQ(back.omega_radps, -0.2);

  // Driving 0.05 m forward while turning 0.1 rad, across the +-pi wrap: the increments
  // are what the encoders measured.
  PlanarOdometry from{0.0, 0.0, 3.1};
  const double distance = 0.05, turn = 0.1;
  const control::OdometryPose moved =
      control::IntegrateOdometry({from.x_m, from.y_m, from.yaw_rad}, distance, turn);
  PlanarOdometry to{moved.x_m, moved.y_m, std::remainder(moved.yaw_rad, 2.0 * M_PI)};
  ASSERT_LT(to.yaw_rad, 0.0);  // wrapped
  double d = 0, y = 0;
  OdometryIncrement(OdometryFromWire(WireFromOdometry(from, 0)),
                    OdometryFromWire(WireFromOdometry(to, 0)), &d, &y);
  EXPECT_NEAR(d, distance, 1e-12);
  EXPECT_NEAR(y, turn, 1e-12);
  // Reversing gives a negative distance.
  OdometryIncrement(to, from, &d, &y);
  EXPECT_NEAR(d, -distance, 1e-12);
  EXPECT_NEAR(y, -turn, 1e-12);
}

}  // namespace
}  // namespace mdock::transport
