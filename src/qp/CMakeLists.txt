alphred_module(qp SOURCES qp_types.cc stagewise_qp.cc dense_qp.cc riccati_solver.cc active_set_solver.cc exact_reference.cc
               dense_solver.cc qp_solver.cc
               DEPS alphred::core)
# IPOPT is only the reference backend: keep it out of the public interface. Without it the
# backend refuses to be made, by name (ipopt_absent.cc).
if(ALPHRED_WITH_IPOPT)
  target_sources(alphred_qp PRIVATE ipopt_solver.cc)
  target_link_libraries(alphred_qp PRIVATE PkgConfig::IPOPT)
else()
  target_sources(alphred_qp PRIVATE ipopt_absent.cc)
endif()

# Benchmark program (not a test): alphred bench times go through the MPC; this one times the
# backends alone on random MPC-sized problems.
add_executable(qp_bench qp_bench.cc)
target_link_libraries(qp_bench PRIVATE alphred::qp alphred::model alphred::testing CLI11::CLI11)
target_compile_definitions(qp_bench PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(qp_bench)
