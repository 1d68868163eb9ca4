alphred_module(mpc SOURCES mpc_config.cc srb_model.cc discretization.cc mpc_problem.cc
               mpc_solver.cc stance_torques.cc condensing.cc
               DEPS alphred::qp alphred::model)
