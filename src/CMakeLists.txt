# Modules in dependency order (DESIGN.md): core <- model <- {gait, estimate} <- plan <- control
# <- {behavior, task, planner} <- {eval, runtime} <- app (runtime composes the scorer); record (logs) sits low, on core;
# sim depends on model and hal only; qp on core only.
foreach(module core ipc record model hal qp sim render gait estimate perception plan mpc control behavior task planner eval runtime teleop app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# What each target of src/ is made of and links, for the architecture test.
include(${PROJECT_SOURCE_DIR}/cmake/alphred_module_deps.cmake)
alphred_write_module_deps(${PROJECT_BINARY_DIR}/module_deps.tsv
  core ipc record model hal qp sim render gait estimate perception plan mpc control behavior task planner eval runtime teleop app)
