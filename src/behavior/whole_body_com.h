// The whole robot's centre of mass in the body frame from the joint angles: the body's mass at
// its origin (robots/generate.py puts the body's CoM there) plus every link of every limb
// (yaw link, femur, tibia, and the wings where the limb has them, at the wing angle), with
// the same chain as the MJCF and LegKinematics (hip yaw about z_L, hip pitch and knee about
// the yaw link's y). The support margin of D 2.1's quasi-static transitions and the biped
// balance need it: lifting and swinging the free limbs moves the CoM by centimetres.
// Fixed size; no allocation.
#pragma once

#include "core/types.h"
#include "model/robot_model.h"

namespace alphred {

// c_B (m): the CoM of the whole robot in B for joint angles q (rad, kNumJoints) and wing
// angles w (rad, per limb; ignored on limbs without wings).
Vec3 WholeBodyComB(const RobotModel& model, const JointVector& q_rad, const std::array<double, kNumLimbs>& wing_rad);

}  // namespace alphred
