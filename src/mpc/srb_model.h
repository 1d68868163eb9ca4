// The single-rigid-body model of the MPC, D 4.3.1-4.3.2, in continuous time.
//
// State (13, D (4.25)): x = [Theta; p_W; w_W; v_W; g] with
//   Theta = (roll phi, pitch theta, yaw psi), Z-Y-X Euler angles, R_WB = Rz Ry Rx (D (4.20));
//   p_W   CoM position in the world (m);  w_W angular velocity in the world (rad/s);
//   v_W   CoM velocity in the world (m/s);  g = 9.81 m/s^2, a constant state that makes
//   gravity part of the linear model (so the discrete model has no separate affine term
//   without swing legs).
// Inputs: the ground reaction forces f_W,i (N, world, acting on the robot) of the stance
// feet only, 3 per stance foot in limb order: swing feet have no force variable at all
// (issue 3: dropped, not bounded to zero), so nu = 3 * (number of stance feet).
//
// Linearized dynamics about the average planned yaw psi_bar (D 4.3.3), roll = pitch = 0:
//   d/dt Theta = Rz(psi_bar)^T w_W                        (D (4.24))
//   d/dt p_W   = v_W
//   d/dt w_W   = I_W^-1 sum_i [d_i]x f_i  + I_W^-1 M_sw    (D (4.19), (4.28))
//   d/dt v_W   = sum_i f_i / m - g e_z    + F_sw / m       (D (4.17), (4.28))
//   d/dt g     = 0
// with I_W = Rz(psi_bar) I_B Rz(psi_bar)^T (body inertia turned to the world, the yaw-only
// approximation), d_i = p_WF,i - p_WC the foot relative to the planned CoM, and F_sw, M_sw
// the predicted swing-leg force and moment on the body (D (4.26)-(4.27), see below), a known
// affine term: the last column of D (4.28)'s B_ext multiplying the constant input 1.
//
// Everything here is fixed-size: no heap allocation, no exceptions.
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/types.h"
#include "model/leg_dynamics.h"
#include "mpc/mpc_config.h"

namespace alphred::mpc {

inline constexpr int kNx = 13;
inline constexpr int kMaxNu = 3 * kNumLimbs;
// Offsets into the state vector.
inline constexpr int kTheta = 0;
inline constexpr int kPos = 3;
inline constexpr int kOmega = 6;
inline constexpr int kVel = 9;
inline constexpr int kGrav = 12;

using StateVec = Eigen::Matrix<double, kNx, 1>;
using StateMat = Eigen::Matrix<double, kNx, kNx>;
// nx x nu, nu = 3 * stance count <= 12.
using InputMat = Eigen::Matrix<double, kNx, Eigen::Dynamic, 0, kNx, kMaxNu>;
// nu = 3 * stance count <= 12: the stance feet's forces, 3 per foot in limb order.
using InputVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxNu, 1>;
using ContactArray = std::array<bool, kNumLimbs>;

// Rz(psi): rotation about the world z axis.
Mat3 RotZ(double yaw_rad);
// [a]x: the cross-product matrix, [a]x b = a x b.
Mat3 Skew(const Vec3& a);
// R_WB = Rz(yaw) Ry(pitch) Rx(roll) (D (4.20)) from Theta = (roll, pitch, yaw).
Mat3 RotationFromEuler(const Vec3& theta_rad);
int StanceCount(const ContactArray& stance);

// Physical parameters of the rigid body (from MpcConfig, which has them from the robot model,
// or per request from MpcInput::body when a payload changes them at run time).
// I_B = [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] about the CoM, body axes (kg m^2):
// the robot alone is diagonal; a package off the body's axes adds products of inertia.
struct SrbParams {
  double mass_kg = 0.0;
  Vec3 inertia_kgm2 = Vec3::Zero();            // diagonal (Ixx, Iyy, Izz)
  double gravity_mps2 = kGravity;
  Vec3 inertia_products_kgm2 = Vec3::Zero();   // (Ixy, Ixz, Iyz); zero for the robot alone

