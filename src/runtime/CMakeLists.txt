alphred_module(runtime SOURCES scenario_loader.cc scenario_names.cc log_buffer.cc run_metrics.cc estimation_metrics.cc simulation.cc
               planning_loop.cc plan_record_io.cc
               DEPS alphred::control alphred::estimate alphred::sim alphred::model alphred::plan alphred::perception)
