// The whole robot's centre of mass in the body frame B from the joint angles: the body's own
// mass at B's origin (robots/generate.py puts the body's CoM there) plus every link of every
// limb — yaw link, femur, tibia, and the two wings where the limb has them (RobotModel::wings(),
// the biped stance pair), at the wing angle — through the same chain as the MJCF and
// LegKinematics:
//   R_0 = R_BL Rz(q1), o_1 = h + R_0 (l0, 0, 0), R_1 = R_0 Ry(q2), o_2 = o_1 + R_1 (l1, 0, 0),
//   R_2 = R_1 Ry(q3), foot = o_2 + R_2 (l2, 0, 0), wings at foot + R_2 Rz(+-w) c_w;
//   p_BC = (m_b 0 + sum_links m_k (o_k + R_k c_k)) / m_total.
// The quasi-static transitions keep p_WC = p_WB + R_WB p_BC inside the support polygon
// (behavior/support_polygon.h); the biped balance and the tripod's stance QP need it too:
// lifting and swinging the free limbs moves the CoM by centimetres. Fixed size: no
// allocation, no throw. Checked against MuJoCo's subtree_com (tests/behavior).
#pragma once

#include <array>

#include "core/types.h"
#include "model/robot_model.h"

namespace alphred {

// c_B (m) for joint angles q (rad, kNumJoints, limb-major as hal::SensorFrame::q_rad) and
// wing angles w (rad, per limb; ignored on limbs without wings).
Vec3 WholeBodyComB(const RobotModel& model, const JointVector& q_rad, const std::array<double, kNumLimbs>& wing_rad);

// One limb's part: sum_k m_k p_Bk (kg m) over its links and wings.
Vec3 LimbMassMomentB(const RobotModel& model, int limb, const Vec3& q_rad, double wing_rad);

// The same with the wings stowed (w = 0), bound to one model.
class WholeBodyCom {
 public:
  explicit WholeBodyCom(const RobotModel& model) : model_(model) {}
  WholeBodyCom(RobotModel&&) = delete;   // keeps a reference

  Vec3 InBody(const JointVector& q_rad) const { return WholeBodyComB(model_, q_rad, {}); }
  Vec3 LimbMoment(int limb, const Vec3& q_rad) const { return LimbMassMomentB(model_, limb, q_rad, 0.0); }
  double total_mass_kg() const { return model_.total_mass_kg; }

 private:
  const RobotModel& model_;
};

}  // namespace alphred
