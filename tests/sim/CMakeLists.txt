alphred_test(sim_test SOURCES mujoco_robot_test.cc arena_test.cc contact_switch_test.cc depth_camera_test.cc blow_up_test.cc start_on_terrain_test.cc caster_rolling_test.cc DEPS alphred::sim)
