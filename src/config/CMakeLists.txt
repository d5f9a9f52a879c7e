# mdock::config - YAML loading of the configuration structs (yaml-cpp).
add_library(mdock_config system_config.cpp calibration_file.cpp)
add_library(mdock::config ALIAS mdock_config)
set_target_properties(mdock_config PROPERTIES EXPORT_NAME config)
target_link_libraries(mdock_config PUBLIC mdock::core PRIVATE yaml-cpp)
target_include_directories(mdock_config PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(mdock_config PRIVATE ${MDOCK_WARNINGS})
install(TARGETS mdock_config EXPORT mdockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
