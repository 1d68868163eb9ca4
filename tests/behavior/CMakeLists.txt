alphred_test(behavior_test SOURCES support_polygon_test.cc DEPS alphred::behavior)
alphred_test(caster_mode_test SOURCES caster_mode_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(caster_mode_alloc_test SOURCES caster_mode_alloc_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval alphred::runtime)
