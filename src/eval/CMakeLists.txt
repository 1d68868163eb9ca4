alphred_module(eval SOURCES run_metrics.cc estimation_metrics.cc DEPS alphred::control alphred::estimate alphred::hal)
