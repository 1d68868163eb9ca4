// Whether the body lying on its belly casters stays down with a box held out in front (the
// belly pick-up, D 5.3): the static criterion, the whole centre of mass (the robot at its joint
// angles, the box at its centre) over the polygon of the caster balls. The lift folds the faced
// limb out of the box's way (task/lift_path.h); its foot then no longer props the front, and
// the box's weight ahead of the casters' front edge tips the body forward about that edge once
// the whole CoM passes it. The opposite foot, behind, cannot hold the front down (it pushes up).
//
// B level (the body's 0.02 rad on its casters moves the CoM's ground point by its height, ~0.1
// m, times 0.02: 2 mm). Every part from the robot model: the body's mass at B's origin, the
// caster balls on their ring (at 360/n k deg), per limb the yaw link, femur and tibia (tools
// included, their CoM on the servo axis) at their link CoMs through the limb's kinematics, and
// winged limbs' wings stowed along the tibia (their angle moves 0.05 kg by < 0.1 m). Pure.
#pragma once

#include <array>

#include "core/types.h"
#include "model/robot_model.h"

namespace alphred::task {

// The robot's CoM in B (m) at joint angles q_rad (limb-major: hip yaw, hip pitch, knee), and
// its mass (kg) in *mass_kg. Its x and y are exact; z leaves out the caster balls' height (the
// model gives their ring, not their depth: 0.3 kg 7 cm below B, ~1 mm).
Vec3 RobotComB(const RobotModel& params, const std::array<Vec3, kNumLimbs>& q_rad, double* mass_kg);

// The signed distance (m) of the whole CoM's ground point (robot at q_rad plus a box of
// box_mass_kg centred at p_box_B_m) from the nearest edge of the casters' polygon: > 0 inside.
// Without casters in the model: -infinity (nothing holds the body).
double CasterTipMarginM(const RobotModel& params, const std::array<Vec3, kNumLimbs>& q_rad, const Vec3& p_box_B_m,
                        double box_mass_kg);

}  // namespace alphred::task
