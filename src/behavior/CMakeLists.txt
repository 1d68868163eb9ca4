alphred_module(behavior SOURCES behavior.cc support_polygon.cc whole_body_com.cc bar_balance.cc biped_mode.cc
  DEPS alphred::control alphred::gait alphred::estimate alphred::qp)
