# A cross build (cmake/toolchains/) has no GoogleTest for its target: it builds Debian's
# googletest sources (/usr/src/googletest) with the cross compiler.
if(MDOCK_GTEST_FROM_SOURCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(${MDOCK_GTEST_FROM_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  if(NOT TARGET GTest::gtest)  # googletest 1.11 on defines them itself
    add_library(GTest::gtest ALIAS gtest)
    add_library(GTest::gtest_main ALIAS gtest_main)
  endif()
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# mdock_add_test(NAME [SERIAL] SOURCES... [LIBS libs...]): one gtest binary per unit.
# SERIAL: its tests run alone (real-time processes that a loaded CPU would slow).
function(mdock_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MDOCK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(serial "")
  if(ARG_SERIAL)
    set(serial RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${serial})
endfunction()

add_subdirectory(vision)
add_subdirectory(geometry)
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME detect.bad_input_is_one_line_and_exit_2
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/detect/bad_input.sh $<TARGET_FILE:mdock_detect>)
endif()
add_subdirectory(control)
add_subdirectory(util)
if(TARGET mdock_config)
  add_subdirectory(config)
endif()
# The robot tests on the simulator's frames, or on the files a host build wrote of them
# (tests/robot/fixtures.hpp).
if(MDOCK_BUILD_TOOLS OR MDOCK_ROBOT_TEST_FIXTURES)
  add_subdirectory(robot)
endif()
if(MDOCK_BUILD_TOOLS)
  add_subdirectory(io)
  add_subdirectory(synth)
  add_subdirectory(sim)
  add_subdirectory(experiments)
  if(TARGET mdock_transport)
    add_subdirectory(transport)
  endif()
  add_subdirectory(apps)
endif()

if(MDOCK_BUILD_TOOLS)
  add_test(NAME package.find_package_consumer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.find_package_consumer PROPERTIES TIMEOUT 300)
endif()
