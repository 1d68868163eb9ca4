add_subdirectory(testing)   # alphred_testing, before the tests that link it
foreach(module architecture core ipc record model hal qp sim render gait estimate perception plan mpc control behavior task runtime teleop app scenarios)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
