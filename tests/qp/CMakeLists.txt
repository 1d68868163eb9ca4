alphred_test(qp_test SOURCES qp_conformance_test.cc qp_condense_test.cc qp_io_test.cc
             qp_types_test.cc qp_test_problems.cc recorded_worst_case_test.cc
             riccati_partial_test.cc qp_work_test.cc active_set_schur_test.cc
             DEPS alphred::qp alphred::bench)   # bench/exact_reference.h
# Its own binary: it replaces the global operator new / delete to count allocations.
alphred_test(qp_alloc_test SOURCES qp_alloc_test.cc qp_test_problems.cc DEPS alphred::qp)
# Its own binary: it sets malloc's mmap threshold to see first-touch page faults.
alphred_test(qp_first_use_test SOURCES qp_first_use_test.cc qp_test_problems.cc DEPS alphred::qp)
