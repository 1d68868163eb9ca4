alphred_test(scenario_loader_test SOURCES scenario_loader_test.cc DEPS alphred::runtime)
