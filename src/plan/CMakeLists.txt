alphred_module(plan SOURCES plan_problem.cc segment_basis.cc support_timeline.cc com_plan.cc
               gait_problem.cc zmp_qp.cc
               DEPS alphred::gait alphred::qp)
