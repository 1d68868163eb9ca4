// Leg kinematics behind one interface (LegKinematics), and ALPHRED-2's hip-yaw leg in closed
// form (HipYawLegKinematics), the same parameterization for every limb. The robot model
// chooses the implementation (RobotModel::kinematics()).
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
#include "model/robot_parts.h"

namespace alphred {

enum class IkStatus {
  kOk,           // q_out reaches the target and lies within the joint limits
  kUnreachable,  // target out of the workspace (too far, too close) or on the yaw axis, where
                 // q1 is undetermined; q_out is the nearest reachable configuration, clamped
                 // into the joint limits (always finite)
  kJointLimit,   // the branch's solution violates a joint limit; q_out is it clamped into them
};

const char* ToString(IkStatus status);

// One limb's kinematics, the interface the controllers, estimators and planners use. A limb i
// has a limb frame L_i (origin h_i = hip_pos_B_m, R_BL = Rz(limb_angle_rad)); an
// implementation gives the foot in L as a function of the three joint angles, its Jacobian
// and an inverse on a documented branch, and this base maps them to the body frame. Virtual
// calls, fixed-size types: no allocation, no exceptions.
class LegKinematics {
 public:
  virtual ~LegKinematics() = default;

  // p_LF(q): foot in the limb frame, metres.
  virtual Vec3 FootPositionLimb(const Vec3& q) const = 0;
  // dp_LF/dq, 3x3 (column j: velocity of F in L per unit qd_j).
  virtual Mat3 JacobianLimb(const Vec3& q) const = 0;
  // d/dt (dp_LF/dq) along qd.
  virtual Mat3 JacobianDotLimb(const Vec3& q, const Vec3& qd) const = 0;
  // Joint angles placing F at p_LF (limb frame), clamped into the joint limits.
  virtual IkStatus InverseKinematicsLimb(const Vec3& p_LF, Vec3* q_out) const = 0;

  // p_BF(q) = h_limb + R_BL p_LF(q): foot in the body frame, metres.
  Vec3 FootPosition(int limb, const Vec3& q) const { return p_BH_[limb] + R_BL_[limb] * FootPositionLimb(q); }
  // J_B = R_BL dp_LF/dq, 3x3 (column j: velocity of F in B per unit qd_j).
  Mat3 Jacobian(int limb, const Vec3& q) const { return R_BL_[limb] * JacobianLimb(q); }
  // dJ_B/dt along qd (rad/s), so that xddot_B = J qdd + Jdot qd (D (4.8)).
  Mat3 JacobianDot(int limb, const Vec3& q, const Vec3& qd) const {
    return R_BL_[limb] * JacobianDotLimb(q, qd);
  }
  // Joint angles placing F at p_BF (body frame).
  IkStatus InverseKinematics(int limb, const Vec3& p_BF, Vec3* q_out) const {
    return InverseKinematicsLimb(R_BL_[limb].transpose() * (p_BF - p_BH_[limb]), q_out);
  }

  const Mat3& R_BL(int limb) const { return R_BL_[limb]; }
  const Vec3& p_BH(int limb) const { return p_BH_[limb]; }   // hip origin h_limb in B
  const JointLimits& limits() const { return limits_; }

 protected:
  LegKinematics(const std::array<LimbGeometry, kNumLimbs>& limbs, const JointLimits& limits);
  LegKinematics(const LegKinematics&) = default;
  LegKinematics& operator=(const LegKinematics&) = default;

  // Clamps q into the joint limits; false when some joint was outside.
  bool ClampToLimits(const Vec3& q, Vec3* q_out) const;

 private:
  JointLimits limits_;
  std::array<Mat3, kNumLimbs> R_BL_;
  std::array<Vec3, kNumLimbs> p_BH_;
};

// ALPHRED-2's leg: hip yaw about z_L, then hip pitch and knee about the yaw link's y, in the
// closed form and on the IK branch documented at the top of this file.
class HipYawLegKinematics final : public LegKinematics {
 public:
  HipYawLegKinematics(const LinkLengths& lengths, const std::array<LimbGeometry, kNumLimbs>& limbs,
                      const JointLimits& limits);

  Vec3 FootPositionLimb(const Vec3& q) const override;
  Mat3 JacobianLimb(const Vec3& q) const override;
  Mat3 JacobianDotLimb(const Vec3& q, const Vec3& qd) const override;
  IkStatus InverseKinematicsLimb(const Vec3& p_LF, Vec3* q_out) const override;

 private:
  double l0_, l1_, l2_;
};

// Which closed form a robot's legs use (robot.yaml `leg_kinematics`). A conventional
// hip-roll leg would be a second enumerator and a second LegKinematics implementation.
enum class LegKinematicsKind { kHipYawPitchKnee };
const char* ToString(LegKinematicsKind kind);   // "hip_yaw_pitch_knee"

}  // namespace alphred
