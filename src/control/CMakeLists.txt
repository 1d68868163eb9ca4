alphred_module(control SOURCES stand_controller.cc DEPS alphred::model alphred::estimate alphred::hal)
