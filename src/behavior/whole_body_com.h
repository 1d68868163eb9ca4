// The whole robot's centre of mass in the body frame B, from the joint angles: the body's
// own mass at its centre of mass p_BCb (the MJCF's body <inertial>, at B's origin for the
// robots robots/generate.py writes) and each limb's yaw link, femur and tibia (with its two
// stowed wings) at their link-frame centres, through the link frames of leg_dynamics.h:
//   R_0 = R_BL Rz(q1), o_1 = h + R_0 (l0, 0, 0), R_1 = R_0 Ry(q2), o_2 = o_1 + R_1 (l1, 0, 0),
//   R_2 = R_1 Ry(q3);   p_BC = (m_b p_BCb + sum_links m_k (o_k + R_k c_k)) / m_total.
// The quasi-static transitions keep p_WC = p_WB + R_WB p_BC inside the support polygon
// (behavior/support_polygon.h). Fixed size: no allocation, no throw.
#pragma once

#include "core/types.h"
#include "model/robot_model.h"

namespace alphred {

class WholeBodyCom {
 public:
  explicit WholeBodyCom(const RobotModel& params);

  // p_BC (m) for joint angles q (rad, limb-major as hal::SensorFrame::q_rad).
  Vec3 InBody(const JointVector& q_rad) const;
  // The part of one limb: sum_k m_k p_Bk (kg m) and its mass (kg).
  Vec3 LimbMoment(int limb, const Vec3& q_rad) const;
  double total_mass_kg() const { return total_mass_kg_; }

 private:
  const LegKinematics& kin_;   // the model's
  double l0_, l1_, l2_;
  double total_mass_kg_;
  LinkInertia yaw_, femur_, tibia_;   // tibia: with both wings stowed along it
};

}  // namespace alphred
