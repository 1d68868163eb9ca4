// Joint torques that make a stance foot exert the MPC's force (issue 3 item 5, D 4.3).
#pragma once

#include "core/types.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred::mpc {

// tau = -J^T R_WB^T f_W (joint side, N m, order hip yaw, hip pitch, knee): the static
// torques that balance the ground reaction force f_W (N, world, acting on the foot) at
// joint angles q, with J the body-frame foot Jacobian of LegKinematics and R_WB the body
// attitude. Use MotorTransmission (robot_model.h) for motor torques. No allocation.
Vec3 StanceJointTorques(const LegKinematics& kinematics, int limb, const Vec3& q, const Mat3& R_WB,
                        const Vec3& f_W);

}  // namespace alphred::mpc
