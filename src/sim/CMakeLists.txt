# mdock::sim - the simulated world: robots, station, collision, the rendered child camera,
# noise profiles, the features link, and the closed-loop runner (OpenCV, Boost.Geometry).
# Not part of the core: nothing in core or control includes it.
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_library(mdock_sim
  world.cpp
  world_config.cpp
  noise_profile.cpp
  diff_drive.cpp
  collision.cpp
  proximity.cpp
  team_run.cpp
  team_world.cpp
  team_outputs.cpp
  team_video.cpp
  docking_run.cpp
  docking_world.cpp
  run_recorder.cpp
  plot_script.cpp
  run_video.cpp
  calibration_run.cpp
  run_outputs.cpp
  topdown_view.cpp
  video_recorder.cpp
  camera_pose.cpp
  camera_renderer.cpp
  coverage_raster.cpp
)
add_library(mdock::sim ALIAS mdock_sim)
target_include_directories(mdock_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(mdock_sim PUBLIC mdock::core mdock::robot mdock::config opencv_core opencv_imgproc
  opencv_videoio nlohmann_json::nlohmann_json)
target_include_directories(mdock_sim SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})
target_link_libraries(mdock_sim PUBLIC Eigen3::Eigen)
target_compile_options(mdock_sim PRIVATE ${MDOCK_WARNINGS})
# The plot scripts are found beside the sources (MDOCK_PLOT_SCRIPT overrides them).
set_source_files_properties(plot_script.cpp PROPERTIES COMPILE_DEFINITIONS
  "MDOCK_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";MDOCK_INSTALLED_TOOLS=\"${CMAKE_INSTALL_DATADIR}/mdock/tools\"")
# The plot scripts go with the binary: an installed mdock finds them beside it.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot_run.py ${PROJECT_SOURCE_DIR}/tools/plot_team.py
  ${PROJECT_SOURCE_DIR}/tools/plot_experiment.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mdock/tools)
