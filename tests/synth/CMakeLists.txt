mdock_add_test(benchmark_scene_test SOURCES benchmark_scene_test.cpp
  LIBS mdock::synth mdock::core)

# The accuracy test renders a corpus of 420 frames (several seconds) that all its cases
# share: one process runs them all, rather than one per case as gtest_discover_tests would.
add_executable(detector_accuracy_test detector_accuracy_test.cpp)
target_link_libraries(detector_accuracy_test PRIVATE mdock::synth mdock::core GTest::gtest
  GTest::gtest_main)
add_test(NAME detector_accuracy_test COMMAND detector_accuracy_test)
set_tests_properties(detector_accuracy_test PROPERTIES TIMEOUT 600)
