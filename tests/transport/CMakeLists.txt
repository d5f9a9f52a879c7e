mdock_add_test(dds_loopback_test SOURCES dds_loopback_test.cpp LIBS mdock::transport)
mdock_add_test(codec_test SOURCES codec_test.cpp LIBS mdock::transport)
mdock_add_test(team_codec_test SOURCES team_codec_test.cpp LIBS mdock::transport)
mdock_add_test(goal_state_test SOURCES goal_state_test.cpp LIBS mdock::transport)
mdock_add_test(mission_goal_test SOURCES mission_goal_test.cpp LIBS mdock::transport)
mdock_add_test(action_server_test SOURCES action_server_test.cpp LIBS mdock::transport)
# A ROS 2 action client on the raw Cyclone C API, from the public wire layout only
# (tests/apps/dds_actions_test runs it against the mother).
add_subdirectory(action_wire)

# Issue 5: the wire format cross-checked against a second, independent DDS implementation
# (eProsima Fast DDS with types from fastddsgen). Without it the test is reported as skipped,
# never silently absent.
find_package(fastrtps QUIET)
find_program(FASTDDSGEN fastddsgen)
if(fastrtps_FOUND AND FASTDDSGEN)
  add_subdirectory(fastdds)
  mdock_add_test(fastdds_crosscheck_test SOURCES fastdds_crosscheck_test.cpp LIBS mdock::transport)
  target_compile_definitions(fastdds_crosscheck_test PRIVATE
    MDOCK_FASTDDS_PEER="$<TARGET_FILE:fastdds_peer>")
  add_dependencies(fastdds_crosscheck_test fastdds_peer)
else()
  set(missing)
  if(NOT fastrtps_FOUND)
    list(APPEND missing "Fast DDS (libfastrtps-dev: CMake package fastrtps)")
  endif()
  if(NOT FASTDDSGEN)
    list(APPEND missing "fastddsgen (package fastddsgen)")
  endif()
  list(JOIN missing " and " missing)
  message(WARNING "The Fast DDS wire cross-check is skipped: ${missing} not found (tools/install-deps.sh)")
  add_test(NAME FastDdsCrossCheck.Skipped
    COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: the Fast DDS wire cross-check needs ${missing}, not found at configure time; see tools/install-deps.sh")
  set_tests_properties(FastDdsCrossCheck.Skipped PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()

# The ROS 2 package's message definitions match the IDL on the wire.
add_test(NAME transport.ros2_msgs_match_idl
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros2_msgs_match_idl_test.py ${PROJECT_SOURCE_DIR})
