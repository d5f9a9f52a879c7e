add_executable(mdock main.cpp features_command.cpp precision_command.cpp synth_command.cpp accuracy_command.cpp
  calibrate_command.cpp calibrate_colours_command.cpp simulate_command.cpp team_command.cpp experiment_command.cpp run_options.cpp team_options.cpp config_command.cpp)
target_include_directories(mdock PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(mdock PRIVATE mdock::core mdock::config mdock::io mdock::synth mdock::sim mdock::experiments
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# The three DDS processes, where Cyclone DDS was found.
if(TARGET mdock_transport)
  target_sources(mdock PRIVATE world_command.cpp child_command.cpp mother_command.cpp topics_command.cpp request_command.cpp)
  target_link_libraries(mdock PRIVATE mdock::transport mdock::world_node)
  target_compile_definitions(mdock PRIVATE MDOCK_HAVE_DDS=1)
endif()
target_compile_options(mdock PRIVATE ${MDOCK_WARNINGS})
target_compile_definitions(mdock PRIVATE MDOCK_VERSION="${PROJECT_VERSION}"
  MDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MDOCK_INSTALLED_DATA="${CMAKE_INSTALL_DATADIR}/mdock")
install(TARGETS mdock RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The real-world corpus's paint table and photo list (mdock accuracy --real-world); the
# photos themselves stay in their Debian packages.
install(FILES ${PROJECT_SOURCE_DIR}/data/real_world/paints.csv
  ${PROJECT_SOURCE_DIR}/data/real_world/backgrounds.csv
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mdock/real_world)
