// Fixed-base rigid-body dynamics of one ALPHRED-2 limb, D (4.6):
//   tau = H(q) qdd + C(q, qd) qd + G(q),
// our own recursive Newton-Euler pass over the limb's links (not MuJoCo's): yaw link, femur,
// and the tibia with its two wings (on the limbs that carry them, Wings::On) rigidly attached
// at the wing angle w (0 = stowed along the tibia; wing a turned by +w about the tibia's z,
// wing b by -w, as in the MJCF). The hip is
// taken as fixed in the body B, which is exact for a body at rest (zero base velocity and
// acceleration) and is the swing-leg model of D 4.1.2.
//
// Units and frames: q (rad), qd (rad/s), qdd (rad/s^2), tau (N m) are joint-side values in
// the order (hip yaw, hip pitch, knee) of leg_kinematics.h (use MotorToJointTorques for
// the belt, robot_model.h). H (kg m^2) includes each joint's armature on its diagonal,
// as MuJoCo's qM does. Gravity g_B (m/s^2) is expressed in the body frame, so the body's
// attitude enters as g_B = R_WB^T (0, 0, -9.81) (GravityInBody). Joint damping is a passive
// force and is not part of C qd + G.
//
// Evaluation functions are fixed-size, allocate nothing and throw nothing.
#pragma once

#include <array>

#include "core/types.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred {

struct LegDynamicsTerms {
  Mat3 H = Mat3::Zero();     // mass matrix incl. armature, kg m^2
  Vec3 Cqd = Vec3::Zero();   // Coriolis and centrifugal torques C(q, qd) qd, N m
  Vec3 G = Vec3::Zero();     // gravity torques, N m (the torque that holds the limb still)
};

enum class FeedForwardStatus {
  kOk,
  kSingularJacobian,   // |det J| below kMinJacobianDet: tau_ff = C qd + G only
};

// g_B = R_WB^T (0, 0, -kGravity): gravity in the body frame for a body attitude R_WB.
Vec3 GravityInBody(const Mat3& R_WB);

class LegDynamics {
 public:
  // |det J| (m^3) below which (4.9) is not used: at the ALPHRED-2 scale |det J| is about
  // l1 l2 |rho| sin(q3) ~ 1e-2 m^3 in normal stance, so 1e-6 is deep in the singularity.
  static constexpr double kMinJacobianDet = 1e-6;

  // Keeps a reference to `params`' kinematics: the model must outlive it.
  explicit LegDynamics(const RobotModel& params);
  explicit LegDynamics(RobotModel&&) = delete;

  // Inverse dynamics by recursive Newton-Euler: H qdd + C qd + G (armature included).
  Vec3 InverseDynamics(int limb, const Vec3& q, const Vec3& qd, const Vec3& qdd, const Vec3& g_B,
                       double wing_angle_rad = 0.0) const;
  // H(q) of limb `limb`: column j is InverseDynamics with qdd = e_j, qd = 0, no gravity.
  Mat3 MassMatrix(int limb, const Vec3& q, double wing_angle_rad = 0.0) const;
  // C(q, qd) qd: InverseDynamics with qdd = 0 and no gravity.
  Vec3 CoriolisTimesQd(int limb, const Vec3& q, const Vec3& qd, double wing_angle_rad = 0.0) const;
  // The same for a limb carrying wings (the biped stance pair's), whichever limb it is.
  Mat3 MassMatrix(const Vec3& q, double wing_angle_rad = 0.0) const;
  Vec3 CoriolisTimesQd(const Vec3& q, const Vec3& qd, double wing_angle_rad = 0.0) const;
  // G(q) for gravity g_B in the body frame.
  Vec3 Gravity(int limb, const Vec3& q, const Vec3& g_B, double wing_angle_rad = 0.0) const;
  LegDynamicsTerms Terms(int limb, const Vec3& q, const Vec3& qd, const Vec3& g_B,
                         double wing_angle_rad = 0.0) const;

  // D (4.10): tau_ff = H J^{-1} (xdd_ref_B - Jdot qd) + C qd + G, with J, Jdot the body-frame
  // foot Jacobian of LegKinematics and xdd_ref_B the desired foot acceleration in B (m/s^2).
  FeedForwardStatus FeedForwardTorque(int limb, const Vec3& q, const Vec3& qd, const Vec3& xdd_ref_B,
                                      const Vec3& g_B, Vec3* tau_ff, double wing_angle_rad = 0.0) const;

  // The wrench the body exerts on the limb at the hip (the limb frame's origin h_limb) to
  // move it with (q, qd, qdd) and no gravity, body frame: f_B (N) and the moment n_B (N m)
  // about h_limb, the first RNEA link's transmitted force. Equal to the rate of change of the
  // limb's linear momentum, and of its angular momentum about h_limb (hip fixed in B). The
  // limb's reaction on the body is its negative. Armature (rotor) torques are not part of it.
  struct HipWrench {
    Vec3 f_B_n = Vec3::Zero();
    Vec3 n_B_nm = Vec3::Zero();
  };
  HipWrench MotionHipWrench(int limb, const Vec3& q, const Vec3& qd, const Vec3& qdd,
                            double wing_angle_rad = 0.0) const;

  // D (4.5) M: diag(H(q)), scales the swing stiffness K_p so it is the same in every pose.
  Mat3 SwingScaling(int limb, const Vec3& q, double wing_angle_rad = 0.0) const;
  Mat3 SwingScaling(const Vec3& q, double wing_angle_rad = 0.0) const;   // a winged limb's

  const LegKinematics& kinematics() const { return kin_; }

 private:
  struct Link {
    double mass = 0.0;
    Vec3 com = Vec3::Zero();     // in the link frame
    Mat3 I_com = Mat3::Zero();   // about the CoM, link-frame axes
  };
  // The tibia, foot and both wings (with_wings) as one rigid body in the tibia frame.
  Link TibiaComposite(bool with_wings, double wing_angle_rad) const;
  bool Winged(int limb) const { return winged_[limb]; }
  // RNEA in limb-frame coordinates; a_base_L = -g_L models gravity (the usual trick).
  // With `hip` set, also the force and moment (about the limb origin, limb frame) that the
  // base transmits to the first link.
  Vec3 Rnea(const Vec3& q, const Vec3& qd, const Vec3& qdd, const Vec3& a_base_L,
            const Link& tibia, HipWrench* hip = nullptr) const;

  const LegKinematics& kin_;   // the model's
  double l0_, l1_, l2_;
  double armature_;
  Link yaw_, femur_, tibia_, wing_;
  std::array<bool, kNumLimbs> winged_{};
};

}  // namespace alphred
