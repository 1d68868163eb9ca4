alphred_test(scenario_loader_test SOURCES scenario_loader_test.cc DEPS alphred::runtime)
alphred_test(scenario_limits_test SOURCES scenario_limits_test.cc DEPS alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(control_cycle_alloc_test SOURCES control_cycle_alloc_test.cc DEPS alphred::runtime alphred_biped_driver)
alphred_test(plan_record_io_test SOURCES plan_record_io_test.cc DEPS alphred::runtime)
alphred_test(stack_fake_hal_test SOURCES stack_fake_hal_test.cc DEPS alphred::runtime)
alphred_test(controller_rate_test SOURCES controller_rate_test.cc DEPS alphred::runtime)
