alphred_test(behavior_test SOURCES support_polygon_test.cc DEPS alphred::behavior)
