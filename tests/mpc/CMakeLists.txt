alphred_test(mpc_test SOURCES srb_model_test.cc discretization_test.cc mpc_problem_test.cc
             mpc_solver_test.cc closed_loop_test.cc srb_body_test.cc DEPS alphred::mpc)
# Its own binary: it replaces malloc and the global operator new / delete to count allocations.
alphred_test(mpc_alloc_test SOURCES mpc_alloc_test.cc DEPS alphred::mpc)
