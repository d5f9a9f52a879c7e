// The topics the three processes speak on, one definition each: ROS 2 name (without the
// "rt/" wire prefix), type and QoS. The README's topic table lists the same.
#pragma once

#include <cstdint>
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
// The proximity rings (sensor_msgs/LaserScan).
extern const Topic<wire::LaserScan> kChildProximity;   // world -> child
extern const Topic<wire::LaserScan> kMotherProximity;  // world -> mother
// A team's: the mission, the mother's heading, her status for the children (grant, wait,
// release) and her station's state (capsules, the children's records); each child reads
// its own platform reading (whether the station holds it).
extern const Topic<wire::StationMission> kStationMission;     // world -> mother
extern const Topic<wire::Odometry> kMotherOdometry;           // world -> mother
extern const Topic<wire::MotherStatus> kMotherStatus;         // mother -> children
extern const Topic<wire::StationState> kStationState;         // mother -> world
extern const Topic<wire::PlatformState> kChildPlatformState;  // world -> child
// The mission she works on now (a goal's, or the world's), each step: the world adopts
// its docking id (0: none).
extern const Topic<wire::StationMission> kActiveMission;  // mother -> world
}  // namespace topics

// Every topic above, for listings.
const TopicInfo* const* AllTopics(int* count);

// The topic's name under an optional namespace ("" or e.g. "robots/a"), as ROS 2 remaps.
// In a team, child id's topics live in its own namespace: child_id 2 turns
// "child/cmd_vel" into "child_2/cmd_vel" (the mother's are shared).
std::string TopicName(const TopicInfo& topic, const std::string& ns, std::uint32_t child_id = 0);
// A ROS name (topic or action, e.g. "mother/retrieve") under an optional namespace.
std::string NamespacedName(const std::string& name, const std::string& ns);
template <class T>
std::string TopicName(const Topic<T>& topic, const std::string& ns, std::uint32_t child_id = 0) {
  return TopicName(topic.info, ns, child_id);
}

template <class T>
Writer<T> MakeWriter(const Participant& p, const Topic<T>& topic, const std::string& ns,
                     std::uint32_t child_id = 0) {
  return Writer<T>(p, TopicName(topic, ns, child_id), topic.info.qos);
}
template <class T>
Reader<T> MakeReader(const Participant& p, const Topic<T>& topic, const std::string& ns,
                     std::uint32_t child_id = 0) {
  return Reader<T>(p, TopicName(topic, ns, child_id), topic.info.qos);
}

}  // namespace mdock::transport
