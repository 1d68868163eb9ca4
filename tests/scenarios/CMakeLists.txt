# The acceptance scenarios of the locomotion issues that fit in CI's time, run in-process,
# and the QP conformance on MPC problems recorded from a closed-loop trot.
alphred_test(scenario_acceptance_test SOURCES scenario_acceptance_test.cc DEPS alphred::runtime)
alphred_test(recorded_mpc_qp_test SOURCES recorded_mpc_qp_test.cc DEPS alphred::runtime)
alphred_test(pd_scenarios_test SOURCES pd_scenarios_test.cc DEPS alphred::runtime)
