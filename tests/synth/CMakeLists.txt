mdock_add_test(benchmark_scene_test SOURCES benchmark_scene_test.cpp
  LIBS mdock::synth mdock::core)

# The accuracy test renders a corpus of 420 frames (several seconds) that all its cases
# share: one process runs them all, rather than one per case as gtest_discover_tests would.
add_executable(detector_accuracy_test detector_accuracy_test.cpp)
target_link_libraries(detector_accuracy_test PRIVATE mdock::synth mdock::core GTest::gtest
  GTest::gtest_main)
add_test(NAME detector_accuracy_test COMMAND detector_accuracy_test)
set_tests_properties(detector_accuracy_test PROPERTIES TIMEOUT 600)

# The real-world scene generator (data/real_world/: paints, and photos from Debian packages
# that tools/install-deps.sh installs).
mdock_add_test(real_world_test SOURCES real_world_test.cpp LIBS mdock::synth mdock::core)

# The detector on a small real-world corpus: the accuracy tables add up, and what holds
# today holds (no false positive, reference = fast, the pure colours found). One process,
# like detector_accuracy_test.
add_executable(real_world_accuracy_test real_world_accuracy_test.cpp)
target_link_libraries(real_world_accuracy_test PRIVATE mdock::synth mdock::core GTest::gtest
  GTest::gtest_main)
target_compile_definitions(real_world_accuracy_test PRIVATE MDOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME real_world_accuracy_test COMMAND real_world_accuracy_test)
set_tests_properties(real_world_accuracy_test PROPERTIES TIMEOUT 600)
