mdock_add_test(system_config_test SOURCES system_config_test.cpp LIBS mdock::config)
