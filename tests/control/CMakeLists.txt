alphred_test(control_test
  SOURCES ground_plane_test.cc swing_trajectory_test.cc swing_control_test.cc limb_state_machine_test.cc pd_stance_test.cc
          controller_lifecycle_test.cc mpc_unit_test.cc hop_reference_test.cc
  DEPS alphred::control)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(control_no_alloc_test SOURCES control_no_alloc_test.cc DEPS alphred::control alphred::gait)
alphred_test(plan_tracker_test SOURCES plan_tracker_test.cc DEPS alphred::control)
