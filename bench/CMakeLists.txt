# mdock_bench: Google Benchmark binary (`make bench`); see bench/README.md.
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)

add_executable(mdock_bench
  bench_main.cpp
  bench_frames.cpp
  opencv_baseline.cpp
  summary.cpp
  render_bench.cpp
  docking_bench.cpp
  config_bench.cpp)
target_link_libraries(mdock_bench PRIVATE
  mdock::core mdock::synth mdock::sim benchmark::benchmark PkgConfig::APRILTAG
  opencv_core opencv_imgproc)
target_compile_options(mdock_bench PRIVATE ${MDOCK_WARNINGS})
target_compile_definitions(mdock_bench PRIVATE MDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The features' latency through DDS, where Cyclone DDS was found.
if(TARGET mdock_transport)
  target_sources(mdock_bench PRIVATE transport_bench.cpp)
  target_link_libraries(mdock_bench PRIVATE mdock::transport)
  target_compile_definitions(mdock_bench PRIVATE MDOCK_BENCH_DDS=1)
endif()
