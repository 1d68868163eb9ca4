alphred_module(qp SOURCES qp_types.cc stagewise_qp.cc dense_qp.cc riccati_solver.cc active_set_solver.cc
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
