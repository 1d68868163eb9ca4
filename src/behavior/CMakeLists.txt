alphred_module(behavior SOURCES behavior.cc support_polygon.cc DEPS alphred::control alphred::gait alphred::estimate)
