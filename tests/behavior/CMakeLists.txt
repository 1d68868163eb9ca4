alphred_test(behavior_test SOURCES support_polygon_test.cc mode_machine_test.cc foot_reposition_test.cc bar_balance_test.cc DEPS alphred::behavior)
# Closed loop on MuJoCo: the quasi-static transitions against the simulator's own CoM and contacts.
alphred_test(quasi_static_transition_test SOURCES quasi_static_transition_test.cc DEPS alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(mode_no_alloc_test SOURCES mode_no_alloc_test.cc DEPS alphred::runtime)
# Self-collision in the model (robots/generate.py), against MuJoCo's collision detection.
alphred_test(self_collision_test SOURCES self_collision_test.cc DEPS alphred::runtime)
# The biped mode on MuJoCo (driven directly, tests/behavior/biped_driver.h).
add_library(alphred_biped_driver STATIC biped_driver.cc)
target_link_libraries(alphred_biped_driver PUBLIC alphred::behavior alphred::sim alphred::estimate)
target_include_directories(alphred_biped_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
alphred_warnings(alphred_biped_driver)
alphred_test(biped_mode_test SOURCES biped_mode_test.cc DEPS alphred_biped_driver)
# Hold rates over seeds, push directions and sizes, frictions (docs/modes.md):
#   build/tests/behavior/biped_robustness [--quick]
add_executable(biped_robustness biped_robustness.cc)
target_link_libraries(biped_robustness PRIVATE alphred_biped_driver)
target_compile_definitions(biped_robustness PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(biped_robustness)
