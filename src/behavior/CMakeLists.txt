alphred_module(behavior SOURCES behavior.cc support_polygon.cc caster_mode.cc DEPS alphred::control alphred::gait alphred::estimate)
