# The robots as units: the tests render real frames with the simulator's camera, then step
# the robots as a process or a board would.
mdock_add_test(robot_config_test SOURCES robot_config_test.cpp LIBS mdock::robot mdock::sim)
mdock_add_test(child_robot_test SOURCES child_robot_test.cpp LIBS mdock::robot mdock::sim)
mdock_add_test(mother_robot_test SOURCES mother_robot_test.cpp LIBS mdock::robot mdock::sim)
mdock_add_test(child_perception_test SOURCES child_perception_test.cpp LIBS mdock::robot mdock::sim)
mdock_add_test(child_replay_test SOURCES child_replay_test.cpp LIBS mdock::robot mdock::sim)
