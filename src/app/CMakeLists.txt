# The command line (app/cli.h): a library, so that the commands' libraries (sweep, bench/) use it.
alphred_module(cli SOURCES cli.cc DEPS alphred::core)
target_link_libraries(alphred_cli PRIVATE CLI11::CLI11)   # only cli.cc includes CLI11 (app/cli.h)
add_executable(alphred main.cc run_command.cc plot_command.cc view_command.cc
               summary_json.cc report_command.cc report_modes.cc report_manip.cc run_mcap.cc
               run_outputs.cc)
target_link_libraries(alphred PRIVATE alphred::cli alphred::runtime alphred::render alphred::perception alphred::record)
target_compile_definitions(alphred PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET alphred_render_viewer)
  target_link_libraries(alphred PRIVATE alphred::render_viewer)
  target_compile_definitions(alphred PRIVATE ALPHRED_HAVE_VIEWER=1)
endif()
alphred_warnings(alphred)
alphred_precompiled_headers(alphred SRC)
# The binary sits at the top of the build folder: build/alphred.
set_target_properties(alphred PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# `alphred bench sim | mpc | plan | perception` (bench/CMakeLists.txt).
target_link_libraries(alphred PRIVATE alphred::bench)
# `alphred sweep` (docs/sweeps.md): a library so that tests reach the expansion directly.
alphred_module(sweep
  SOURCES sweep_spec.cc sweep_values.cc sweep_scenario.cc sweep_process.cc sweep_run_folder.cc
          sweep_progress.cc sweep_executor_local.cc sweep_executor_slurm.cc sweep_results.cc
          sweep_plots.cc sweep_command.cc
  DEPS alphred::core alphred::cli alphred::runtime alphred::render yaml-cpp nlohmann_json::nlohmann_json)
target_link_libraries(alphred PRIVATE alphred::sweep)
# `alphred serve` and `alphred teleop` (docs/runtime.md, docs/teleop.md).
target_sources(alphred PRIVATE serve_command.cc serve_loops.cc serve_teleop_process.cc teleop_command.cc teleop_trips.cc)
target_link_libraries(alphred PRIVATE alphred::teleop)
