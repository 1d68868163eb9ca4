// The CoM + footstep NLP of D 3.4.3 as plain functions (values, exact sparse first and second
// derivatives), for IPOPT (footstep_nlp.h) and for tests against finite differences.
//
// Variables, D (3.26), per segment k (of the shared SupportTimeline):
//   x[14k + 5d + j] = a_{k,d,j}   (axis d in {x, y}, tau^j, j = 0..4)
//   x[14k + 10 + f] = lambda_{k,f}   (f = 0..3)
// then, for every foot whose first step is free (alpha < 1), its foothold x-y (2 entries).
// The second and later steps are fixed to their targets (D 3.4.3.2), as are first steps with
// alpha = 1 (D (3.30)'s "this exact spot").
//
// Cost: theta_a sum_{k,d} a_{k,d,2:4}' G_k a_{k,d,2:4}              D (3.8), exact integral
//     + theta_l sum_k Delta_k sum_f (lambda_kf - lambda*_kf)^2       D (3.10)-(3.11)
//     + sum_free w(alpha) |p - p*|^2                                 D (3.30)
// Constraints (rows in this order):
//   initial state a_{0,d,0} = r0_d, a_{0,d,1} = v0_d                  D (3.12), 4 rows
//   continuity r_k(Delta) = a_{k+1,d,0}, r_k'(Delta) = a_{k+1,d,1}    D (3.13), 4 (N-1)
//   final state r_{N-1}(Delta) = rf, r'_{N-1}(Delta) = vf              D (3.12), 4 rows
//   dynamics r''(tau_c) - w_c (r(tau_c) - sum_f lambda_kf p_kf,d) = 0  D (3.14)/(3.16), 6 N
//   total load sum_f lambda_kf = 1 on supported segments              D (3.19)
//   kinematic box p_fd - r_d(boundary k) - v_fd in [-r_xy, r_xy]     D (3.17)
// and variable bounds 0 <= lambda_kf <= C_kf (D (3.18)). The dynamics rows are bilinear in
// (lambda, p) where p is free, so the Lagrangian's Hessian has, besides the constant cost
// blocks, the entries d^2/(d lambda_kf d p_fd) = sum_c mu_{k,c,d} w_c.
//
// Everything but Configure() is allocation-free.
#pragma once

#include <array>

#include "plan/com_plan.h"
#include "plan/plan_problem.h"
#include "plan/support_timeline.h"

namespace alphred::plan {

class FootstepNlpProblem {
 public:
  static constexpr int kVarsPerSegment = 14;

  // `problem` must pass ValidatePlanProblem().
  TimelineStatus Configure(const PlanProblem& problem);

  int n() const { return n_; }
  int m() const { return m_; }
  int nnz_jacobian() const { return nnz_jac_; }
  int nnz_hessian() const { return nnz_hess_; }
  const PlanProblem& problem() const { return pb_; }
  const SupportTimeline& timeline() const { return tl_; }
  // Index of foot f's free foothold x (y at +1), or -1 when its first step is fixed.
  int FootholdVar(int foot) const { return p_var_[foot]; }

  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const;
  double Objective(const double* x) const;
  void Gradient(const double* x, double* grad) const;
  void Constraints(const double* x, double* g) const;
  // Structure when rows/cols are given, values at x when values is; the same entry order.
  // Returns the number of entries.
  int Jacobian(const double* x, int* rows, int* cols, double* values) const;
  // Lower triangle of obj_factor * hess f + sum_i mult_i hess g_i.
  int Hessian(const double* x, double obj_factor, const double* mult, int* rows, int* cols,
              double* values) const;

  // D 3.3 started from 0.1 everywhere; we start on the straight line r0 -> rf with the
  // optimal loads and the targets.
  void ColdStart(double* x) const;
  // From a previous plan already expressed in this problem's frame and time (TransformPlan):
  // each segment's polynomial re-expanded from the previous plan at its start, the previous
  // loads where the contacts agree, the previous footholds where a step lands at the same time.
  void WarmStart(const ComPlan& previous, double* x) const;
  // Fills `plan` (coefficients, loads, optimized footholds; targets from the problem).
  void ToPlan(const double* x, ComPlan* plan) const;

 private:
  int A(int k, int d, int j) const { return kVarsPerSegment * k + 5 * d + j; }
  int L(int k, int f) const { return kVarsPerSegment * k + 10 + f; }
  // Foothold coordinate d of foot f on foothold index idx: x's entry or the fixed target.
  double FootXY(const double* x, int f, int idx, int d) const;
  int FootVar(int f, int idx) const { return idx == 1 ? p_var_[f] : -1; }

  struct KinRow {
    int k = 0, foot = 0, foothold = 0;
  };
  static constexpr int kMaxKinRows = kMaxPlanSegments * kNumLimbs;

  PlanProblem pb_;
  SupportTimeline tl_;
  int N_ = 0, n_ = 0, m_ = 0, nnz_jac_ = 0, nnz_hess_ = 0;
  std::array<int, kNumLimbs> p_var_{};
  std::array<double, kNumLimbs> p_weight_{};
  int cont_at_ = 0, term_at_ = 0, dyn_at_ = 0, sum_at_ = 0, kin_at_ = 0;
  std::array<int, kMaxPlanSegments> sum_row_{};   // -1 on flight segments
  int num_kin_ = 0;                               // each KinRow has 2 rows (x, y)
  std::array<KinRow, kMaxKinRows> kin_{};
  // Per segment: collocation rows B''(tau_c) - w_c B(tau_c), end basis, 2 theta_a G.
  std::array<std::array<Basis, 3>, kMaxPlanSegments> dyn_row_{};
  std::array<Basis, kMaxPlanSegments> end_b_{}, end_bd_{};
  std::array<Eigen::Matrix3d, kMaxPlanSegments> G2_{};
};

}  // namespace alphred::plan
