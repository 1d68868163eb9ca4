# The state estimators on synthetic data with known truth (issue 5, item 3), and the
# contact estimator on synthetic walking signals (item 4).
alphred_test(estimate_test SOURCES leg_imu_model_test.cc filter_synthetic_test.cc contact_estimator_test.cc
             DEPS alphred::estimate)
# Its own binary: it replaces the allocator to count allocations (the slip gate in the tick).
alphred_test(slip_gate_alloc_test SOURCES slip_gate_alloc_test.cc DEPS alphred::estimate)
