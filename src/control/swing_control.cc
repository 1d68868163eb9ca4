#include "control/swing_control.h"

namespace alphred {

FootTargetB FootTargetInBody(const SwingSample& target_W, const Vec3& p_WB_m, const Mat3& R_WB,
                             const Vec3& v_WB_mps, const Vec3& w_B_radps) {
  FootTargetB t;
  t.p_m = R_WB.transpose() * (target_W.p_m - p_WB_m);
  t.v_mps = R_WB.transpose() * (target_W.v_mps - v_WB_mps) - w_B_radps.cross(t.p_m);
  t.a_mps2 = R_WB.transpose() * target_W.a_mps2 - 2.0 * w_B_radps.cross(t.v_mps) -
             w_B_radps.cross(w_B_radps.cross(t.p_m));
  return t;
}

SwingController::SwingController(const RobotModel& params) : dynamics_(params) {}

SwingTorque SwingController::Compute(int limb, const Vec3& q, const Vec3& qd, const FootTargetB& ref,
                                     const SwingGains& gains, const Vec3& g_B,
                                     double wing_angle_rad) const {
  const LegKinematics& kin = dynamics_.kinematics();
  const Vec3 x = kin.FootPosition(limb, q);
  const Mat3 J = kin.Jacobian(limb, q);
  const Vec3 xd = J * qd;
  const Vec3 m_diag = dynamics_.SwingScaling(limb, q, wing_angle_rad).diagonal();
  SwingTorque out;
  out.f_B_n = gains.kp.cwiseProduct(m_diag).cwiseProduct(ref.p_m - x) +
              gains.kd_nspm.cwiseProduct(ref.v_mps - xd);
  out.ff_status = dynamics_.FeedForwardTorque(limb, q, qd, ref.a_mps2, g_B, &out.tau_ff_nm, wing_angle_rad);
  out.tau_nm = J.transpose() * out.f_B_n + out.tau_ff_nm;
  return out;
}

}  // namespace alphred
