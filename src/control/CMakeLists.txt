alphred_module(control SOURCES stand_controller.cc limb_state_machine.cc swing_trajectory.cc swing_control.cc
               locomotion_controller.cc ground_plane.cc hop_reference.cc mpc_stance.cc mpc_unit.cc pd_stance.cc plan_tracker.cc
               DEPS alphred::model alphred::estimate alphred::hal alphred::gait alphred::mpc alphred::plan)
