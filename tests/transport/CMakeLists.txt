mdock_add_test(dds_loopback_test SOURCES dds_loopback_test.cpp LIBS mdock::transport)
