alphred_test(core_test SOURCES so3_test.cc yaml_reader_test.cc DEPS alphred::core)
