alphred_module(plan SOURCES plan_problem.cc segment_basis.cc support_timeline.cc com_plan.cc
               gait_problem.cc zmp_qp.cc footstep_nlp_problem.cc
               plan_frame.cc
               DEPS alphred::gait alphred::qp)
# IPOPT is an implementation detail of the NLP planner: keep it out of the public interface.
# Without it the planner refuses to be made, by name (footstep_nlp_absent.cc).
if(ALPHRED_WITH_IPOPT)
  target_sources(alphred_plan PRIVATE footstep_nlp.cc)
  target_link_libraries(alphred_plan PRIVATE PkgConfig::IPOPT)
else()
  target_sources(alphred_plan PRIVATE footstep_nlp_absent.cc)
endif()
