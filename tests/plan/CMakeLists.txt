alphred_test(plan_test SOURCES zmp_qp_test.cc footstep_nlp_test.cc plan_frame_test.cc plan_test_problems.cc
             DEPS alphred::plan)
# Its own binary: it replaces the global operator new / delete to count allocations.
alphred_test(plan_alloc_test SOURCES plan_alloc_test.cc plan_test_problems.cc DEPS alphred::plan)
