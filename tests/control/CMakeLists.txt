# One line per unit: add yours with its own mdock_add_test line.
mdock_add_test(calibration_test SOURCES calibration_test.cpp LIBS mdock::core)
mdock_add_test(child_control_law_test SOURCES child_control_law_test.cpp LIBS mdock::core)
mdock_add_test(child_task_test SOURCES child_task_test.cpp LIBS mdock::core)
mdock_add_test(mother_control_law_test SOURCES mother_control_law_test.cpp LIBS mdock::core)
mdock_add_test(mother_task_test SOURCES mother_task_test.cpp LIBS mdock::core)
mdock_add_test(closed_loop_test SOURCES closed_loop_test.cpp LIBS mdock::core)
mdock_add_test(features_test SOURCES features_test.cpp LIBS mdock::core)
mdock_add_test(station_task_test SOURCES station_task_test.cpp LIBS mdock::core)
