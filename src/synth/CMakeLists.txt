# mdock::synth - synthetic frames of the benchmark with exact ground truth (OpenCV), for
# tests, benchmarks and examples. Not part of the core.
add_library(mdock_synth
  benchmark_scene.cpp
  corpus.cpp
  frame_formats.cpp
  plate_warp.cpp
  real_world.cpp
  accuracy_report.cpp
)
add_library(mdock::synth ALIAS mdock_synth)
target_include_directories(mdock_synth PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(mdock_synth PUBLIC mdock::core opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs)
target_include_directories(mdock_synth SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(mdock_synth PRIVATE ${MDOCK_WARNINGS})
