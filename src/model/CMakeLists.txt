alphred_module(model SOURCES robot_model.cc leg_kinematics.cc leg_dynamics.cc DEPS alphred::core)
