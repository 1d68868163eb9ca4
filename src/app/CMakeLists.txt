add_executable(alphred main.cc run_command.cc plot_command.cc view_command.cc bench_command.cc
               bench_sim.cc bench_mpc.cc bench_perception.cc summary_json.cc report_command.cc run_mcap.cc)
target_link_libraries(alphred PRIVATE alphred::runtime alphred::render alphred::perception alphred::record)
target_compile_definitions(alphred PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET alphred_render_viewer)
  target_link_libraries(alphred PRIVATE alphred::render_viewer)
  target_compile_definitions(alphred PRIVATE ALPHRED_HAVE_VIEWER=1)
endif()
alphred_warnings(alphred)
# The binary sits at the top of the build folder: build/alphred.
set_target_properties(alphred PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# `alphred bench plan` (the CoM planners of D 3.2 / 3.4).
target_sources(alphred PRIVATE bench_plan.cc)
target_link_libraries(alphred PRIVATE alphred::plan)
