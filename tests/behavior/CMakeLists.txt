alphred_test(behavior_test SOURCES support_polygon_test.cc DEPS alphred::behavior)
alphred_test(tripod_test SOURCES tripod_press_test.cc tripod_parts_test.cc DEPS alphred::behavior alphred::sim alphred::estimate mujoco::mujoco)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(tripod_alloc_test SOURCES tripod_alloc_test.cc DEPS alphred::behavior alphred::sim alphred::estimate)
