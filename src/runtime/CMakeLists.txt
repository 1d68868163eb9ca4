alphred_module(runtime SOURCES scenario_loader.cc scenario_names.cc log_buffer.cc log_writer.cc simulation.cc
               stack.cc lockstep_driver.cc planning_loop.cc plan_record_io.cc
               DEPS alphred::behavior alphred::control alphred::estimate alphred::eval alphred::sim alphred::model
                    alphred::plan alphred::perception)
