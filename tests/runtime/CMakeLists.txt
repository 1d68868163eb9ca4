alphred_test(scenario_loader_test SOURCES scenario_loader_test.cc DEPS alphred::runtime)
alphred_test(scenario_limits_test SOURCES scenario_limits_test.cc DEPS alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
# With the teleop server's process (app/serve_teleop_process.cc, a source of the alphred binary).
alphred_test(control_cycle_alloc_test SOURCES control_cycle_alloc_test.cc ${PROJECT_SOURCE_DIR}/src/app/serve_teleop_process.cc
             DEPS alphred::runtime alphred::teleop alphred_biped_driver)
alphred_test(plan_record_io_test SOURCES plan_record_io_test.cc DEPS alphred::runtime)
alphred_test(stack_fake_hal_test SOURCES stack_fake_hal_test.cc DEPS alphred::runtime)
# Issue 15: generated scenario files through `alphred run` (seed and case count in its output).
alphred_test(scenario_fuzz_test SOURCES scenario_fuzz_test.cc DEPS alphred::runtime nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_fuzz_test PRIVATE ALPHRED_BINARY="$<TARGET_FILE:alphred>")
add_dependencies(scenario_fuzz_test alphred)
alphred_test(controller_rate_test SOURCES controller_rate_test.cc DEPS alphred::runtime)
alphred_test(scenario_tasks_test SOURCES scenario_tasks_test.cc DEPS alphred::runtime)
# Issue 14: lockstep over processes (the MPC in its own process) gives the single-process run.
add_test(NAME process_lockstep
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process_lockstep_test.py $<TARGET_FILE:alphred>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/process_lockstep)
set_tests_properties(process_lockstep PROPERTIES TIMEOUT 1200)
alphred_test(safety_layer_test SOURCES safety_layer_test.cc DEPS alphred::runtime)
alphred_test(step_watchdog_test SOURCES step_watchdog_test.cc DEPS alphred::runtime)
# Issue 15 item 4: a streamed log reads back and writes log.csv as a resident one; an hour-long
# log stays under 1 GB.
alphred_test(log_buffer_test SOURCES log_buffer_test.cc DEPS alphred::runtime)
# Issue 14 item 5: faults in lockstep, heartbeats, damping and the safe sit (figures printed).
alphred_test(fault_injection_test SOURCES fault_injection_test.cc DEPS alphred::runtime)
# The same on the loops as processes: real SIGKILL / SIGSTOP, heartbeats in shared memory.
alphred_test(fault_process_test SOURCES fault_process_test.cc DEPS alphred::runtime)
# A child that dies after its first topic: the attach fails at once, no segment left. Its own
# binary: it interposes its own shm_open.
alphred_test(process_attach_test SOURCES process_attach_test.cc DEPS alphred::runtime)
# Which scenarios run their controller in its own process (every one).
alphred_test(process_controller_scenarios_test SOURCES process_controller_scenarios_test.cc DEPS alphred::runtime)
add_test(NAME fault_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_cli_test.py $<TARGET_FILE:alphred>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fault_cli)
set_tests_properties(fault_cli PROPERTIES TIMEOUT 600)
# serve --free-running: the loops as processes at their own rates on their own clocks (runs, stays safe).
add_test(NAME process_free_running
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/process_free_running_test.py $<TARGET_FILE:alphred>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/process_free_running)
set_tests_properties(process_free_running PROPERTIES TIMEOUT 600)
