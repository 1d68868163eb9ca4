alphred_module(eval SOURCES run_metrics.cc estimation_metrics.cc task_scorer.cc DEPS alphred::behavior alphred::control alphred::estimate alphred::hal)
