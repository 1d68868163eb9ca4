alphred_test(task_test
  SOURCES clamp_force_test.cc clamp_force_contact_test.cc payload_test.cc mass_estimator_test.cc slip_detector_test.cc scan_geometry_test.cc
          grasp_feasibility_test.cc auto_clamp_test.cc pad_contact_test.cc tip_margin_test.cc
  DEPS alphred::task alphred::behavior alphred::sim mujoco::mujoco)
# The `tasks:` kinds pick / carry_to / drop through the scenario loader.
alphred_test(manip_task_loader_test SOURCES manip_task_loader_test.cc DEPS alphred::runtime)
