# mdock's messages as a ROS 2 package: copy this directory into a colcon workspace and
# `colcon build --packages-select mdock_msgs`; then `ros2 topic echo /child/features` works.
cmake_minimum_required(VERSION 3.8)
project(mdock_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(action_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/ImageFeatures.msg"
  "msg/TaskState.msg"
  "msg/PlatformCommand.msg"
  "msg/PlatformState.msg"
  "msg/MotherStatus.msg"
  "msg/StationMission.msg"
  "msg/StationState.msg"
  "msg/ChildProgress.msg"
  "msg/ChildResult.msg"
  "action/Retrieve.action"
  "action/Deploy.action"
  "action/Dock.action"
  "action/Undock.action"
  DEPENDENCIES std_msgs geometry_msgs action_msgs)
ament_package()
