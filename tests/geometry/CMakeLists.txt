mdock_add_test(camera_test SOURCES camera_test.cpp LIBS mdock::core)
mdock_add_test(benchmark_projection_test SOURCES benchmark_projection_test.cpp LIBS mdock::core)
mdock_add_test(docking_conditions_test SOURCES docking_conditions_test.cpp LIBS mdock::core)
mdock_add_test(precision_test SOURCES precision_test.cpp LIBS mdock::core)
