// fastdds_peer: an eProsima Fast DDS participant that receives our Twist and ImageFeatures and
// sends a Twist back, printing what it got as lines for fastdds_crosscheck_test to check.
//
// Usage: fastdds_peer PREFIX LX LY LZ AX AY AZ [TIMEOUT_S]
//   Joins the domain of ROS_DOMAIN_ID, reads rt/PREFIX/cmd_vel and rt/PREFIX/features and
//   writes the Twist (LX..AZ, any strtod format, e.g. %a) on rt/PREFIX/reply_cmd_vel every
//   100 ms until it has one sample of each and stdin is at end of file (the test closes it
//   once it has the reply, since the peer cannot see when our reader has matched).
// Output (stdout, one line each, doubles in %a so that they compare exactly):
//   TYPE <topic> <type name>          for each topic, the names as they go on the wire
//   MATCHED                           both readers and the writer have a remote peer
//   TWIST lx ly lz ax ay az           the first Twist received
//   FEATURES sec nanosec seq found uh_px vh_px kh su_px child_state frame_id
//   DONE
// Exit: 0 done, 1 usage, 2 DDS setup failed, 3 timed out (a NOT line says what was missing).
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <poll.h>
#include <unistd.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "mdock_msgs/msg/ImageFeaturesPubSubTypes.h"

namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using Twist = geometry_msgs::msg::dds_::Twist_;
using Features = mdock_msgs::msg::dds_::ImageFeatures_;

enum Exit { kOk = 0, kUsage = 1, kSetup = 2, kTimeout = 3 };

// Cyclone's loopback configuration (src/transport/dds.cpp) gives participant indices 0..32.
constexpr std::uint32_t kPeerIndices = 33;

bool ParseDouble(const char* text, double* value) {
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text, &end);
  return errno == 0 && end != text && *end == '\0';
}

// ROS_DOMAIN_ID as ROS 2 reads it: unset or empty is domain 0.
bool DomainFromEnvironment(dds::DomainId_t* domain) {
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (!env || !*env) {
    *domain = 0;
    return true;
  }
  char* end = nullptr;
  errno = 0;
  const long id = std::strtol(env, &end, 10);
  if (errno || *end || id < 0 || id > 232) return false;
  *domain = static_cast<dds::DomainId_t>(id);
  return true;
}

Locator_t Loopback() {
  Locator_t locator;  // UDPv4, port 0: Fast DDS fills in the well-known port
  IPLocator::setIPv4(locator, 127, 0, 0, 1);
  return locator;
}

// UDP on 127.0.0.1 only, no shared memory and no multicast, discovery by unicast to the
// well-known ports of 127.0.0.1: the same as our Cyclone loopback configuration, so that the
// two really meet over UDP and nothing leaves the machine.
dds::DomainParticipantQos LoopbackParticipantQos() {
  dds::DomainParticipantQos qos;
  qos.name("mdock_fastdds_peer");
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  // An initial peer without a port stands for the ports of participant ids 0..range-1.
  udp->maxInitialPeersRange = kPeerIndices;
  qos.transport().use_builtin_transports = false;  // they would add SHM (and UDP on all NICs)
  qos.transport().user_transports.push_back(udp);
  qos.wire_protocol().builtin.initialPeersList.push_back(Loopback());
  // Giving the metatraffic unicast locator keeps Fast DDS from adding its multicast ones.
  qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(Loopback());
  qos.wire_protocol().default_unicast_locator_list.push_back(Loopback());
  return qos;
}

// ROS 2's default profile, as QosProfile::kReliable10: reliable, keep last 10, volatile.
// XCDR1 spelt out although it is Fast DDS 2.9's default, since it is what we check.
dds::DataReaderQos ReaderQos() {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.type_consistency().representation.m_value = {dds::XCDR_DATA_REPRESENTATION};
  qos.data_sharing().off();  // over UDP, as with Cyclone
  return qos;
}

dds::DataWriterQos WriterQos() {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.representation().m_value = {dds::XCDR_DATA_REPRESENTATION};
  qos.data_sharing().off();
  // A sample that reaches Cyclone before it knows this writer is dropped, and Cyclone holds
  // the later ones until a heartbeat settles the gap; Fast DDS's come every 3 s by default.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
  return qos;
}

// True once stdin is at end of file (or has anything to say): the test is done with us.
bool StdinClosed() {
  pollfd fd{STDIN_FILENO, POLLIN, 0};
  if (::poll(&fd, 1, 0) <= 0) return false;
  char buffer[64];
  return ::read(STDIN_FILENO, buffer, sizeof buffer) >= 0;
}

void PrintTwist(const Twist& t) {
  std::printf("TWIST %a %a %a %a %a %a\n", t.linear().x(), t.linear().y(), t.linear().z(),
              t.angular().x(), t.angular().y(), t.angular().z());
}

void PrintFeatures(const Features& f) {
  std::printf("FEATURES %d %u %u %d %a %a %a %a %u %s\n", f.header().stamp().sec(),
              f.header().stamp().nanosec(), f.seq(), f.found() ? 1 : 0, f.uh_px(), f.vh_px(),
              f.kh(), f.su_px(), static_cast<unsigned>(f.child_state()),
              f.header().frame_id().c_str());
}

