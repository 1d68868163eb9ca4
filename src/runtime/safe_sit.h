// The safe sit's pose (runtime/safety_layer.h): the body down on its belly casters with the
// feet on the ground where omni's stance puts them in x-y, at the caster mode's foot height:
// the pose `start: lying` starts from (sim/mujoco_robot.cc), the lowest the robot rests in.
#pragma once

#include "core/types.h"
#include "model/robot_model.h"

namespace alphred {

// Joint angles of the sit pose, by the model's inverse kinematics; ConfigError when a foot
// cannot be reached (a robot description without such a pose).
JointVector SitPoseJoints(const RobotModel& model);

}  // namespace alphred
