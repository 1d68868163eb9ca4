# The acceptance scenarios of the locomotion issues that fit in CI's time, run in-process,
# and the QP conformance on MPC problems recorded from a closed-loop trot.
alphred_test(scenario_acceptance_test SOURCES scenario_acceptance_test.cc DEPS alphred::runtime)
alphred_test(recorded_mpc_qp_test SOURCES recorded_mpc_qp_test.cc DEPS alphred::runtime)
alphred_test(pd_scenarios_test SOURCES pd_scenarios_test.cc DEPS alphred::runtime)
# Issue 5: estimation error of the EKF and the UKF on the MPC trot.
alphred_test(estimation_acceptance_test SOURCES estimation_acceptance_test.cc DEPS alphred::runtime)
alphred_test(contact_scenarios_test SOURCES contact_scenarios_test.cc DEPS alphred::runtime)
# Issue 6: the trajectory planner in the loop (zmp_qp, nlp), stitching and the safe stop.
alphred_test(planner_scenarios_test SOURCES planner_scenarios_test.cc DEPS alphred::runtime)
# Issue 12: the mode tour (scenarios/mode_tour.yaml) in one run.
alphred_test(mode_tour_test SOURCES mode_tour_test.cc DEPS alphred::runtime)
# Issue 12 item 3: scenarios/caster_roll.yaml through the mode machine.
alphred_test(caster_scenario_test SOURCES caster_scenario_test.cc DEPS alphred::runtime)
# Issue 12 item 4: the biped balance (scenarios/biped_balance.yaml) through the mode machine.
alphred_test(biped_balance_test SOURCES biped_balance_test.cc DEPS alphred::runtime)
# The biped's exit on the EKF after a short balance (scenarios/biped_exit_ekf.yaml).
alphred_test(biped_exit_ekf_test SOURCES biped_exit_ekf_test.cc DEPS alphred::runtime)
# Issue 13: scenarios/biped_shelf_pick.yaml, box 4 on D 5.4's 1.02 m shelf refused before contact in biped.
alphred_test(biped_shelf_pick_test SOURCES biped_shelf_pick_test.cc DEPS alphred::runtime)
# Issue 13: scenarios/pick_box4.yaml, the pick's geometry check before contact, on the EKF.
alphred_test(manip_pick_scenario_test SOURCES manip_pick_scenario_test.cc DEPS alphred::runtime)
# scenarios/pick_box4_approach.yaml (issue 13, D 5.3 steps 1-2): the approach, the lie-down, the pick.
alphred_test(manip_approach_scenario_test SOURCES manip_approach_scenario_test.cc DEPS alphred::runtime)
# scenarios/deliver_box4.yaml (issue 13 after the latch): pick, stand, trot carry_to 3 m, payload model on and off.
alphred_test(deliver_scenario_test SOURCES deliver_scenario_test.cc DEPS alphred::runtime)
# Issue 13, D Table 5.1: two of scenarios/table_5_1's boxes refused before any contact (MuJoCo's contact list).
alphred_test(manip_table_5_1_test SOURCES manip_table_5_1_test.cc DEPS alphred::runtime)
# The committed scenarios/table_5_1/ must be what scripts/manip_table_5_1.py writes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME manip_table_5_1_scenarios_check
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/manip_table_5_1.py write --check)
