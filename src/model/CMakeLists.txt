alphred_module(model SOURCES robot_params.cc leg_kinematics.cc leg_dynamics.cc DEPS alphred::core)
