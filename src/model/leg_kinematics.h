// Closed-form kinematics of one ALPHRED-2 limb, the same parameterization for every limb.
//
// Frames (docs/notation.md): B body, L_i limb frame = B rotated by a_i (limb_angle_rad)
// about z, origin at the hip-yaw axis h_i (hip_pos_B_m): p_B = h_i + R_BL p_L, R_BL = Rz(a_i).
// Joints q = (q1 hip yaw about z_L, q2 hip pitch about the yaw link's y, q3 knee about the
// same y), radians. The foot point F is the foot-sphere centre. With l0, l1, l2 the
// yaw-to-pitch offset, femur and tibia lengths (metres):
//   rho = l0 + l1 cos q2 + l2 cos(q2+q3)                 (signed radial distance)
//   z   = -(l1 sin q2 + l2 sin(q2+q3))                   (q2 > 0 lowers the foot)
//   p_LF = (rho cos q1, rho sin q1, z),   p_BF = h_i + R_BL p_LF.
// Jacobian J = d p_BF / d q (3x3, m/rad) and its time derivative Jdot (m/rad/s) are the
// ones of D (4.7)-(4.9): xdot = J qd, xddot = J qdd + Jdot qd.
//
// IK branch (the same as robots/generate.py leg_ik): |q1| <= pi/2, so rho takes the sign of
// x_L (a foot behind the hip-yaw axis is reached by folding the leg under, not by yawing
// round), and the knee-out branch q3 >= 0.
//
// Evaluation functions use fixed-size Eigen types only: no heap allocation, no exceptions.
#pragma once

#include <array>

#include "core/types.h"
#include "model/robot_model.h"

namespace alphred {

enum class IkStatus {
  kOk,           // q_out reaches the target and lies within the joint limits
  kUnreachable,  // target out of the workspace (too far, too close) or on the yaw axis, where
                 // q1 is undetermined; q_out is the nearest reachable configuration, clamped
                 // into the joint limits (always finite)
  kJointLimit,   // the branch's solution violates a joint limit; q_out is it clamped into them
};

const char* ToString(IkStatus status);

class LegKinematics {
 public:
  // Copies the lengths, limits and limb frames from `params` (may allocate; not for loops).
  explicit LegKinematics(const RobotModel& params);

  // p_LF(q): foot in the limb frame L_limb, metres.
  Vec3 FootPositionLimb(const Vec3& q) const;
  // p_BF(q) = h_limb + R_BL p_LF(q): foot in the body frame, metres.
  Vec3 FootPosition(int limb, const Vec3& q) const;
  // J_B = R_BL dp_LF/dq, 3x3 (column j: velocity of F in B per unit qd_j).
  Mat3 Jacobian(int limb, const Vec3& q) const;
  // dJ_B/dt along qd (rad/s), so that xddot_B = J qdd + Jdot qd (D (4.8)).
  Mat3 JacobianDot(int limb, const Vec3& q, const Vec3& qd) const;

  // Joint angles placing F at p_BF (body frame) on the branch documented above.
  IkStatus InverseKinematics(int limb, const Vec3& p_BF, Vec3* q_out) const;
  // Same, target in the limb frame.
  IkStatus InverseKinematicsLimb(const Vec3& p_LF, Vec3* q_out) const;

  const Mat3& R_BL(int limb) const { return R_BL_[limb]; }
  const Vec3& p_BH(int limb) const { return p_BH_[limb]; }   // hip-yaw origin h_limb in B
  const JointLimits& limits() const { return limits_; }

 private:
  double l0_, l1_, l2_;
  JointLimits limits_;
  std::array<Mat3, kNumLimbs> R_BL_;
  std::array<Vec3, kNumLimbs> p_BH_;
};

}  // namespace alphred
