alphred_test(behavior_test SOURCES support_polygon_test.cc mode_machine_test.cc foot_reposition_test.cc DEPS alphred::behavior)
# Closed loop on MuJoCo: the quasi-static transitions against the simulator's own CoM and contacts.
alphred_test(quasi_static_transition_test SOURCES quasi_static_transition_test.cc DEPS alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(mode_no_alloc_test SOURCES mode_no_alloc_test.cc DEPS alphred::runtime)
# Self-collision in the model (robots/generate.py), against MuJoCo's collision detection.
alphred_test(self_collision_test SOURCES self_collision_test.cc DEPS alphred::runtime)
# The caster mode on MuJoCo + EKF without the machine (caster_rig.h), and its allocation count.
alphred_test(caster_mode_test SOURCES caster_mode_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval alphred::runtime)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(caster_mode_alloc_test SOURCES caster_mode_alloc_test.cc DEPS alphred::behavior alphred::sim alphred::estimate alphred::eval alphred::runtime)
