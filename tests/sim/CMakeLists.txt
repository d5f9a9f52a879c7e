# One line per unit: add yours with its own mdock_add_test line.
mdock_add_test(topdown_view_test SOURCES topdown_view_test.cpp LIBS mdock::sim)
mdock_add_test(video_recorder_test SOURCES video_recorder_test.cpp LIBS mdock::sim)
mdock_add_test(run_video_test SOURCES run_video_test.cpp LIBS mdock::sim)
mdock_add_test(run_outputs_test SOURCES run_outputs_test.cpp LIBS mdock::sim)
add_test(NAME sim.plot_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_run_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME sim.plot_team
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_team_test.sh ${PROJECT_SOURCE_DIR})
mdock_add_test(camera_pose_test SOURCES camera_pose_test.cpp LIBS mdock::sim mdock::core)
mdock_add_test(camera_renderer_test SOURCES camera_renderer_test.cpp LIBS mdock::sim mdock::core)
# The rasterizer test reads the private src/sim/coverage_raster.hpp; MDOCK_RENDER_DUMP writes PNGs.
target_include_directories(camera_renderer_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(camera_renderer_test PRIVATE opencv_imgcodecs)
mdock_add_test(world_config_test SOURCES world_config_test.cpp LIBS mdock::sim)
mdock_add_test(diff_drive_test SOURCES diff_drive_test.cpp LIBS mdock::sim)
mdock_add_test(collision_test SOURCES collision_test.cpp LIBS mdock::sim)
mdock_add_test(lossy_link_test SOURCES lossy_link_test.cpp LIBS mdock::sim)
mdock_add_test(docking_run_test SOURCES docking_run_test.cpp LIBS mdock::sim)
mdock_add_test(proximity_test SOURCES proximity_test.cpp LIBS mdock::sim)
mdock_add_test(team_run_test SOURCES team_run_test.cpp LIBS mdock::sim mdock::core)
