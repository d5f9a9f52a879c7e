# The robots' own programs, built from mdock::robot, mdock::config, mdock::transport (and
# its camera input) alone: no OpenCV, Boost, Eigen or simulator (`cmake --preset robot`).
foreach(robot child mother)
  add_executable(mdock-${robot} mdock_${robot}.cpp)
  target_include_directories(mdock-${robot} PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
  target_link_libraries(mdock-${robot} PRIVATE mdock::transport CLI11::CLI11)
  target_compile_options(mdock-${robot} PRIVATE ${MDOCK_WARNINGS})
  install(TARGETS mdock-${robot} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
