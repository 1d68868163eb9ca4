alphred_module(behavior SOURCES behavior.cc support_polygon.cc pronk_mode.cc DEPS alphred::control alphred::gait alphred::estimate)
