find_package(Threads REQUIRED)
alphred_module(runtime SOURCES scenario_loader.cc scenario_names.cc scenario_packages.cc log_buffer.cc log_writer.cc simulation.cc step_watchdog.cc
               stack.cc lockstep_driver.cc plan_record_io.cc process_mpc.cc process_estimator.cc process_controller.cc process_planner.cc process_link.cc safety_layer.cc faults.cc safe_sit.cc
               DEPS alphred::record alphred::behavior alphred::control alphred::estimate alphred::eval alphred::sim alphred::model
                    alphred::plan alphred::planner alphred::perception alphred::ipc Threads::Threads)
# Where an installed binary finds its robots (scenario_loader.cc): robots/ installed to
# <prefix>/share/alphred/robots beside <prefix>/bin (top-level CMakeLists.txt's install rules).
include(GNUInstallDirs)
file(RELATIVE_PATH ALPHRED_INSTALL_ROBOTS_REL ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/alphred/robots)
target_compile_definitions(alphred_runtime PRIVATE ALPHRED_INSTALL_ROBOTS_REL="${ALPHRED_INSTALL_ROBOTS_REL}")
