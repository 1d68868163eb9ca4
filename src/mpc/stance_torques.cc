#include "mpc/stance_torques.h"

namespace alphred::mpc {

Vec3 StanceJointTorques(const LegKinematics& kinematics, int limb, const Vec3& q, const Mat3& R_WB,
                        const Vec3& f_W) {
  // Virtual work: the ground pushes the foot with f; the joints hold it when tau + J^T f_B = 0.
  return -kinematics.Jacobian(limb, q).transpose() * (R_WB.transpose() * f_W);
}

}  // namespace alphred::mpc
