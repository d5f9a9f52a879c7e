mdock_add_test(image_view_test SOURCES image_view_test.cpp LIBS mdock::core)
mdock_add_test(colour_rule_test SOURCES colour_rule_test.cpp LIBS mdock::core)
mdock_add_test(detector_params_test SOURCES detector_params_test.cpp LIBS mdock::core)
mdock_add_test(detector_test SOURCES detector_test.cpp LIBS mdock::core)
