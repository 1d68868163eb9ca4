alphred_module(behavior SOURCES behavior.cc support_polygon.cc foot_reposition.cc mode_machine.cc dynamic_mode.cc mode_factory.cc
  whole_body_com.cc bar_balance.cc biped_mode.cc
  DEPS alphred::control alphred::gait alphred::estimate alphred::qp)
