# The acceptance scenarios of the locomotion issues that fit in CI's time, run in-process.
alphred_test(scenario_acceptance_test SOURCES scenario_acceptance_test.cc DEPS alphred::runtime)
