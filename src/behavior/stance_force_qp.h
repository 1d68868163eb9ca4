// Stance force distribution: the ground forces f_i (world frame, N) of the feet in stance
// that produce a desired wrench on the whole robot about its centre of mass C, inside the
// friction pyramid, as a small QP (the balance QP of quasi-static stances; the MPC of D 4.3
// with one stage and no dynamics):
//   min_f  1/2 (A f - w)' S (A f - w) + 1/2 alpha |f|^2
//   s.t.   |n_k . f_xy| <= cos(pi/8) mu f_z,  k = 0..3            (an octagonal pyramid
//          n_k at 0, 45, 90, 135 degrees: D (4.36)'s pyramid with four more faces, inscribed
//          in the cone |f_xy| <= mu f_z, so no force leaves MuJoCo's elliptic cone)
//          f_min,i <= f_z <= f_max,i                           (D Table 4.1: [10, 200] N)
//   A = [ I_3      ...  I_3      ]     w = [ F_des ]   r_i = p_WFi - p_WC (m)
//       [ [r_1]x   ...  [r_n]x   ],        [ T_des ]
// F_des (N) and T_des (N m, about C) are what the stance feet must supply: the body's
// desired m (a_des + g ez) and I wdot_des minus the known external wrench (a pressing free
// limb's reaction, behavior/tripod_mode.h). A foot being unloaded or loaded gets its own
// f_max,i (ramped) and f_min,i = 0. Flat ground: the pyramid's normal is world z.
// The QP runs on our dense interior-point solver (qp/dense_solver.h), built once; Solve()
// allocates nothing and never returns a non-finite force.
#pragma once

#include <array>
#include <memory>

#include "core/types.h"
#include "qp/dense_qp.h"
#include "qp/dense_solver.h"

namespace alphred {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct StanceForceConfig {
  // The ground friction the forces are kept inside (the robot cannot measure it: an
  // assumption, with a margin below the scenario default of 1.0). D Table 4.1 gives 0.4 for
  // the MPC's trot; a tripod pressing 60 N sideways on 172 N of weight needs 0.35 on average
  // for the push alone and more on the foot the push's moment unloads, so 0.6. A press
  // beyond what the pyramid balances is cut to what it does (behavior/tripod_mode.h); on a
  // ground below 0.6 the feet may slide (docs/modes.md "Tripod" has the hold rates).
  double mu = 0.6;
  double fz_min_n = 10.0;    // D Table 4.1
  double fz_max_n = 200.0;   // D Table 4.1
  // S: force rows (1/N^2) and moment rows (1/(N m)^2). The moment rows weigh more: a
  // tripod tips on an unbalanced moment before it drifts on an unbalanced force.
  double force_weight = 1.0;
  double moment_weight = 10.0;
  double alpha = 1e-4;       // regularizes the distribution (H positive definite)
};

// Per foot: in stance (its force is a variable), and its normal-force bounds.
struct StanceFoot {
  bool stance = false;
  Vec3 r_W_m = Vec3::Zero();   // p_WF - p_WC
  double fz_min_n = 0.0;
  double fz_max_n = 0.0;
};

struct StanceForceResult {
  LimbArray3 f_W_n = ZeroLimbArray3();          // 0 for feet not in stance
  bool ok = false;             // the QP converged; else f is the unconstrained least-squares clamped into bounds
  Vec6 wrench_error = Vec6::Zero();   // A f - w
};

class StanceForceQp {
 public:
  explicit StanceForceQp(const StanceForceConfig& config = {});
  ~StanceForceQp();
  StanceForceQp(const StanceForceQp&) = delete;
  StanceForceQp& operator=(const StanceForceQp&) = delete;

  const StanceForceConfig& config() const { return config_; }
  // wrench_W = (F_des, T_des). No allocation.
  StanceForceResult Solve(const std::array<StanceFoot, kNumLimbs>& feet, const Vec6& wrench_W);

 private:
  StanceForceConfig config_;
  std::unique_ptr<qp::DenseQp> qp_;
  std::unique_ptr<qp::DenseSolution> sol_;
  qp::DenseQpSolver solver_;
};

}  // namespace alphred
