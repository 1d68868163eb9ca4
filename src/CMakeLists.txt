# Modules in dependency order (DESIGN.md): core <- model <- {gait, estimate} <- plan <- control
# <- {behavior, task, planner} <- {eval, runtime} <- app (runtime composes the scorer); record (logs) sits low, on core;
# sim depends on model and hal only; qp on core only.
foreach(module core ipc record model hal qp sim render gait estimate perception plan mpc control behavior task planner eval runtime teleop app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
