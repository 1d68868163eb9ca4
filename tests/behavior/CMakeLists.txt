alphred_test(behavior_test SOURCES support_polygon_test.cc pronk_mode_test.cc DEPS alphred::behavior)
# Issue 12 item 6: scenarios/pronk.yaml in simulation, its flights from the ground-truth forces.
alphred_test(pronk_scenario_test SOURCES pronk_scenario_test.cc DEPS alphred::runtime)
