// Our messages through Cyclone DDS in one process: the ROS 2 type names, topic names and
// QoS, and the values of every field after the round trip.
#include "mdock/transport/dds.hpp"
#include "mdock/transport/dds_types.hpp"
#include "mdock/transport/node_reports.hpp"
#include "mdock/transport/topics.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "geometry_msgs/msg/Twist.h"
#include "mdock_msgs/msg/ImageFeatures.h"

namespace mdock::transport {
namespace {

// A domain of its own, so the test neither sees nor disturbs a ROS 2 system nearby.
constexpr dds_domainid_t kTestDomain = 77;

TEST(Dds, TypeAndTopicNamesFollowRos2) {
  EXPECT_STREQ(geometry_msgs_msg_dds__Twist__desc.m_typename, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(mdock_msgs_msg_dds__ImageFeatures__desc.m_typename,
               "mdock_msgs::msg::dds_::ImageFeatures_");
  EXPECT_EQ(RosTopicName("cmd_vel"), "rt/cmd_vel");
  EXPECT_EQ(RosTopicName("/child/features"), "rt/child/features");
  // Key-less, as ROS 2's types are.
  EXPECT_EQ(geometry_msgs_msg_dds__Twist__desc.m_nkeys, 0u);
  EXPECT_EQ(mdock_msgs_msg_dds__ImageFeatures__desc.m_nkeys, 0u);
}

TEST(Dds, EachChildOfATeamSpeaksInItsOwnNamespace) {
  EXPECT_EQ(TopicName(topics::kChildCmdVel, ""), "child/cmd_vel");
  EXPECT_EQ(TopicName(topics::kChildCmdVel, "", 2), "child_2/cmd_vel");
  EXPECT_EQ(TopicName(topics::kCameraImage, "robots/a", 3), "robots/a/child_3/camera/image_raw");
  EXPECT_EQ(TopicName(topics::kChildPlatformState, "", 1), "child_1/platform/state");
  // The mother's topics are shared by the team.
  EXPECT_EQ(TopicName(topics::kMotherStatus, "", 2), "mother/status");
  EXPECT_EQ(TopicName(topics::kPlatformState, "/robots/", 2), "robots/mother/platform/state");
}

TEST(Dds, DomainComesFromRosDomainId) {
  ::setenv("ROS_DOMAIN_ID", "42", 1);
  EXPECT_EQ(DomainFromEnvironment(), 42u);
  ::setenv("ROS_DOMAIN_ID", "x", 1);
  EXPECT_THROW(DomainFromEnvironment(), DdsError);
  ::setenv("ROS_DOMAIN_ID", "300", 1);
  EXPECT_THROW(DomainFromEnvironment(), DdsError);
  ::unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(DomainFromEnvironment(), 0u);
}

TEST(Dds, LoopbackConfigUnlessTheUserGivesOne) {
  ::setenv("CYCLONEDDS_URI", "file:///etc/mine.xml", 1);
  EXPECT_FALSE(UseLoopbackUnlessConfigured());
  EXPECT_STREQ(std::getenv("CYCLONEDDS_URI"), "file:///etc/mine.xml");
  ::unsetenv("CYCLONEDDS_URI");
  EXPECT_TRUE(UseLoopbackUnlessConfigured());
  EXPECT_NE(std::string(std::getenv("CYCLONEDDS_URI")).find("<NetworkInterface name=\"lo\"/>"),
            std::string::npos);
}

// The entities directly under a participant (its topics, readers, writers, waitsets...).
dds_return_t ChildCount(const Participant& p) { return dds_get_children(p.get(), nullptr, 0); }

TEST(Dds, ACreationThatFailsMidwayLeavesNothingBehind) {
  // A name Cyclone refuses ('*' and ' ' are not allowed): dds_create_topic fails after the
  // endpoint's QoS was made. Everything made so far must go with the exception; the QoS
  // alone (408 bytes) leaked before, which only LeakSanitizer shows (the asan preset,
  // tools/sanitize.sh): run there, this test fails on a leak report.
  ::unsetenv("CYCLONEDDS_URI");
  UseLoopbackUnlessConfigured();
  const Participant p(kTestDomain);
  const dds_return_t before = ChildCount(p);
  ASSERT_GE(before, 0);
  for (QosProfile qos :
       {QosProfile::kReliable10, QosProfile::kBestEffort5, QosProfile::kActionStatus}) {
    try {
      const Writer<wire::Twist> w(p, "rt/no such* topic", qos, "serviceid=1;", true);
      ADD_FAILURE() << "a writer on a topic name Cyclone refuses";
    } catch (const DdsError& e) {
      EXPECT_NE(std::string(e.what()).find("dds_create_topic rt/no such* topic"), std::string::npos)
          << e.what();
    }
    EXPECT_THROW(Reader<wire::ImageFeatures>(p, "rt/no such* topic", qos, "", true), DdsError);
    EXPECT_EQ(ChildCount(p), before);
  }
  // The participant is still whole: a good pair made after the failures works.
  const Reader<wire::Twist> in(p, "child/cmd_vel", QosProfile::kReliable10);
  const Writer<wire::Twist> out(p, "child/cmd_vel", QosProfile::kReliable10);
  EXPECT_GT(ChildCount(p), before);
}

TEST(Dds, WriterTimesAreReportedInSeconds) {
  // Cyclone's writer counts its times in nanoseconds under "time_rexmit" and
  // "time_throttle"; the child's report names them with their unit, in seconds.
  ::unsetenv("CYCLONEDDS_URI");
  UseLoopbackUnlessConfigured();
  const Participant p(kTestDomain);
  const Writer<wire::ImageFeatures> w(p, "child/features", QosProfile::kReliable10);
  const std::map<std::string, std::uint64_t> stats = w.Statistics();
  ASSERT_EQ(stats.count("time_rexmit"), 1u) << "Cyclone's counter names changed";
  ASSERT_EQ(stats.count("time_throttle"), 1u);
  ChildNodeReport r;
  r.features_writer = stats;
  r.features_writer["time_rexmit"] = 1'500'000'000;  // 1.5 s
  r.features_writer["rexmit_bytes"] = 2600;
  const nlohmann::json j = ChildReportJson(r).at("features_writer");
  EXPECT_DOUBLE_EQ(j.at("time_rexmit_s").get<double>(), 1.5) << j.dump();
  EXPECT_TRUE(j.contains("time_throttle_s")) << j.dump();
  EXPECT_FALSE(j.contains("time_rexmit")) << j.dump();
  EXPECT_FALSE(j.contains("time_throttle")) << j.dump();
  EXPECT_EQ(j.at("rexmit_bytes").get<std::uint64_t>(), 2600u) << "counts stay counts";
}

TEST(Dds, TwistAndFeaturesMakeTheRoundTrip) {
  // Over the loopback configuration, as the processes run by default.
  ::unsetenv("CYCLONEDDS_URI");
  UseLoopbackUnlessConfigured();
  const Participant sender(kTestDomain), receiver(kTestDomain);
  const Reader<wire::Twist> twist_in(receiver, "child/cmd_vel", QosProfile::kReliable10);
  const Writer<wire::Twist> twist_out(sender, "child/cmd_vel", QosProfile::kReliable10);
  const Reader<wire::ImageFeatures> features_in(receiver, "child/features",
                                                QosProfile::kReliable10);
  const Writer<wire::ImageFeatures> features_out(sender, "child/features", QosProfile::kReliable10);
  for (int i = 0;
       i < 200 && (twist_out.MatchedReaders() == 0 || features_out.MatchedReaders() == 0); ++i) {
    dds_sleepfor(DDS_MSECS(10));
  }
  ASSERT_EQ(twist_out.MatchedReaders(), 1u);

  geometry_msgs_msg_dds__Twist_ twist{};
  twist.linear.x = 0.12;
  twist.angular.z = -0.34;
  twist_out.Write(twist);
  ASSERT_TRUE(twist_in.Wait(DDS_SECS(2)));
  geometry_msgs_msg_dds__Twist_ got{};
  ASSERT_TRUE(twist_in.Take(&got));
  EXPECT_EQ(got.linear.x, 0.12);
  EXPECT_EQ(got.angular.z, -0.34);
  EXPECT_EQ(got.linear.y, 0.0);

  mdock_msgs_msg_dds__ImageFeatures_ f{};
  f.header.stamp.sec = 12;
  f.header.stamp.nanosec = 345u;
  char frame_id[] = "child_camera";
  f.header.frame_id = frame_id;
  f.seq = 7;
  f.found = true;
  f.uh_px = 319.5;
  f.kh = -0.0125;
  f.su_px = 287.0;
  f.child_state = 2;
  features_out.Write(f);
  ASSERT_TRUE(features_in.Wait(DDS_SECS(2)));
  mdock_msgs_msg_dds__ImageFeatures_ r{};
  ASSERT_TRUE(features_in.Take(&r));
  EXPECT_EQ(r.seq, 7u);
  EXPECT_TRUE(r.found);
  EXPECT_EQ(r.uh_px, 319.5);
  EXPECT_EQ(r.kh, -0.0125);
  EXPECT_EQ(r.header.stamp.sec, 12);
  EXPECT_STREQ(r.header.frame_id, "child_camera");
  dds_sample_free(&r, &mdock_msgs_msg_dds__ImageFeatures__desc, DDS_FREE_CONTENTS);
}

}  // namespace
}  // namespace mdock::transport
