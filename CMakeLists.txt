cmake_minimum_required(VERSION 3.22)
project(mdock VERSION 0.1.0 LANGUAGES C CXX)  # C: idlc's generated DDS types

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (make tidy) and editors
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MDOCK_BUILD_TOOLS "Build the OpenCV-based libraries (simulator, experiments) and the mdock tool" ON)
option(MDOCK_BUILD_ROBOT "Build the robots' own programs mdock-child and mdock-mother (no OpenCV, Boost, Eigen)" ON)
option(MDOCK_BUILD_CONFIG "Build the configuration (mdock::config, yaml-cpp) without the tools or the robots' programs (a board's build)" OFF)
option(MDOCK_BUILD_TESTS "Build the tests" ON)
option(MDOCK_BUILD_BENCH "Build the benchmarks" ON)
option(MDOCK_BUILD_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# No fused multiply-add contraction: aarch64 (and any core with FMA) then rounds every
# product as x86-64 does, so that a detection and a control step are bit for bit the same
# on the board as on the host (GCC contracts by default where the target has FMA).
add_compile_options(-ffp-contract=off)

set(MDOCK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# A bare-metal target (cmake/toolchains/arm-none-eabi-cortex-m7.cmake): the core and the
# child's firmware, nothing that needs an operating system.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(CMAKE_POSITION_INDEPENDENT_CODE OFF)  # one image at a fixed address: no GOT
  set(MDOCK_FULL_FRAME_DETECTOR OFF CACHE BOOL "" FORCE)  # the firmware streams its frames
  # Flash is the budget: optimise for size, and for speed only the per-pixel code
  # (src/CMakeLists.txt).
  string(REPLACE "-O3" "-Os" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  add_subdirectory(src)
  add_subdirectory(src/robot)
  add_subdirectory(firmware/m7)
  return()
endif()

# What a robot's computer links: the core (plain C++17, no dependencies, nothing
# allocated per frame), the robots, their camera input, their configuration (yaml-cpp) and
# their transport (Cyclone DDS).
add_subdirectory(src)
add_subdirectory(apps/detect)
add_subdirectory(src/robot)
add_subdirectory(src/camera)
if(MDOCK_BUILD_TOOLS OR MDOCK_BUILD_ROBOT OR MDOCK_BUILD_CONFIG)
  if(MDOCK_YAML_CPP_LIBRARY)
    # A toolchain that names the target's yaml-cpp library and headers
    # (cmake/toolchains/aarch64-linux-gnu.cmake): an include directory of those headers alone,
    # so that no other host header comes with them.
    foreach(path IN ITEMS ${MDOCK_YAML_CPP_LIBRARY} ${MDOCK_YAML_CPP_HEADERS}/yaml.h)
      if(NOT EXISTS ${path})
        message(FATAL_ERROR "yaml-cpp for ${CMAKE_SYSTEM_PROCESSOR}: no ${path} (tools/install-deps.sh installs it)")
      endif()
    endforeach()
    set(yaml_include ${CMAKE_BINARY_DIR}/yaml-cpp-include)
    file(MAKE_DIRECTORY ${yaml_include})
    file(CREATE_LINK ${MDOCK_YAML_CPP_HEADERS} ${yaml_include}/yaml-cpp SYMBOLIC)
    add_library(yaml-cpp SHARED IMPORTED)
    set_target_properties(yaml-cpp PROPERTIES IMPORTED_LOCATION ${MDOCK_YAML_CPP_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${yaml_include})
  else()
    find_package(yaml-cpp REQUIRED)
  endif()
  add_subdirectory(src/config)
endif()
if(MDOCK_BUILD_TOOLS OR MDOCK_BUILD_ROBOT)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  # The DDS transport (issue 5): tools/install-deps.sh installs Cyclone DDS.
  find_package(CycloneDDS QUIET)
  if(CycloneDDS_FOUND)
    add_subdirectory(src/transport)
  else()
    message(WARNING "Cyclone DDS not found (cyclonedds-dev, cyclonedds-tools): the DDS transport is not built")
  endif()
endif()

# What the simulator, the experiments and the full tool add (OpenCV, Boost.Geometry, Eigen).
if(MDOCK_BUILD_TOOLS)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
  add_subdirectory(src/synth)
  add_subdirectory(src/io)
  add_subdirectory(src/sim)
  add_subdirectory(src/experiments)
  if(TARGET mdock_transport)
    add_subdirectory(src/world_node)
  endif()
  add_subdirectory(apps/mdock)
endif()
if(MDOCK_BUILD_ROBOT AND TARGET mdock_transport)
  add_subdirectory(apps/robot)
endif()

if(MDOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets, and in every test build their corpora replayed as tests.
if(MDOCK_BUILD_FUZZ OR (MDOCK_BUILD_TESTS AND NOT CMAKE_CROSSCOMPILING))
  add_subdirectory(tests/fuzz)
endif()

if(MDOCK_BUILD_BENCH AND MDOCK_BUILD_TOOLS)
  add_subdirectory(bench)
endif()

# Installed package: find_package(mdock) gives mdock::core (and mdock::config).
install(DIRECTORY include/mdock DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mdockTargets NAMESPACE mdock:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdock)
configure_package_config_file(cmake/mdockConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mdockConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdock)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mdockConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mdockConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mdockConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdock)
