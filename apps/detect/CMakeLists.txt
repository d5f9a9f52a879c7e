# mdock-detect: the detector alone on the core (no other dependency), for the host, a
# board and qemu alike (make embedded compares their outputs).
add_executable(mdock_detect mdock_detect.cpp)
set_target_properties(mdock_detect PROPERTIES OUTPUT_NAME mdock-detect)
target_link_libraries(mdock_detect PRIVATE mdock::robot mdock::core)
target_compile_options(mdock_detect PRIVATE ${MDOCK_WARNINGS})
install(TARGETS mdock_detect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
