# mdock::config - the configuration structs' YAML side (libyaml, yaml-cpp): reading, validating and
# writing them from their one description (util/fields.hpp), the robots' configuration in
# SI units (robot::RobotConfig), the calibration file.
# The text is parsed by libyaml (yaml_document.cpp: several times faster than yaml-cpp's
# own scanner on large files) into yaml-cpp's nodes, which the rest reads. A cross toolchain
# names the target's libyaml (MDOCK_LIBYAML_LIBRARY); its header is the host's yaml.h.
if(MDOCK_LIBYAML_LIBRARY)
  if(NOT EXISTS ${MDOCK_LIBYAML_LIBRARY})
    message(FATAL_ERROR "libyaml for ${CMAKE_SYSTEM_PROCESSOR}: no ${MDOCK_LIBYAML_LIBRARY} (tools/install-deps.sh installs it)")
  endif()
  set(libyaml ${MDOCK_LIBYAML_LIBRARY})
else()
  find_library(MDOCK_LIBYAML NAMES yaml REQUIRED)  # libyaml-dev
  set(libyaml ${MDOCK_LIBYAML})
endif()
add_library(mdock_config yaml_archive.cpp yaml_document.cpp system_config.cpp team_config.cpp
  calibration_file.cpp)
add_library(mdock::config ALIAS mdock_config)
set_target_properties(mdock_config PROPERTIES EXPORT_NAME config)
target_link_libraries(mdock_config PUBLIC mdock::core mdock::robot yaml-cpp PRIVATE ${libyaml})
target_compile_options(mdock_config PRIVATE ${MDOCK_WARNINGS})
install(TARGETS mdock_config EXPORT mdockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
