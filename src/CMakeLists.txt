# mdock::core - vision and geometry; what runs on the child's own board.
add_library(mdock_core
  vision/image_view.cpp
  vision/frame_spec.cpp
  vision/colour_calibration.cpp
  vision/colour_rule.cpp
  vision/white_balance.cpp
  vision/detector.cpp
  vision/mask_classify.cpp
  vision/classify_portable.cpp
  geometry/camera.cpp
  geometry/benchmark_projection.cpp
  geometry/docking_conditions.cpp
  geometry/precision.cpp
  geometry/pose_from_features.cpp
  control/calibration.cpp
  control/features.cpp
  control/child_control_law.cpp
  control/child_task.cpp
  control/mother_control_law.cpp
  control/mother_task.cpp
  control/station_task.cpp
  util/fail.cpp
  vision/streaming_detector.cpp
)
add_library(mdock::core ALIAS mdock_core)
set_target_properties(mdock_core PROPERTIES EXPORT_NAME core OUTPUT_NAME mdock_core)
target_include_directories(mdock_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mdock_core PUBLIC cxx_std_17)
target_compile_options(mdock_core PRIVATE ${MDOCK_WARNINGS})

# SIMD kernels of the fast detector: each compiled for its own instruction set and
# chosen at run time (mask_classify.cpp), so one binary runs on any x86-64 CPU.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(mdock_core PRIVATE vision/classify_sse2.cpp vision/classify_avx2.cpp
    vision/classify_avx512.cpp)
  set_source_files_properties(vision/classify_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(vision/classify_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl")
  target_compile_definitions(mdock_core PRIVATE MDOCK_HAVE_X86_KERNELS=1)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  target_sources(mdock_core PRIVATE vision/classify_neon.cpp)  # Advanced SIMD is baseline
endif()

# A bare-metal build optimises for size (flash), but the streaming detector for speed.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set_source_files_properties(vision/streaming_detector.cpp PROPERTIES COMPILE_OPTIONS -O3)
endif()
# Fuzzing: the detector's per-pixel loops without libFuzzer's comparison tracing, which
# took two thirds of every run (pixel thresholds are no magic values for it to solve); the
# edges are still counted, and every other module keeps it.
if(MDOCK_BUILD_FUZZ)
  target_compile_options(mdock_core PRIVATE -fno-sanitize-coverage=trace-cmp)
endif()
# Its RGB565 class table is computed at compile time: 65536 pixels, beyond clang's default
# constexpr step limit (gcc has none so low).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_property(SOURCE vision/streaming_detector.cpp APPEND PROPERTY COMPILE_OPTIONS
    -fconstexpr-steps=100000000)
endif()

install(TARGETS mdock_core EXPORT mdockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
