alphred_test(plan_test SOURCES zmp_qp_test.cc footstep_nlp_test.cc plan_test_problems.cc
             DEPS alphred::plan)
