# Package manipulation's math (D 5.2): clamp force D (5.1), box inertia D (5.2) and the payload
# handed to the MPC, the mass estimators, the slip detector, the scan geometry. Pure functions
# and small fixed-size state; the behaviours that drive the limbs call them.
alphred_module(task SOURCES clamp_force.cc box_inertia.cc payload.cc mass_estimator.cc slip_detector.cc
               scan_geometry.cc grasp_feasibility.cc auto_clamp.cc lift_path.cc tip_margin.cc
               DEPS alphred::model alphred::mpc)
