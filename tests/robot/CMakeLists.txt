# The robots as units: the tests step the robots as a process or a board would, on real
# frames of the simulator's camera, the default world's configuration and calibration and a
# docking the simulator recorded (fixtures.hpp). A build with the simulator computes them;
# one without it (the aarch64 cross build) reads them from MDOCK_ROBOT_TEST_FIXTURES, the
# directory the host's write_robot_fixtures wrote (tools/embedded.sh).
if(MDOCK_ROBOT_TEST_FIXTURES)
  add_library(mdock_robot_test_fixtures STATIC fixtures_from_files.cpp fixture_files.cpp)
  target_compile_definitions(mdock_robot_test_fixtures PRIVATE
    MDOCK_ROBOT_TEST_FIXTURES="${MDOCK_ROBOT_TEST_FIXTURES}")
  target_link_libraries(mdock_robot_test_fixtures PUBLIC mdock::robot)
else()
  add_library(mdock_robot_test_fixtures STATIC fixtures_from_sim.cpp fixture_files.cpp)
  target_link_libraries(mdock_robot_test_fixtures PUBLIC mdock::robot PRIVATE mdock::sim)
  add_executable(write_robot_fixtures write_robot_fixtures.cpp)
  target_link_libraries(write_robot_fixtures PRIVATE mdock_robot_test_fixtures)
  target_compile_options(write_robot_fixtures PRIVATE ${MDOCK_WARNINGS})
endif()
target_compile_options(mdock_robot_test_fixtures PRIVATE ${MDOCK_WARNINGS})

mdock_add_test(robot_config_test SOURCES robot_config_test.cpp LIBS mdock_robot_test_fixtures)
mdock_add_test(child_robot_test SOURCES child_robot_test.cpp LIBS mdock_robot_test_fixtures)
mdock_add_test(mother_robot_test SOURCES mother_robot_test.cpp LIBS mdock_robot_test_fixtures)
mdock_add_test(child_perception_test SOURCES child_perception_test.cpp
  LIBS mdock_robot_test_fixtures)
mdock_add_test(child_replay_test SOURCES child_replay_test.cpp LIBS mdock_robot_test_fixtures)
