#include "mdock/transport/topics.hpp"

#include "geometry_msgs/msg/Twist.h"
#include "mdock_msgs/msg/ImageFeatures.h"
#include "mdock_msgs/msg/PlatformCommand.h"
#include "mdock_msgs/msg/PlatformState.h"
#include "mdock_msgs/msg/TaskState.h"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/Image.h"

namespace mdock::transport {

namespace topics {
const TopicSpec kCameraImage{"child/camera/image_raw", &sensor_msgs_msg_dds__Image__desc,
                             QosProfile::kBestEffort5, "world", "child"};
const TopicSpec kChildOdometry{"child/odom", &nav_msgs_msg_dds__Odometry__desc,
                               QosProfile::kReliable10, "world", "child"};
const TopicSpec kChildCmdVel{"child/cmd_vel", &geometry_msgs_msg_dds__Twist__desc,
                             QosProfile::kReliable10, "child", "world"};
const TopicSpec kChildFeatures{"child/features", &mdock_msgs_msg_dds__ImageFeatures__desc,
                               QosProfile::kReliable10, "child", "mother"};
const TopicSpec kChildTaskState{"child/task_state", &mdock_msgs_msg_dds__TaskState__desc,
                                QosProfile::kReliable10, "child", "world"};
const TopicSpec kMotherCmdVel{"mother/cmd_vel", &geometry_msgs_msg_dds__Twist__desc,
                              QosProfile::kReliable10, "mother", "world"};
const TopicSpec kPlatformCommand{"mother/platform/command", &mdock_msgs_msg_dds__PlatformCommand__desc,
                                 QosProfile::kReliable10, "mother", "world"};
const TopicSpec kPlatformState{"mother/platform/state", &mdock_msgs_msg_dds__PlatformState__desc,
                               QosProfile::kReliable10, "world", "child, mother"};
const TopicSpec kMotherTaskState{"mother/task_state", &mdock_msgs_msg_dds__TaskState__desc,
                                 QosProfile::kReliable10, "mother", "world"};
}  // namespace topics

const TopicSpec* const* AllTopics(int* count) {
  static const TopicSpec* const all[] = {
      &topics::kCameraImage,   &topics::kChildOdometry,    &topics::kChildCmdVel,
      &topics::kChildFeatures, &topics::kChildTaskState,   &topics::kMotherCmdVel,
      &topics::kPlatformCommand, &topics::kPlatformState, &topics::kMotherTaskState};
  *count = static_cast<int>(sizeof all / sizeof all[0]);
  return all;
}

std::string TopicName(const TopicSpec& spec, const std::string& ns) {
  if (ns.empty()) return spec.ros_name;
  std::string prefix = ns;
  while (!prefix.empty() && prefix.front() == '/') prefix.erase(prefix.begin());
  while (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
  return prefix.empty() ? std::string(spec.ros_name) : prefix + "/" + spec.ros_name;
}

}  // namespace mdock::transport
