alphred_test(sim_test SOURCES mujoco_robot_test.cc manip_torque_limit_test.cc manip_ir_test.cc manip_magnet_test.cc manip_package_test.cc arena_test.cc contact_switch_test.cc depth_camera_test.cc blow_up_test.cc start_on_terrain_test.cc caster_rolling_test.cc plant_variation_test.cc DEPS alphred::sim)
# The scenario's `packages:` key (its loader is the runtime's).
alphred_test(manip_scenario_test SOURCES manip_scenario_test.cc DEPS alphred::runtime)
