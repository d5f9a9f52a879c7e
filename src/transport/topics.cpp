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
const Topic<wire::LaserScan> kChildProximity{{"child/proximity",
                                              DdsType<wire::LaserScan>::descriptor(),
                                              QosProfile::kReliable10, "world", "child"}};
const Topic<wire::LaserScan> kMotherProximity{{"mother/proximity",
                                               DdsType<wire::LaserScan>::descriptor(),
                                               QosProfile::kReliable10, "world", "mother"}};
const Topic<wire::StationMission> kStationMission{{"mother/mission",
                                                   DdsType<wire::StationMission>::descriptor(),
                                                   QosProfile::kReliable10, "world", "mother"}};
const Topic<wire::Odometry> kMotherOdometry{{"mother/odom", DdsType<wire::Odometry>::descriptor(),
                                             QosProfile::kReliable10, "world", "mother"}};
const Topic<wire::MotherStatus> kMotherStatus{{"mother/status",
                                               DdsType<wire::MotherStatus>::descriptor(),
                                               QosProfile::kReliable10, "mother", "children"}};
const Topic<wire::StationState> kStationState{{"mother/station/state",
                                               DdsType<wire::StationState>::descriptor(),
                                               QosProfile::kReliable10, "mother", "world"}};
const Topic<wire::PlatformState> kChildPlatformState{
    {"child/platform/state", DdsType<wire::PlatformState>::descriptor(), QosProfile::kReliable10,
     "world", "child (team)"}};
const Topic<wire::StationMission> kActiveMission{{"mother/mission/active",
                                                  DdsType<wire::StationMission>::descriptor(),
                                                  QosProfile::kReliable10, "mother", "world"}};
}  // namespace topics

const TopicInfo* const* AllTopics(int* count) {
  static const TopicInfo* const all[] = {
      &topics::kCameraImage.info,     &topics::kChildOdometry.info,
      &topics::kChildCmdVel.info,     &topics::kChildFeatures.info,
      &topics::kChildTaskState.info,  &topics::kMotherCmdVel.info,
      &topics::kPlatformCommand.info, &topics::kPlatformState.info,
      &topics::kMotherTaskState.info, &topics::kChildProximity.info,
      &topics::kMotherProximity.info, &topics::kStationMission.info,
      &topics::kMotherOdometry.info,  &topics::kMotherStatus.info,
      &topics::kStationState.info,    &topics::kChildPlatformState.info,
      &topics::kActiveMission.info};
  *count = static_cast<int>(sizeof all / sizeof all[0]);
  return all;
}

std::string TopicName(const TopicInfo& topic, const std::string& ns, std::uint32_t child_id) {
  std::string name = topic.ros_name;
  if (child_id != 0 && name.rfind("child/", 0) == 0)
    name = "child_" + std::to_string(child_id) + name.substr(5);
  return NamespacedName(name, ns);
}

std::string NamespacedName(const std::string& name, const std::string& ns) {
  if (ns.empty()) return name;
  std::string prefix = ns;
  while (!prefix.empty() && prefix.front() == '/') prefix.erase(prefix.begin());
  while (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
  return prefix.empty() ? name : prefix + "/" + name;
}

}  // namespace mdock::transport
