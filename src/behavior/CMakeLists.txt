alphred_module(behavior SOURCES behavior.cc DEPS alphred::control alphred::gait alphred::estimate)
