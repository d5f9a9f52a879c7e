// The topics the three processes speak on, one definition each: ROS 2 name (without the
// "rt/" wire prefix), type and QoS. The README's topic table lists the same.
#pragma once

#include <string>

#include "mdock/transport/dds.hpp"

namespace mdock::transport {

struct TopicSpec {
  const char* ros_name;          // e.g. "child/cmd_vel"
  const dds_topic_descriptor_t* type;
  QosProfile qos;
  const char* from;              // publisher: "world", "child" or "mother"
  const char* to;
};

namespace topics {
extern const TopicSpec kCameraImage;      // world -> child: sensor_msgs/Image (bgr8)
extern const TopicSpec kChildOdometry;    // world -> child: nav_msgs/Odometry (encoders)
extern const TopicSpec kChildCmdVel;      // child -> world: geometry_msgs/Twist
extern const TopicSpec kChildFeatures;    // child -> mother: mdock_msgs/ImageFeatures
extern const TopicSpec kChildTaskState;   // child -> world: mdock_msgs/TaskState
extern const TopicSpec kMotherCmdVel;     // mother -> world: geometry_msgs/Twist
extern const TopicSpec kPlatformCommand;  // mother -> world: mdock_msgs/PlatformCommand
extern const TopicSpec kPlatformState;    // world -> child, mother: mdock_msgs/PlatformState
extern const TopicSpec kMotherTaskState;  // mother -> world: mdock_msgs/TaskState
}  // namespace topics

// Every topic above, for listings.
const TopicSpec* const* AllTopics(int* count);

// The topic's name under an optional namespace ("" or e.g. "robots/a"), as ROS 2 remaps.
std::string TopicName(const TopicSpec& spec, const std::string& ns);

inline Writer MakeWriter(const Participant& p, const TopicSpec& spec, const std::string& ns) {
  return Writer(p, spec.type, TopicName(spec, ns), spec.qos);
}
inline Reader MakeReader(const Participant& p, const TopicSpec& spec, const std::string& ns) {
  return Reader(p, spec.type, TopicName(spec, ns), spec.qos);
}

}  // namespace mdock::transport
