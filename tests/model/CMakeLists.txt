alphred_test(model_test
  SOURCES robot_model_test.cc manip_tools_test.cc leg_kinematics_test.cc leg_dynamics_test.cc no_alloc_test.cc
  DEPS alphred::model alphred::testing mujoco::mujoco)

# The committed MJCF and robot.yaml must be what robots/generate.py writes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME robot_generator_check
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/robots/generate.py --check)
# The generator's own checks: roles, pairs, weights and extras as written.
add_test(NAME robot_generator_test
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/generate_test.py)
