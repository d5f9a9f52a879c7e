// The topics the three processes speak on, one definition each: ROS 2 name (without the
// "rt/" wire prefix), type and QoS. The README's topic table lists the same.
#pragma once

#include <string>

#include "mdock/transport/dds.hpp"
#include "mdock/transport/dds_types.hpp"

namespace mdock::transport {

struct TopicInfo {
  const char* ros_name;  // e.g. "child/cmd_vel"
  const dds_topic_descriptor_t* type;
  QosProfile qos;
  const char* from;  // publisher: "world", "child" or "mother"
  const char* to;
};

// A topic of samples of the IDL type T.
template <class T>
struct Topic {
  TopicInfo info;
};

namespace topics {
extern const Topic<wire::Image> kCameraImage;                // world -> child (bgr8)
extern const Topic<wire::Odometry> kChildOdometry;           // world -> child (encoders)
extern const Topic<wire::Twist> kChildCmdVel;                // child -> world
extern const Topic<wire::ImageFeatures> kChildFeatures;      // child -> mother
extern const Topic<wire::TaskState> kChildTaskState;         // child -> world
extern const Topic<wire::Twist> kMotherCmdVel;               // mother -> world
extern const Topic<wire::PlatformCommand> kPlatformCommand;  // mother -> world
extern const Topic<wire::PlatformState> kPlatformState;      // world -> child, mother
extern const Topic<wire::TaskState> kMotherTaskState;        // mother -> world
}  // namespace topics

// Every topic above, for listings.
const TopicInfo* const* AllTopics(int* count);

// The topic's name under an optional namespace ("" or e.g. "robots/a"), as ROS 2 remaps.
std::string TopicName(const TopicInfo& topic, const std::string& ns);
template <class T>
std::string TopicName(const Topic<T>& topic, const std::string& ns) {
  return TopicName(topic.info, ns);
}

template <class T>
Writer<T> MakeWriter(const Participant& p, const Topic<T>& topic, const std::string& ns) {
  return Writer<T>(p, TopicName(topic, ns), topic.info.qos);
}
template <class T>
Reader<T> MakeReader(const Participant& p, const Topic<T>& topic, const std::string& ns) {
  return Reader<T>(p, TopicName(topic, ns), topic.info.qos);
}

}  // namespace mdock::transport
