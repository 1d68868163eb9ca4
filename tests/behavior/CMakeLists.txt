alphred_test(behavior_test SOURCES support_polygon_test.cc DEPS alphred::behavior)
alphred_test(tripod_test SOURCES tripod_press_test.cc DEPS alphred::behavior alphred::sim alphred::estimate)
