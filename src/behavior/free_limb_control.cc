#include "behavior/free_limb_control.h"

namespace alphred {

FreeLimbController::FreeLimbController(const RobotModel& params) : swing_(params) {}

FreeLimbTorque FreeLimbController::Compute(int limb, const Vec3& q, const Vec3& qd, const FreeLimbTarget& target,
                                           const FreeLimbGains& gains, const Vec3& g_B) const {
  FreeLimbTorque out;
  const LegKinematics& kin = swing_.dynamics().kinematics();
  const Mat3 J = kin.Jacobian(limb, q);
  if (!target.force_axis) {
    const SwingTorque s = swing_.Compute(limb, q, qd, target.position, gains.position, g_B);
    out.tau_nm = s.tau_nm;
    out.f_B_n = s.f_B_n;
    return out;
  }
  const Vec3 n = target.n_B.normalized();
  const Mat3 P = Mat3::Identity() - n * n.transpose();   // the position-controlled plane
  FootTargetB ref = target.position;
  ref.a_mps2 = P * ref.a_mps2;
  const SwingTorque s = swing_.Compute(limb, q, qd, ref, gains.position, g_B);
  const Vec3 xd = J * qd;
  const Vec3 f = P * s.f_B_n + n * (target.force_n - gains.kn_nspm * n.dot(xd));
  out.tau_nm = J.transpose() * f + s.tau_ff_nm;
  out.f_B_n = f;
  return out;
}

}  // namespace alphred
