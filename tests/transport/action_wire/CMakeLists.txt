# raw_action_client: a ROS 2 action client for /mother/retrieve on the raw Cyclone DDS C API,
# written from the public ROS 2 / rmw_cyclonedds_cpp wire layout with its own IDL (idl/) and
# no mdock code, headers or IDL, so that it checks the mother's action wire independently.
# Needs CycloneDDS (CycloneDDS::ddsc, idlc_generate), found by the parent project.
# No test is added here: the ctest entry that starts the mother and children lives elsewhere.

# Final extensibility: rosidl's types are final. NO_TYPE_INFO: rmw_cyclonedds_cpp (Humble, on
# Cyclone 0.10) registers its types without XTypes type information, so DDS matches on the
# type name alone; we do the same, and the bytes on the wire are what is checked.
idlc_generate(TARGET raw_action_idl
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/raw_action.idl
  DEFAULT_EXTENSIBILITY final
  NO_TYPE_INFO)

add_executable(raw_action_client raw_action_client.c)
target_link_libraries(raw_action_client PRIVATE raw_action_idl CycloneDDS::ddsc)
set_target_properties(raw_action_client PROPERTIES
  C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# Warnings for our own source only (not for idlc's generated C).
set_source_files_properties(raw_action_client.c PROPERTIES
  COMPILE_OPTIONS "-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion;-Wno-sign-conversion")
