alphred_test(behavior_test SOURCES support_polygon_test.cc DEPS alphred::behavior)
alphred_test(caster_mode_test SOURCES caster_mode_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval alphred::runtime)
