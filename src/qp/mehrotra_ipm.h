// Internal: Mehrotra predictor-corrector interior-point method shared by the Riccati and the
// dense backend. Not part of the public API.
//
// Both backends see the QP in the input space only: the dynamics D (4.62) are eliminated
// (x = x(u) by simulation), so the problem is
//   min F(u)   s.t.   G u + s = h,  s >= 0,
// with F convex quadratic and G made of the bound rows (+-e_i) and the D rows. Only inputs
// are constrained (issue 3), so this loses nothing, keeps every iterate dynamically feasible
// and leaves a single positive definite Newton system per step,
//   (hess F + G' W G) du = -rhs,   W = diag(lam / s),
// which the stagewise backend solves by a Riccati recursion and the dense one by Cholesky.
//
// A System provides:
//   int n() const; int m() const; const IpmVector& h() const;
//   void Gu(const IpmVector& u, IpmVector& out) const;        // out = G u       (size m)
//   void AddGtv(const IpmVector& v, IpmVector& out) const;    // out += G' v     (size n)
//   void Gradient(const IpmVector& u, IpmVector& out);        // out = grad F(u) (size n)
//   bool Factorize(const IpmVector& w);                       // hess F + G' diag(w) G
//   void Solve(const IpmVector& rhs, IpmVector& du) const;    // du = -(...)^{-1} rhs
// Gradient() may cache the trajectory at u: the driver's last call is at the returned u.
#pragma once

#include <algorithm>
#include <cmath>

#include "qp/qp_types.h"
#include "qp/stagewise_qp.h"

namespace alphred::qp::internal {

// Rows: dense bounds (2 x 240) plus two-sided dense rows (2 x 480); stagewise: per stage 24
// bound rows plus 24 D rows, 960 in all.
// Complementarity target mu <= kMuFactor * tolerance^2 (1e-12 at the default tolerance).
inline constexpr double kMuFactor = 1e6;
// Cold start (units of the rows: N for forces). Tuned on random MPC-like problems
// (random_qp.h): against s = max(h - G u, 1), lam = 1 they save ~25 % of the iterations
// (qp_bench: 7.9 -> 5.8 at disturbance 0.3, 12.7 -> 9.9 at 1.0, N = 10).
inline constexpr double kInitSlack = 1.0;
inline constexpr double kInitMu = 0.01;
inline constexpr int kMaxIpmSize = 2 * kMaxDenseVars + 2 * kMaxDenseRows;
using IpmVector = CappedVector<kMaxIpmSize>;

struct IpmState {
  IpmVector u, s, lam;   // iterate; kept between solves for the warm start
  int m_prev = -1;       // row count of the previous solve, -1: none
  IpmVector grad, rd, rp, gu, du, ds, dlam, w, rc, tmp_m, rhs, tmp_n;
};

struct IpmOutcome {
  QpStatus status = QpStatus::kNumericalFailure;
  int iterations = 0;
  double primal = 0.0;            // max(G u - h)_+ at the returned u
  double dual = 0.0;              // |grad F + G' lam|_inf
  double complementarity = 0.0;   // max |s_i lam_i|
};

// Largest alpha in (0, 1] with v + alpha dv >= 0.
inline double MaxStep(const IpmVector& v, const IpmVector& dv) {
  double a = 1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (dv[i] < 0.0) a = std::min(a, -v[i] / dv[i]);
  }
  return a;
}

inline bool Finite(const IpmVector& v) { return v.allFinite(); }