// Everything the peer creates; the destructor deletes it, so every exit path cleans up.
class Peer {
 public:
  ~Peer() {
    if (participant_) {
      participant_->delete_contained_entities();
      dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
  }

  bool Create(dds::DomainId_t domain, const std::string& prefix) {
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        domain, LoopbackParticipantQos());
    if (!participant_) return false;
    if (twist_type_.register_type(participant_) != ReturnCode::RETCODE_OK ||
        features_type_.register_type(participant_) != ReturnCode::RETCODE_OK) {
      return false;
    }
    dds::Subscriber* subscriber = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::Publisher* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    if (!subscriber || !publisher) return false;
    dds::Topic* cmd_vel = MakeTopic("rt/" + prefix + "/cmd_vel", twist_type_);
    dds::Topic* features = MakeTopic("rt/" + prefix + "/features", features_type_);
    dds::Topic* reply = MakeTopic("rt/" + prefix + "/reply_cmd_vel", twist_type_);
    if (!cmd_vel || !features || !reply) return false;
    twist_reader_ = subscriber->create_datareader(cmd_vel, ReaderQos());
    features_reader_ = subscriber->create_datareader(features, ReaderQos());
    reply_writer_ = publisher->create_datawriter(reply, WriterQos());
    return twist_reader_ && features_reader_ && reply_writer_;
  }

  bool Matched() const {
    dds::SubscriptionMatchedStatus twist, features;
    dds::PublicationMatchedStatus reply;
    twist_reader_->get_subscription_matched_status(twist);
    features_reader_->get_subscription_matched_status(features);
    reply_writer_->get_publication_matched_status(reply);
    return twist.current_count > 0 && features.current_count > 0 && reply.current_count > 0;
  }

  bool TakeTwist(Twist* twist) { return Take(twist_reader_, twist); }
  bool TakeFeatures(Features* features) { return Take(features_reader_, features); }
  void Reply(Twist* twist) { reply_writer_->write(twist); }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

  dds::Topic* MakeTopic(const std::string& name, const dds::TypeSupport& type) {
    dds::Topic* topic =
        participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    // The TopicDataType's name is the type name on the wire; the test checks it.
    if (topic) std::printf("TYPE %s %s\n", topic->get_name().c_str(), type->getName());
    return topic;
  }

  static bool Take(dds::DataReader* reader, void* sample) {
    dds::SampleInfo info;
    return reader->take_next_sample(sample, &info) == ReturnCode::RETCODE_OK && info.valid_data;
  }

  dds::DomainParticipant* participant_ = nullptr;
  dds::TypeSupport twist_type_{new geometry_msgs::msg::dds_::Twist_PubSubType()};
  dds::TypeSupport features_type_{new mdock_msgs::msg::dds_::ImageFeatures_PubSubType()};
  dds::DataReader* twist_reader_ = nullptr;
  dds::DataReader* features_reader_ = nullptr;
  dds::DataWriter* reply_writer_ = nullptr;
};

int Run(int argc, char** argv) {
  double values[6];
  bool ok = argc == 8 || argc == 9;
  for (int i = 0; ok && i < 6; ++i) ok = ParseDouble(argv[2 + i], &values[i]);
  double timeout_s = 10.0;
  if (ok && argc == 9) ok = ParseDouble(argv[8], &timeout_s) && timeout_s > 0;
  dds::DomainId_t domain = 0;
  if (!ok || !DomainFromEnvironment(&domain)) {
    std::fprintf(stderr, "usage: ROS_DOMAIN_ID=[0..232] %s PREFIX LX LY LZ AX AY AZ [TIMEOUT_S]\n",
                 argv[0]);
    return kUsage;
  }
  Twist reply;
  reply.linear().x(values[0]);
  reply.linear().y(values[1]);
  reply.linear().z(values[2]);
  reply.angular().x(values[3]);
  reply.angular().y(values[4]);
  reply.angular().z(values[5]);

  Peer peer;
  if (!peer.Create(domain, argv[1])) {
    std::fprintf(stderr, "fastdds_peer: creating the participant or its entities failed\n");
    return kSetup;
  }
  std::fflush(stdout);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(timeout_s));
  Clock::time_point next_reply = Clock::now();
  bool matched = false, got_twist = false, got_features = false, released = false;
  while (!(got_twist && got_features && released)) {
    if (Clock::now() > deadline) {
      std::printf("NOT%s%s%s%s\n", matched ? "" : " matched", got_twist ? "" : " twist",
                  got_features ? "" : " features", released ? "" : " released");
      return kTimeout;
    }
    if (!matched && peer.Matched()) {
      matched = true;
      std::printf("MATCHED\n");
    }
    if (matched && Clock::now() >= next_reply) {
      peer.Reply(&reply);
      next_reply = Clock::now() + std::chrono::milliseconds(100);
    }
    Twist twist;
    if (peer.TakeTwist(&twist) && !got_twist) {
      got_twist = true;
      PrintTwist(twist);
    }
    Features features;
    if (peer.TakeFeatures(&features) && !got_features) {
      got_features = true;
      PrintFeatures(features);
    }
    released = released || StdinClosed();
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // No wait for acknowledgements: the test releases us only once it holds the reply, and
  // Cyclone acknowledges in answer to Fast DDS's periodic heartbeat, every 3 s by default.
  std::printf("DONE\n");
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  const int code = Run(argc, argv);
  std::fflush(stdout);
  return code;
}
