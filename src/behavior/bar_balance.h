// BarBalance: the balance QP of the biped mode and of its quasi-static transitions. It
// distributes the body wrench a PD law asks for over the support's contact points: a point
// foot is one point, a winged foot with its wings down is a line, taken as its two end
// points (the two ends of D 5.1's 24.5 cm bar), so the QP can put a moment on the bar by
// loading one end more than the other:
//
//   w_des = [ m (a_des + g e_z) ;  I_W alpha_des ]                      world frame, about c
//   a_des = Kp_p (c_ref - c) + Kd_p (v_ref - v)                         (CoM PD)
//   alpha_des = So3PdTorque's law / I (D (4.16), Kp_R, Kd_R)             (attitude PD)
//   min_f  |A f - w_des|^2_S + alpha |f|^2,   A = [ I ... I ; (p_k - c)^x ... ]   (D (4.36) form)
//   s.t.   |f_x|, |f_y| <= mu f_z,   f_z_min <= f_z <= f_z_max(limb)      (friction pyramid)
//
// Per limb f_z_max loads and unloads a foot smoothly (a transition lifts a foot only after
// its share has gone to the others). The foot's joints then carry the contact wrench:
//   tau_i = -J_v^T R_WB^T F_i - J_w^T R_WB^T M_i,  F_i = sum f_k,  M_i = sum (p_k - p_F) x f_k,
// with J_w = [z_L, y_yaw, y_yaw] the tibia's angular Jacobian (the bar's moment needs it).
// The free limbs' dynamics are not in the model: like D 4.3's swing legs without (4.26) they
// are disturbances the PD rejects. Solve() allocates nothing (the QP is preallocated).
#pragma once

#include <array>
#include <memory>

#include "core/types.h"
#include "model/robot_model.h"
#include "qp/dense_qp.h"
#include "qp/dense_solver.h"

namespace alphred {

inline constexpr int kMaxBalancePoints = 8;   // 4 feet x 2 bar ends

struct BalanceContact {
  int limb = -1;
  Vec3 p_W_m = Vec3::Zero();   // contact point on the ground, world
};

struct BalanceContacts {
  std::array<BalanceContact, kMaxBalancePoints> point{};
  int count = 0;
  // ALPHRED_CHECK on overflow.
  void Add(int limb, const Vec3& p_W_m);
  void Clear() { count = 0; }
};

// Gains and limits; tuned on the biped stance of alphred2 (its full mass on two bars), kept
// moderate so the same values hold the four-foot and three-foot stances of the transitions.
struct BarBalanceConfig {
  Vec3 kp_com = Vec3(40.0, 40.0, 150.0);     // 1/s^2
  Vec3 kd_com = Vec3(12.0, 12.0, 25.0);      // 1/s
  double kp_rot = 60.0;                      // 1/s^2 (per rad)
  double kd_rot = 12.0;                      // 1/s
  double mu = 0.3;                           // below D Table 4.1's 0.4: a margin on slip
  double fz_min_n = 0.5;                     // keeps loaded points loaded
  double fz_max_n = 200.0;                   // D Table 4.1's f in [10, 200] N, per limb
  double force_weight = 1e-3;                // alpha: spreads the load over the points
  Vec3 force_row_weight = Vec3(1.0, 1.0, 1.0);
  Vec3 moment_row_weight = Vec3(10.0, 10.0, 5.0);
};

struct BalanceTarget {
  Vec3 c_ref_W_m = Vec3::Zero();   // CoM
  Vec3 v_ref_W_mps = Vec3::Zero();
  Mat3 R_WD = Mat3::Identity();    // attitude
};

struct BalanceState {
  Vec3 c_W_m = Vec3::Zero();       // whole-robot CoM
  Vec3 v_W_mps = Vec3::Zero();     // its velocity (the body's)
  Mat3 R_WB = Mat3::Identity();
  Vec3 w_B_radps = Vec3::Zero();
};

struct BalanceResult {
  bool ok = false;                                    // the QP converged
  std::array<Vec3, kMaxBalancePoints> f_W_n{};        // ground force on each point
  std::array<Vec3, kNumLimbs> F_W_n{}, M_W_nm{};      // per foot, moment about its centre
};

class BarBalance {
 public:
  // Allocates the QP and its solver.
  BarBalance(const RobotModel& model, const BarBalanceConfig& config = {});

  // fz_max_n per limb scales config.fz_max_n (0..1: a foot being unloaded or loaded).
  // p_WF_m: foot-sphere centres (world), for the moments the legs carry.
  const BalanceResult& Solve(const BalanceState& x, const BalanceTarget& ref, const BalanceContacts& contacts,
                             const std::array<double, kNumLimbs>& load_fraction, const LimbArray3& p_WF_m);

  // tau (joint side, N m) that makes limb's foot push with the result's wrench: see above.
  Vec3 StanceTorque(int limb, const Vec3& q_rad, const Mat3& R_WB) const;

  const BarBalanceConfig& config() const { return config_; }
  const BalanceResult& result() const { return result_; }

 private:
  const RobotModel& model_;
  BarBalanceConfig config_;
  Mat3 inertia_B_;
  qp::DenseQp qp_;
  std::unique_ptr<qp::DenseQpSolver> solver_;
  qp::DenseSolution sol_;
  BalanceResult result_;
};

}  // namespace alphred
