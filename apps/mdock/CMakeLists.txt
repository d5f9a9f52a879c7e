add_executable(mdock main.cpp features_command.cpp precision_command.cpp synth_command.cpp)
target_link_libraries(mdock PRIVATE mdock::core mdock::config mdock::io mdock::synth CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_options(mdock PRIVATE ${MDOCK_WARNINGS})
install(TARGETS mdock RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
