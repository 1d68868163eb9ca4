alphred_module(gait SOURCES gait_schedule.cc gait_config.cc footstep_planner.cc DEPS alphred::core alphred::model)
