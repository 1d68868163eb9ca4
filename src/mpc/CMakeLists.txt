alphred_module(mpc SOURCES mpc_config.cc srb_model.cc discretization.cc mpc_problem.cc
               mpc_solver.cc stance_torques.cc condensing.cc
               DEPS alphred::qp alphred::model)

# Benchmark program (not a test): formulate and solve times on synthetic trot inputs.
add_executable(mpc_bench mpc_bench.cc)
target_link_libraries(mpc_bench PRIVATE alphred::mpc alphred::testing CLI11::CLI11)
target_compile_definitions(mpc_bench PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(mpc_bench)
