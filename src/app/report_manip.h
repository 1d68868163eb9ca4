// `alphred report`'s manipulation table (issue 13): every box of D Table 5.1 through the belly
// pick-up's geometry check (task/grasp_feasibility.h) on the robot's model: graspable (as given
// or turned 90 deg, the front window, the back placement) or refused with the reason and the
// hip yaw it would need; then how scenarios/pick_box4.yaml's pick ended.
#pragma once

#include <string>

#include "runtime/simulation.h"

namespace alphred::app {

// `pick_run`: a finished run of pick_box4.yaml, or nullptr when the file is not there.
std::string ManipulationSection(const RobotModel& robot, const Simulation* pick_run);

}  // namespace alphred::app
