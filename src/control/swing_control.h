// Swing-leg force control, D (4.5) with the feed-forward of D (4.10):
//   tau = J^T ( K_p M (x_ref - x) + K_d (xd_ref - xd) ) + tau_ff,
//   M = diag(H(q))                               (LegDynamics::SwingScaling, D (4.5))
//   tau_ff = H J^{-1} (xdd_ref - Jdot qd) + C qd + G    (LegDynamics::FeedForwardTorque, D (4.10))
// x = p_BF(q), xd = J qd: the foot-sphere centre and its velocity relative to the body, in
// the body frame B (metres, m/s); J the body-frame foot Jacobian (m/rad). K_p and K_d are
// diagonal, per body axis. M scales the stiffness so that the same K_p gives the same
// closed-loop bandwidth in every pose: K_p M has units N/m when K_p is in N/(m kg m^2)
// (D's mixed-unit heuristic; the dimensionless reading is "1/s^2 per metre of lever").
// Joint torques tau (N m, joint side: MotorToJointTorques maps the belt) in the limb's order
// (hip yaw, hip pitch, knee). The dynamics take the hip as fixed in B (leg_dynamics.h).
//
// Swing targets are planned in the world frame W; FootTargetInBody converts them for a body
// at p_WB, R_WB moving with v_WB (world) and w_B (body), neglecting the body's linear and
// angular acceleration:
//   x_B  = R^T (p_W - p_WB),   xd_B = R^T (v_W - v_WB) - w_B x x_B,
//   xdd_B = R^T a_W - 2 w_B x xd_B - w_B x (w_B x x_B).
//
// Compute() allocates nothing and throws nothing.
#pragma once

#include "control/swing_trajectory.h"
#include "core/types.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"

namespace alphred {

struct SwingGains {
  // Tuning: kp sets the swing stiffness after scaling by diag(H) (~0.05-0.1 kg m^2 on
  // ALPHRED-2's hip joints), kd the damping in N s/m. Low impedance (touchdown, D 4.1.3)
  // uses a fraction of both.
  Vec3 kp = Vec3::Constant(8000.0);     // N/(m kg m^2), per body axis
  Vec3 kd_nspm = Vec3::Constant(40.0);  // N s/m, per body axis
};

// Desired foot motion relative to the body, body frame.
struct FootTargetB {
  Vec3 p_m = Vec3::Zero();
  Vec3 v_mps = Vec3::Zero();
  Vec3 a_mps2 = Vec3::Zero();
};

struct SwingTorque {
  Vec3 tau_nm = Vec3::Zero();      // joint torques of D (4.5)
  Vec3 tau_ff_nm = Vec3::Zero();   // the D (4.10) part of them
  Vec3 f_B_n = Vec3::Zero();       // the Cartesian feedback force K_p M e + K_d ed, body frame
  FeedForwardStatus ff_status = FeedForwardStatus::kOk;
};

FootTargetB FootTargetInBody(const SwingSample& target_W, const Vec3& p_WB_m, const Mat3& R_WB,
                             const Vec3& v_WB_mps, const Vec3& w_B_radps);

class SwingController {
 public:
  explicit SwingController(const RobotModel& params);
  SwingController(RobotModel&&) = delete;   // keeps a reference to the model

  // D (4.5) for limb `limb` at joint state (q rad, qd rad/s), gravity g_B in the body frame
  // (GravityInBody), wing angle in rad.
  SwingTorque Compute(int limb, const Vec3& q, const Vec3& qd, const FootTargetB& ref,
                      const SwingGains& gains, const Vec3& g_B, double wing_angle_rad = 0.0) const;

  const LegDynamics& dynamics() const { return dynamics_; }

 private:
  LegDynamics dynamics_;
};

}  // namespace alphred
