// Cycloidal swing-foot trajectory, D (4.1)-(4.4), with analytic derivatives.
//
// The foot moves from p_initial to p_final in T_swing seconds. With elapsed time
// tau = T_swing - T (D's T is the remaining time) the cycloid angle is
//   s = 2 pi tau / T_swing                                             D (4.1)
//   Delta p = p_final - p_initial                                      D (4.2)
//   p^xy(s) = p_initial^xy + Delta p^xy (s - sin s) / (2 pi)           D (4.3)
//   p^z(s)  = p_initial^z + H (1 - cos s) / 2                 s <  pi  D (4.4)
//             p_final^z + (p^z(pi) - p_final^z) (1 - cos s) / 2  s >= pi
//   H = max(Delta p_z + h_step, h_step),  p^z(pi) = p_initial^z + H:
// the apex is h_step above the higher of the two end points. Derivatives with sdot = 2 pi / T_swing:
//   v^xy = Delta p^xy (1 - cos s) / T_swing,   a^xy = Delta p^xy 2 pi sin s / T_swing^2,
//   v^z  = A sin s sdot / 2,                   a^z  = A cos s sdot^2 / 2,
// A = H before the apex and p^z(pi) - p_final^z after. Position and velocity are continuous
// (velocity is zero at both ends and at the apex); the vertical acceleration jumps at s = pi
// from -H sdot^2/2 to -(H - Delta p_z) sdot^2/2 unless Delta p_z = 0.
//
// The trajectory is frame-agnostic as long as z is vertical: the limb state machine plans it
// in the world frame W (metres, m/s, m/s^2) between the liftoff point and the foothold.
// Outside [0, T_swing] the foot rests at the nearer end point. Evaluate allocates nothing.
#pragma once

#include "core/types.h"

namespace alphred {

struct SwingSample {
  Vec3 p_m = Vec3::Zero();
  Vec3 v_mps = Vec3::Zero();
  Vec3 a_mps2 = Vec3::Zero();
};

struct SwingTrajectory {
  Vec3 p_initial_m = Vec3::Zero();
  Vec3 p_final_m = Vec3::Zero();
  double duration_s = 0.25;      // T_swing > 0 (ALPHRED_CHECK)
  double step_height_m = 0.08;   // h_step

  // At elapsed time tau_s = T_swing - T since liftoff.
  SwingSample Evaluate(double tau_s) const;
  // H of D (4.4).
  double ApexRise() const;
};

}  // namespace alphred
