alphred_test(estimate_test SOURCES contact_estimator_test.cc DEPS alphred::estimate)
