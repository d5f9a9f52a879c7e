mdock_add_test(system_config_test SOURCES system_config_test.cpp LIBS mdock::config)
mdock_add_test(yaml_archive_test SOURCES yaml_archive_test.cpp LIBS mdock::config)
mdock_add_test(team_config_test SOURCES team_config_test.cpp LIBS mdock::config)
mdock_add_test(calibration_file_test SOURCES calibration_file_test.cpp LIBS mdock::config)
