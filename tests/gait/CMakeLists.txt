alphred_test(gait_test SOURCES gait_schedule_test.cc footstep_planner_test.cc DEPS alphred::gait)
