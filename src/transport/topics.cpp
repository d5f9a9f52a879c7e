#include "mdock/transport/topics.hpp"

namespace mdock::transport {

namespace topics {
const Topic<wire::Image> kCameraImage{{"child/camera/image_raw", DdsType<wire::Image>::descriptor(),
                                       QosProfile::kBestEffort5, "world", "child"}};
const Topic<wire::Odometry> kChildOdometry{{"child/odom", DdsType<wire::Odometry>::descriptor(),
                                            QosProfile::kReliable10, "world", "child"}};
const Topic<wire::Twist> kChildCmdVel{{"child/cmd_vel", DdsType<wire::Twist>::descriptor(),
                                       QosProfile::kReliable10, "child", "world"}};
const Topic<wire::ImageFeatures> kChildFeatures{{"child/features",
                                                 DdsType<wire::ImageFeatures>::descriptor(),
                                                 QosProfile::kReliable10, "child", "mother"}};
const Topic<wire::TaskState> kChildTaskState{{"child/task_state",
                                              DdsType<wire::TaskState>::descriptor(),
                                              QosProfile::kReliable10, "child", "world"}};
const Topic<wire::Twist> kMotherCmdVel{{"mother/cmd_vel", DdsType<wire::Twist>::descriptor(),
                                        QosProfile::kReliable10, "mother", "world"}};
const Topic<wire::PlatformCommand> kPlatformCommand{{"mother/platform/command",
                                                     DdsType<wire::PlatformCommand>::descriptor(),
                                                     QosProfile::kReliable10, "mother", "world"}};
const Topic<wire::PlatformState> kPlatformState{
    {"mother/platform/state", DdsType<wire::PlatformState>::descriptor(), QosProfile::kReliable10,
     "world", "child, mother"}};
const Topic<wire::TaskState> kMotherTaskState{{"mother/task_state",
                                               DdsType<wire::TaskState>::descriptor(),
                                               QosProfile::kReliable10, "mother", "world"}};
}  // namespace topics

const TopicInfo* const* AllTopics(int* count) {
  static const TopicInfo* const all[] = {
      &topics::kCameraImage.info,     &topics::kChildOdometry.info,
      &topics::kChildCmdVel.info,     &topics::kChildFeatures.info,
      &topics::kChildTaskState.info,  &topics::kMotherCmdVel.info,
      &topics::kPlatformCommand.info, &topics::kPlatformState.info,
      &topics::kMotherTaskState.info};
  *count = static_cast<int>(sizeof all / sizeof all[0]);
  return all;
}

std::string TopicName(const TopicInfo& topic, const std::string& ns) {
  if (ns.empty()) return topic.ros_name;
  std::string prefix = ns;
  while (!prefix.empty() && prefix.front() == '/') prefix.erase(prefix.begin());
  while (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
  return prefix.empty() ? std::string(topic.ros_name) : prefix + "/" + topic.ros_name;
}

}  // namespace mdock::transport
