alphred_test(core_test SOURCES json_test.cc ramp_test.cc so3_test.cc yaml_reader_test.cc DEPS alphred::core)
