alphred_test(behavior_test SOURCES support_polygon_test.cc mode_machine_test.cc foot_reposition_test.cc reposition_sequence_test.cc pronk_mode_test.cc bar_balance_test.cc hip_yaw_clearance_test.cc DEPS alphred::behavior)
# Closed loop on MuJoCo: the quasi-static transitions against the simulator's own CoM and contacts.
alphred_test(quasi_static_transition_test SOURCES quasi_static_transition_test.cc DEPS alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(mode_no_alloc_test SOURCES mode_no_alloc_test.cc DEPS alphred::runtime)
# Self-collision in the model (robots/generate.py), against MuJoCo's collision detection.
alphred_test(self_collision_test SOURCES self_collision_test.cc DEPS alphred::runtime)
# Issue 12 item 6: scenarios/pronk.yaml in simulation, its flights from the ground-truth forces.
alphred_test(pronk_scenario_test SOURCES pronk_scenario_test.cc DEPS alphred::runtime)
alphred_test(tripod_test SOURCES tripod_press_test.cc tripod_parts_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval mujoco::mujoco)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(tripod_alloc_test SOURCES tripod_alloc_test.cc DEPS alphred::runtime)
# A tool, not a test (hold rates over walls, forces, frictions and seeds; docs/modes.md "Tripod").
add_executable(tripod_robustness tripod_robustness.cc)
target_link_libraries(tripod_robustness PRIVATE alphred::behavior alphred::sim alphred::estimate alphred::eval)
target_compile_definitions(tripod_robustness PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(tripod_robustness)
alphred_precompiled_headers(tripod_robustness SRC)
alphred_test(tripod_scenario_test SOURCES tripod_scenario_test.cc DEPS alphred::runtime)
# The caster mode on MuJoCo + EKF without the machine (caster_rig.h), and its allocation count.
alphred_test(caster_mode_test SOURCES caster_mode_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(caster_mode_alloc_test SOURCES caster_mode_alloc_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval alphred::runtime)
# The biped mode on MuJoCo (driven directly, tests/behavior/biped_driver.h).
add_library(alphred_biped_driver STATIC biped_driver.cc)
target_link_libraries(alphred_biped_driver PUBLIC alphred::behavior alphred::sim alphred::estimate)
target_include_directories(alphred_biped_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
alphred_warnings(alphred_biped_driver)
alphred_precompiled_headers(alphred_biped_driver SRC)
alphred_test(biped_mode_test SOURCES biped_mode_test.cc DEPS alphred_biped_driver)
# The biped's pick requests on hand-placed boxes (behavior/biped_pick_desk.h).
alphred_test(biped_pick_desk_test SOURCES biped_pick_desk_test.cc DEPS alphred::behavior)
# Hold rates over seeds, push directions and sizes, frictions (docs/modes.md):
#   build/tests/behavior/biped_robustness [--quick]
add_executable(biped_robustness biped_robustness.cc)
target_link_libraries(biped_robustness PRIVATE alphred_biped_driver)
target_compile_definitions(biped_robustness PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(biped_robustness)
alphred_precompiled_headers(biped_robustness SRC)
# A refused request, then a caster speed: omni stands (scenarios/mode_refused_request.yaml).
alphred_test(omni_refusal_test SOURCES omni_refusal_test.cc DEPS alphred::runtime)
# The estimate's height re-anchored on the legs after the caster's rise (no flat-ground measurement).
alphred_test(caster_reanchor_test SOURCES caster_reanchor_test.cc DEPS alphred::runtime)
# A run that starts in the biped mode (ActivateInMode), then back to omni.
alphred_test(biped_start_test SOURCES biped_start_test.cc DEPS alphred::runtime)
# Issue 13 after the latch: the payload handed to the MPC (against a point-mass grid and MuJoCo's
# composite inertia), carry_to's command and ending; its allocation count in its own binary.
alphred_test(manip_carry_test SOURCES manip_carry_test.cc DEPS alphred::behavior alphred::sim mujoco::mujoco)
alphred_test(manip_approach_test SOURCES manip_approach_test.cc DEPS alphred::behavior)
alphred_test(manip_carry_alloc_test SOURCES manip_carry_alloc_test.cc DEPS alphred::behavior alphred::runtime)
alphred_test(leg_clearance_test SOURCES leg_clearance_test.cc DEPS alphred::runtime)
