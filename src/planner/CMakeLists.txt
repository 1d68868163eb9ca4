# The trajectory planner in the loop (planner: zmp_qp | nlp): footholds from the contact
# schedule, the vision adjuster and the CoM planners of src/plan, stitched plan to plan.
alphred_module(planner SOURCES planning_config.cc planning_loop.cc
               DEPS alphred::control alphred::perception alphred::plan alphred::record alphred::gait alphred::model)
