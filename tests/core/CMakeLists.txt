alphred_test(core_test SOURCES yaml_reader_test.cc DEPS alphred::core)
