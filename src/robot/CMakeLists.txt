# mdock::robot - what runs on each robot's own computer: the child (detector, features,
# task machine, watchdogs) and the mother (task machine, freshness), one Step each.
# Plain C++17 on mdock::core: no OpenCV, Boost, Eigen or simulator.
add_library(mdock_robot
  messages.cpp
  team_geometry.cpp
  robot_config.cpp
  child_perception.cpp
  child_robot.cpp
  child_replay.cpp
  mother_robot.cpp
  station_robot.cpp
)
add_library(mdock::robot ALIAS mdock_robot)
set_target_properties(mdock_robot PROPERTIES EXPORT_NAME robot)
target_link_libraries(mdock_robot PUBLIC mdock::core)
# A board's firmware streams its frames (vision::StreamingDetector) and gives the child
# robot detections: it builds the robot without the whole-frame detector.
option(MDOCK_FULL_FRAME_DETECTOR "The child robot may detect in whole frames (off: detections only)" ON)
target_compile_definitions(mdock_robot PRIVATE MDOCK_FULL_FRAME_DETECTOR=$<BOOL:${MDOCK_FULL_FRAME_DETECTOR}>)
target_compile_options(mdock_robot PRIVATE ${MDOCK_WARNINGS})
install(TARGETS mdock_robot EXPORT mdockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
