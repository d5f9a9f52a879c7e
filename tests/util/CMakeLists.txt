mdock_add_test(quantile_test SOURCES quantile_test.cpp LIBS mdock::core)