  // The full symmetric I_B.
  Mat3 InertiaMatrix() const;
};

// A rigid body the MPC can be handed at run time (MpcStance::SetBody): mass and inertia about
// its own CoM (SrbParams; its gravity is ignored, the config's is used) and that CoM in the
// body frame, p_BC_m, from the body origin. The robot alone is the config's body with
// p_BC_m = 0: the MPC's convention that the body origin stands for the CoM.
struct SrbBody {
  SrbParams params;
  Vec3 p_BC_m = Vec3::Zero();
};

// True when the body can be used: finite, mass > 0, I_B symmetric positive definite (its
// leading principal minors positive) and p_BC_m finite. No allocation.
bool IsValidSrbBody(const SrbBody& body);

// What is constant over one horizon once psi_bar is chosen.
struct SrbLinearization {
  double yaw_rad = 0.0;           // psi_bar
  Mat3 Rz_T = Mat3::Identity();   // Rz(psi_bar)^T, D (4.24)
  Mat3 I_W_inv = Mat3::Identity();// (Rz I_B Rz^T)^-1 = Rz I_B^-1 Rz^T
  double inv_mass = 1.0;
};
SrbLinearization Linearize(const SrbParams& params, double yaw_bar_rad);

// A_c of D (4.25) (13 x 13). Nonzero blocks only: Theta <- w (Rz^T), p <- v (I),
// v_z <- g (-1). It is nilpotent: A_c^2 has only the p_z <- g entry (-1), A_c^3 = 0.
StateMat ContinuousA(const SrbLinearization& lin);

// B_c of D (4.25) for the stance feet (13 x 3 n_stance): rows w: I_W^-1 [d_i]x, rows v: I/m.
// p_WC is the planned CoM, p_WF the feet (only stance entries are read).
void ContinuousB(const SrbLinearization& lin, const Vec3& p_WC, const ContactArray& stance,
                 const LimbArray3& p_WF, InputMat* B_c);

// The predicted effect of one swing leg on the body (D 4.3.2), world frame.
//
// D (4.26)-(4.27) print F = -J^-T tau_ff and M = -tau_ff; the latter adds joint torques to
// a body moment, and the former includes the leg's weight (G in tau_ff), which the single
// rigid body already carries in m g (m is the whole robot). SwingReaction::kFootForce (the
// default) uses instead the equivalent foot force
//     f_B = -J^-T (tau_ff - G) = -J^-T (H J^-1 (xdd_B - Jdot qd) + C qd)        (*)
// acting on the body at the foot point p_WF, so its moment about the CoM is d x f. For a
// point mass m_f at the foot on massless links (*) is exactly -m_f xdd: the reaction of
// accelerating the foot, and the moment is that of the foot's angular momentum change.
// SwingReaction::kHipWrench (issue 17) is the exact reaction of the limb with its hip fixed
// in B (the swing model of D 4.1.2): the negated wrench the body applies at the hip h to give
// the links their planned motion without gravity (LegDynamics::MotionHipWrench, RNEA),
//     f_B = -dP_leg/dt,   m_B = -dL_leg,h/dt   (linear momentum; angular about h)    (**)
// acting at the hip p_WH, moment (p_WH - p_WC) x f + m. ALPHRED-2's limbs carry most of
// their mass near the hip, where (*) puts it at the foot (docs/performance.md, "1 kHz").
struct SwingLegPrediction {
  bool valid = false;          // false: this leg adds nothing at this stage
  Vec3 p_WF = Vec3::Zero();    // the point where f_W acts (m): the hip (PredictSwingLeg), the foot (point mass)
  Vec3 a_WF = Vec3::Zero();    // planned foot acceleration relative to the body, in W (m/s^2)
  Vec3 f_W = Vec3::Zero();     // force of the leg on the body (N)
  Vec3 m_W = Vec3::Zero();     // pure couple on the body (N m); 0 for the point mass
};

// (*) or (**) from the leg dynamics: joint state q, qd (rad, rad/s) planned for this stage,
// planned foot acceleration xdd_B relative to the body in B (m/s^2) (qdd = J^-1 (xdd_B -
// Jdot qd), D (4.9)), body attitude R_WB, planned foot position p_WF ((**): the hip is p_WF
// carried back by R_WB (h - p_BF(q))). When J is singular (|det J| < kMinJacobianDet) it
// falls back to the point mass `fallback_mass_kg` at the foot. No allocation.
SwingLegPrediction PredictSwingLeg(const LegDynamics& dynamics, int limb, const Vec3& q,
                                   const Vec3& qd, const Vec3& xdd_B, const Mat3& R_WB,
                                   const Vec3& p_WF, double fallback_mass_kg,
                                   SwingReaction reaction = SwingReaction::kFootForce);
// (**) alone (PredictSwingLeg with kHipWrench).
SwingLegPrediction PredictSwingLegHipWrench(const LegDynamics& dynamics, int limb, const Vec3& q, const Vec3& qd,
                                            const Vec3& xdd_B, const Mat3& R_WB, const Vec3& p_WF,
                                            double fallback_mass_kg);

// Point-mass fallback: f_W = -m a_WF, for a planner that has foot trajectories but no joint
// states.
SwingLegPrediction PredictSwingLegPointMass(double mass_kg, const Vec3& p_WF, const Vec3& a_WF);

// The affine column of D (4.28): c = [0; 0; I_W^-1 M_sw; F_sw / m; 0] summed over the legs
// that swing at this stage (stance[i] false) with a valid prediction; moments about p_WC.
StateVec SwingAffineTerm(const SrbLinearization& lin, const Vec3& p_WC, const ContactArray& stance,
                         const std::array<SwingLegPrediction, kNumLimbs>& swing);

// The stance forces that cancel this stage's predicted swing wrench (issue 17), the
// least-norm ones, since D (4.57) weighs forces by alpha |f|^2:
//     f_sw = -W^T (W W^T + eps I)^-1 [F_sw; M_sw],   W = [I ... I; [d_1]x ... [d_n]x]
// with d_j = p_WF_j - p_WC for the stance feet (n = stance count, f_sw 3n, limb order) and
// F_sw, M_sw the sums of SwingAffineTerm (moments about p_WC). eps = 1e-9 tr(W W^T) / 6
// keeps the solve defined where the feet cannot make a wrench (two feet: no moment about
// the line through them), and that part of the swing wrench is left uncancelled. Zero
// with no stance foot or no valid swing prediction. No allocation.
//
// Why (docs/performance.md, "Issue 17, fifth pass"): the input cost alpha |f|^2 also
// charges the forces that only undo the predicted swing wrench, so the optimum undoes 3/4 of
// this stage's swing moment and a third of the next stage's in advance: the commanded stance
// yaw moment leads the swing moment by about 12 ms, and more so the more often the MPC is
// re-solved. With mpc.swing_force_reference (off by default) FormulateDirect charges
// alpha |f - f_sw|^2 instead (r = -alpha f_sw).
InputVec SwingCancellingForces(const Vec3& p_WC, const ContactArray& stance, const LimbArray3& p_WF,
                               const std::array<SwingLegPrediction, kNumLimbs>& swing);

// A closed-loop plant for checks without MuJoCo: advances x by T under the world-frame forces
// f_W of the stance feet at p_WF (swing entries ignored) with the model re-linearized at x's
// own yaw and CoM, exactly discretized (discretization.h). Massless legs. No allocation.
StateVec SrbStep(const SrbParams& params, const StateVec& x, const ContactArray& stance,
                 const LimbArray3& p_WF, const LimbArray3& f_W, double T);

}  // namespace alphred::mpc