template <class System>
IpmOutcome SolveIpm(System& sys, const QpSolverOptions& opt, IpmState& st) {
  const int n = sys.n(), m = sys.m();
  const IpmVector& h = sys.h();
  const double tol = opt.tolerance;
  IpmOutcome out;

  // Unconstrained minimizer: one Newton step from u = 0 (F is quadratic).
  st.u.setZero(n);
  sys.Gradient(st.u, st.grad);
  st.w.setZero(m);
  if (!sys.Factorize(st.w)) return out;
  sys.Solve(st.grad, st.du);
  st.u = st.du;
  if (!Finite(st.u)) return out;
  sys.Gu(st.u, st.gu);
  const double violation = m > 0 ? (st.gu - h).maxCoeff() : 0.0;
  if (m == 0 || (opt.try_unconstrained_first && violation <= tol)) {
    // Optimal: feasible and stationary with lam = 0 (convexity).
    sys.Gradient(st.u, st.grad);
    st.lam.setZero(m);
    st.s = (h - st.gu).cwiseMax(0.0);
    out.status = Finite(st.grad) ? QpStatus::kConverged : QpStatus::kNumericalFailure;
    out.primal = std::max(violation, 0.0);
    out.dual = n > 0 ? st.grad.cwiseAbs().maxCoeff() : 0.0;
    st.m_prev = -1;   // lam = 0 is no useful warm start
    return out;
  }

  // Starting point: u from the unconstrained solution; slacks and multipliers either from
  // the previous solve (pushed off the boundary so the iteration can move) or unit-sized.
  if (opt.warm_start && st.m_prev == m) {
    st.s = st.s.cwiseMax(1e-2);
    st.lam = st.lam.cwiseMax(1e-2);
  } else {
    // Rows the unconstrained minimizer satisfies keep their slack, violated ones start at
    // kInitSlack; lam = kInitMu / s puts every row on the central path of mu = kInitMu.
    st.s = (h - st.gu).cwiseMax(kInitSlack);
    st.lam = st.s.cwiseInverse() * kInitMu;
  }

  for (int it = 0;; ++it) {
    sys.Gu(st.u, st.gu);
    st.rp = st.gu + st.s - h;
    sys.Gradient(st.u, st.grad);
    st.rd = st.grad;
    sys.AddGtv(st.lam, st.rd);
    const double mu = st.s.dot(st.lam) / m;
    if (!Finite(st.rd) || !Finite(st.rp) || !std::isfinite(mu)) {
      out.status = QpStatus::kNumericalFailure;
      out.iterations = it;
      return out;
    }
    const double grad_scale = std::max(1.0, n > 0 ? st.grad.cwiseAbs().maxCoeff() : 0.0);
    out.iterations = it;
    out.primal = std::max(0.0, (st.gu - h).maxCoeff());
    out.dual = n > 0 ? st.rd.cwiseAbs().maxCoeff() : 0.0;
    out.complementarity = (st.s.cwiseProduct(st.lam)).cwiseAbs().maxCoeff();
    const double rp_norm = st.rp.cwiseAbs().maxCoeff();
    // Complementarity far below the residual tolerance: on degenerate problems (a row active
    // with a zero multiplier, common at f_z = f_min) the iterate's error is ~sqrt(mu).
    const bool residuals_met = rp_norm <= tol && out.dual <= tol * grad_scale;
    if (residuals_met && mu <= kMuFactor * tol * tol) {
      out.status = QpStatus::kConverged;
      break;
    }

    // Farkas certificate: lam >= 0 with G' lam = 0 and h' lam < 0 proves G u <= h empty.
    // On infeasible problems the multipliers diverge along such a direction.
    const double lam_max = st.lam.maxCoeff();
    if (lam_max > 1e4) {
      st.tmp_n.setZero(n);
      sys.AddGtv(st.lam, st.tmp_n);
      const double gtl = n > 0 ? st.tmp_n.cwiseAbs().maxCoeff() / lam_max : 0.0;
      const double hl = h.dot(st.lam) / lam_max;
      if (hl < -1e-6 && gtl < 1e-3 * -hl) {
        out.status = QpStatus::kInfeasible;
        break;
      }
    }
    if (it == opt.max_iterations) {
      out.status = QpStatus::kMaxIterations;
      break;
    }

    st.w = st.lam.cwiseQuotient(st.s);
    if (!sys.Factorize(st.w)) {
      // Near the end lam/s spans ~1e16 and the Newton matrix can lose definiteness in
      // floating point; an iterate that already meets the residual and gap tolerances is
      // the answer, anything else is a failure.
      if (residuals_met && mu <= tol) {
        out.status = QpStatus::kConverged;
        break;
      }
      out.status = QpStatus::kNumericalFailure;
      return out;
    }
    // Newton step for complementarity target rc (s o lam + s o dlam + lam o ds = rc + s o lam):
    //   du from the reduced system, ds = -rp - G du, dlam = (rc - lam o ds) / s.
    auto newton = [&]() {
      st.tmp_m = (st.rc + st.lam.cwiseProduct(st.rp)).cwiseQuotient(st.s);
      st.rhs = st.rd;
      sys.AddGtv(st.tmp_m, st.rhs);
      sys.Solve(st.rhs, st.du);
      sys.Gu(st.du, st.tmp_m);
      st.ds = -st.rp - st.tmp_m;
      st.dlam = (st.rc - st.lam.cwiseProduct(st.ds)).cwiseQuotient(st.s);
    };
    // Predictor (affine scaling).
    st.rc = -st.s.cwiseProduct(st.lam);
    newton();
    const double a_aff = std::min(MaxStep(st.s, st.ds), MaxStep(st.lam, st.dlam));
    const double mu_aff =
        (st.s + a_aff * st.ds).dot(st.lam + a_aff * st.dlam) / m;
    const double sigma = std::clamp(std::pow(mu_aff / mu, 3), 0.0, 1.0);
    // Corrector: centering plus Mehrotra's second-order term.
    st.rc = (sigma * mu - st.s.array() * st.lam.array() - st.ds.array() * st.dlam.array())
                .matrix();
    newton();
    const double a_max = std::min(MaxStep(st.s, st.ds), MaxStep(st.lam, st.dlam));
    const double alpha = std::min(1.0, 0.995 * a_max);
    st.u += alpha * st.du;
    st.s += alpha * st.ds;
    st.lam += alpha * st.dlam;
  }
  st.m_prev = out.status == QpStatus::kConverged ? m : -1;
  return out;
}

}  // namespace alphred::qp::internal
