mdock_add_test(dds_loopback_test SOURCES dds_loopback_test.cpp LIBS mdock::transport)
mdock_add_test(codec_test SOURCES codec_test.cpp LIBS mdock::transport)
