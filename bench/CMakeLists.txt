# The benches (issue 11 item 5: "benches in bench/", apart from the production modules of
# src/): `alphred bench sim | mpc | plan | perception` as the library alphred_bench, linked
# into the alphred binary, and two standalone programs. Time is measured here, never asserted
# in a test (STYLE 15). Headers are included as "bench/<name>.h".
alphred_module(bench
  SOURCES bench_command.cc bench_sim.cc bench_mpc.cc bench_perception.cc bench_plan.cc perception_bench.cc
          exact_reference.cc
  DEPS alphred::cli alphred::core alphred::model alphred::qp alphred::mpc alphred::control alphred::plan
       alphred::perception alphred::sim alphred::runtime)
target_include_directories(alphred_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(alphred_bench PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The QP backends alone on random MPC-sized problems (alphred bench times them through the MPC).
add_executable(qp_bench qp_bench.cc)
target_link_libraries(qp_bench PRIVATE alphred::qp alphred::model alphred::testing alphred::cli)
target_compile_definitions(qp_bench PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(qp_bench)
alphred_precompiled_headers(qp_bench SRC)

# The MPC's formulate and solve times on synthetic trot inputs.
add_executable(mpc_bench mpc_bench.cc)
target_link_libraries(mpc_bench PRIVATE alphred::mpc alphred::testing alphred::cli)
target_compile_definitions(mpc_bench PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(mpc_bench)
alphred_precompiled_headers(mpc_bench SRC)
