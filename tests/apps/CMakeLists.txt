# End-to-end tests of the mdock tool: they run the real binary on real files.
foreach(name features_command_test precision_command_test simulate_command_test experiment_command_test
    pinned_outputs_test config_command_test team_command_test main_test synth_command_test
    accuracy_command_test calibrate_colours_command_test)
  mdock_add_test(${name} SOURCES ${name}.cpp cli_runner.hpp LIBS opencv_core opencv_imgcodecs
    opencv_imgproc opencv_videoio nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE MDOCK_EXE="$<TARGET_FILE:mdock>")
  add_dependencies(${name} mdock)
endforeach()

# The three DDS processes; alone (RUN_SERIAL), since they run in real time.
if(TARGET mdock_transport)
  mdock_add_test(dds_processes_test SERIAL SOURCES dds_processes_test.cpp process_runner.hpp cli_runner.hpp
    LIBS mdock::transport mdock::sim nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_videoio)
  target_compile_definitions(dds_processes_test PRIVATE MDOCK_EXE="$<TARGET_FILE:mdock>")
  add_dependencies(dds_processes_test mdock)
endif()
# The team as processes over DDS; alone too (real time).
if(TARGET mdock_transport)
  mdock_add_test(dds_team_test SERIAL SOURCES dds_team_test.cpp process_runner.hpp cli_runner.hpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(dds_team_test PRIVATE MDOCK_EXE="$<TARGET_FILE:mdock>")
  add_dependencies(dds_team_test mdock)
endif()
# The mother's actions, by `mdock request` and by a raw Cyclone client (real time, alone).
if(TARGET mdock_transport AND TARGET raw_action_client)
  mdock_add_test(dds_actions_test SERIAL SOURCES dds_actions_test.cpp process_runner.hpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(dds_actions_test PRIVATE MDOCK_EXE="$<TARGET_FILE:mdock>"
    MDOCK_RAW_ACTION_CLIENT="$<TARGET_FILE:raw_action_client>")
  add_dependencies(dds_actions_test mdock raw_action_client)
endif()
# The robot-only build and its child against `mdock features` on the same raw frames.
if(TARGET mdock_transport)
  mdock_add_test(robot_preset_test SERIAL SOURCES robot_preset_test.cpp process_runner.hpp cli_runner.hpp
    LIBS mdock::transport mdock::sim mdock::synth nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
  target_compile_definitions(robot_preset_test PRIVATE MDOCK_EXE="$<TARGET_FILE:mdock>")
  add_dependencies(robot_preset_test mdock)
endif()
if(TARGET mdock_transport)
  add_test(NAME apps.netns_lossy_link_docking
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns_loss_test.sh $<TARGET_FILE:mdock> ${PROJECT_SOURCE_DIR})
  set_tests_properties(apps.netns_lossy_link_docking PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endif()
# An installed mdock finds its plot scripts beside it.
add_test(NAME apps.installed_mdock_plots_with_its_own_scripts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_plots_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(apps.installed_mdock_plots_with_its_own_scripts PROPERTIES TIMEOUT 300)

