alphred_test(perception_test SOURCES elevation_map_test.cc foothold_adjuster_test.cc terrain_mapping_test.cc
             DEPS alphred::perception alphred::sim alphred::testing)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(perception_alloc_test SOURCES perception_alloc_test.cc DEPS alphred::perception alphred::sim)
# Closed loop on the runtime: the map fed from the HAL while the MPC trots.
alphred_test(perception_closed_loop_test SOURCES closed_loop_mapping_test.cc DEPS alphred::perception alphred::runtime)
