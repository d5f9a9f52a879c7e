# mdock::config - the configuration structs' YAML side (yaml-cpp): reading, validating and
# writing them from their one description (util/fields.hpp), the robots' configuration in
# SI units (robot::RobotConfig), the calibration file.
add_library(mdock_config yaml_archive.cpp system_config.cpp team_config.cpp calibration_file.cpp)
add_library(mdock::config ALIAS mdock_config)
set_target_properties(mdock_config PROPERTIES EXPORT_NAME config)
target_link_libraries(mdock_config PUBLIC mdock::core mdock::robot yaml-cpp)
target_compile_options(mdock_config PRIVATE ${MDOCK_WARNINGS})
install(TARGETS mdock_config EXPORT mdockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
