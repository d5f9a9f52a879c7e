# mdock::transport - the robots' messages over Eclipse Cyclone DDS, on ROS 2's wire
# conventions (idl/ holds the IDL; idlc generates C). Its own library: neither the core
# nor the simulator depends on it.
idlc_generate(TARGET mdock_idl BASE_DIR ${PROJECT_SOURCE_DIR}/idl DEFAULT_EXTENSIBILITY final
  INCLUDES ${PROJECT_SOURCE_DIR}/idl
  FILES
    ${PROJECT_SOURCE_DIR}/idl/builtin_interfaces/msg/Time.idl
    ${PROJECT_SOURCE_DIR}/idl/std_msgs/msg/Header.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/Vector3.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/Twist.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/Point.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/Quaternion.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/Pose.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/PoseWithCovariance.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/TwistWithCovariance.idl
    ${PROJECT_SOURCE_DIR}/idl/nav_msgs/msg/Odometry.idl
    ${PROJECT_SOURCE_DIR}/idl/sensor_msgs/msg/Image.idl
    ${PROJECT_SOURCE_DIR}/idl/sensor_msgs/msg/LaserScan.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/ImageFeatures.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/TaskState.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/PlatformCommand.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/PlatformState.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/MotherStatus.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/StationMission.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/StationState.idl
    ${PROJECT_SOURCE_DIR}/idl/unique_identifier_msgs/msg/UUID.idl
    ${PROJECT_SOURCE_DIR}/idl/action_msgs/msg/GoalInfo.idl
    ${PROJECT_SOURCE_DIR}/idl/action_msgs/msg/GoalStatus.idl
    ${PROJECT_SOURCE_DIR}/idl/action_msgs/msg/GoalStatusArray.idl
    ${PROJECT_SOURCE_DIR}/idl/action_msgs/srv/CancelGoal.idl
    ${PROJECT_SOURCE_DIR}/idl/geometry_msgs/msg/Pose2D.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/ChildProgress.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/msg/ChildResult.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/action/Retrieve.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/action/Deploy.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/action/Dock.idl
    ${PROJECT_SOURCE_DIR}/idl/mdock_msgs/action/Undock.idl)
add_library(mdock_transport dds.cpp codec.cpp topics.cpp node_runtime.cpp child_node.cpp mother_node.cpp node_reports.cpp robot_process.cpp team_codec.cpp
  goal_state.cpp mission_report.cpp mission_goal.cpp action_types.cpp request.cpp)
add_library(mdock::transport ALIAS mdock_transport)
target_include_directories(mdock_transport PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(mdock_transport PUBLIC mdock::core mdock::robot mdock::config mdock::camera mdock_idl
  CycloneDDS::ddsc nlohmann_json::nlohmann_json)
target_compile_options(mdock_transport PRIVATE ${MDOCK_WARNINGS})
