mdock_add_test(quantile_test SOURCES quantile_test.cpp LIBS mdock::core)
mdock_add_test(printable_test SOURCES printable_test.cpp LIBS mdock::core)
