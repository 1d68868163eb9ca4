alphred_module(behavior SOURCES behavior.cc support_polygon.cc foot_reposition.cc reposition_sequence.cc mode_machine.cc omni_velocity_limit.cc dynamic_mode.cc mode_factory.cc
               pronk_mode.cc caster_mode.cc bar_balance.cc hip_yaw_clearance.cc biped_mode.cc biped_shelf_grasp.cc biped_pick_desk.cc
               whole_body_com.cc stance_force_qp.cc free_limb_control.cc tripod_mode.cc task_activity.cc known_terrain.cc leg_clearance.cc tripod_placement.cc
               manip_task_desk.cc manip_scan.cc manip_scan_sweep.cc manip_scan_clamp.cc manip_scan_lift.cc
               manip_scan_set_down.cc manip_drop.cc mode_task_state.cc manip_carry.cc manip_approach.cc point_heading_loop.cc
               DEPS alphred::control alphred::gait alphred::estimate alphred::qp alphred::model alphred::task)
