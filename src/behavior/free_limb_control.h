// Hybrid force-position control of a free limb's foot through J^T (tripod mode's pressing
// limb, D 2.1; the structure of D 5.2's pseudo force-position control, here in torque mode):
// along the unit direction n_B (body frame) the foot pushes on a surface with the commanded
// force F (N); in the plane normal to n_B it tracks a position by D (4.5):
//   e   = K_p M (x_ref - x) + K_d (xd_ref - xd)              D (4.5), M = diag(H(q))
//   f_B = (I - n n^T) e + n (F - k_n n^T xd)                  force along n, position across it
//   tau = J^T f_B + tau_ff,   tau_ff of D (4.10) with xdd_ref projected onto the plane
// x = p_BF(q), xd = J qd (the foot-sphere centre and its velocity relative to the body, B).
// k_n (N s/m) damps the foot along n so the force settles without ringing when the foot
// lands on the surface; once the foot rests on it n^T xd = 0 and the surface receives F: at
// rest the foot's force on the surface is J^{-T} (tau - G) = f_B (the static balance of a
// limb whose hip is held, leg_dynamics.h), the test's closed form and MuJoCo's check.
// Without a force axis (force_axis false) it is D (4.5) alone: the swing law.
// Compute() allocates nothing and throws nothing.
#pragma once

#include "control/swing_control.h"
#include "core/types.h"
#include "model/robot_model.h"

namespace alphred {

struct FreeLimbGains {
  SwingGains position;           // D (4.5) across the force axis (and on all axes without one)
  double kn_nspm = 20.0;         // damping along the force axis
};

struct FreeLimbTarget {
  FootTargetB position;          // body frame
  bool force_axis = false;       // push along n_B with force_n
  Vec3 n_B = Vec3::UnitX();      // unit direction of the foot's push on the surface, B
  double force_n = 0.0;          // >= 0
};

struct FreeLimbTorque {
  Vec3 tau_nm = Vec3::Zero();    // joint side, (hip yaw, hip pitch, knee)
  Vec3 f_B_n = Vec3::Zero();     // the Cartesian force J^{-T} (tau - tau_ff) the law asks for
};

class FreeLimbController {
 public:
  explicit FreeLimbController(const RobotModel& params);
  FreeLimbController(RobotModel&&) = delete;   // keeps a reference to the model

  FreeLimbTorque Compute(int limb, const Vec3& q, const Vec3& qd, const FreeLimbTarget& target,
                         const FreeLimbGains& gains, const Vec3& g_B) const;

  const LegDynamics& dynamics() const { return swing_.dynamics(); }

 private:
  SwingController swing_;
};

}  // namespace alphred
