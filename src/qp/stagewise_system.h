// Internal: the stagewise problem in input space (dynamics eliminated) with its Riccati
// Newton step, shared by the Riccati interior-point backend and the active-set backend.
// Not part of the public API. See riccati_solver.h for the recursion.
#pragma once

#include <array>
#include <cmath>
#include <cstring>

#include "core/check.h"
#include "qp/mehrotra_ipm.h"

namespace alphred::qp::internal {



// A_k = I + N_k with N_k sparse: the MPC's A_d has 14 entries off the identity (Theta <- w,
// p <- v, g -> p_z, v_z), so every product with A_k costs a few column operations instead of
// a dense nx^3 (or nx^2) product. Entries are stored column by column.
struct OffIdentity {
  bool sparse = false;   // false: use the dense A
  int nnz = 0;
  std::array<int, kMaxNx * kMaxNx> row{}, col{};
  std::array<double, kMaxNx * kMaxNx> val{};
};

// H = L L' for the small H_uu (nu <= 12), unblocked. Eigen's LLT of a run-time size routes
// the triangular solves with a matrix right-hand side through its blocked GEMM kernels, whose
// setup costs more than the arithmetic at these sizes.
class SmallCholesky {
 public:
  // False when H is not (numerically) positive definite.
  bool Compute(const InputWeight& H) {
    const int n = static_cast<int>(H.rows());
    L_ = H;
    inv_diag_.resize(n);
    for (int j = 0; j < n; ++j) {
      double d = L_(j, j);
      for (int p = 0; p < j; ++p) d -= L_(j, p) * L_(j, p);
      if (!(d > 0.0)) return false;   // also catches NaN
      const double l = std::sqrt(d);
      L_(j, j) = l;
      inv_diag_[j] = 1.0 / l;
      for (int i = j + 1; i < n; ++i) {
        double v = L_(i, j);
        for (int p = 0; p < j; ++p) v -= L_(i, p) * L_(j, p);
        L_(i, j) = v * inv_diag_[j];
      }
    }
    return true;
  }
  // X <- L^{-1} X (X: nu rows, any columns).
  template <class M>
  void SolveL(M& X) const {
    const int n = static_cast<int>(L_.rows());
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      for (int i = 0; i < n; ++i) {
        double v = X(i, c);
        for (int p = 0; p < i; ++p) v -= L_(i, p) * X(p, c);
        X(i, c) = v * inv_diag_[i];
      }
    }
  }
  // X <- X L^{-T} (X: nu columns), i.e. X' <- L^{-1} X': column operations on X.
  template <class M>
  void SolveLtRight(M& X) const {
    const int n = static_cast<int>(L_.rows());
    for (int i = 0; i < n; ++i) {
      for (int p = 0; p < i; ++p) X.col(i) -= L_(i, p) * X.col(p);
      X.col(i) *= inv_diag_[i];
    }
  }
  // x <- L^{-T} x.
  template <class V>
  void SolveLt(V& x) const {
    const int n = static_cast<int>(L_.rows());
    for (int i = n - 1; i >= 0; --i) {
      double v = x[i];
      for (int p = i + 1; p < n; ++p) v -= L_(p, i) * x[p];
      x[i] = v * inv_diag_[i];
    }
  }

 private:
  InputWeight L_;         // lower triangle used
  InputVector inv_diag_;  // 1 / L_ii
};

// Dense products are cheaper per flop (vectorized, unrolled); sparse wins well below this.
constexpr int SparseLimit(int nx) { return nx * nx / 4; }

// Y += X N (X any matrix with nx columns; X must not alias Y).
template <class MX, class MY>
void AddTimesN(const OffIdentity& a, const MX& X, MY& Y) {
  for (int e = 0; e < a.nnz; ++e) Y.col(a.col[e]) += a.val[e] * X.col(a.row[e]);
}
// y = A x = x + N x.
template <class VX, class VY>
void ApplyA(const OffIdentity& a, const VX& x, VY& y) {
  y = x;
  for (int e = 0; e < a.nnz; ++e) y[a.row[e]] += a.val[e] * x[a.col[e]];
}
// y = A' x = x + N' x.
template <class VX, class VY>
void ApplyAT(const OffIdentity& a, const VX& x, VY& y) {
  y = x;
  for (int e = 0; e < a.nnz; ++e) y[a.col[e]] += a.val[e] * x[a.row[e]];
}

// The stagewise problem in input space for the interior-point driver (mehrotra_ipm.h).
// Rows of stage k, contiguous from row_begin[k]: finite lower bounds (-u_i <= -lbu_i),
// finite upper bounds (u_i <= ubu_i), then the D rows with finite d.
//
// NX is the state size at compile time (13, the MPC's) or Eigen::Dynamic for any other:
// with NX fixed, Eigen's small products are unrolled and vectorized along the columns, which
// makes the Riccati recursion several times faster than with run-time sizes.
template <int NX>
class StagewiseSystem {
 public:
  using MatX = Eigen::Matrix<double, NX, NX, 0, kMaxNx, kMaxNx>;
  using MatXU = Eigen::Matrix<double, NX, Eigen::Dynamic, 0, kMaxNx, kMaxNu>;
  using VecX = Eigen::Matrix<double, NX, 1, 0, kMaxNx, 1>;
  using MapX = Eigen::Map<const MatX>;
  using MapXU = Eigen::Map<const MatXU>;
  using MapVX = Eigen::Map<const VecX>;

  // Returns false when some lbu_i > ubu_i (infeasible without iterating). With
  // reuse_a_analysis, the stages' A are those of the previous Setup (the active-set method's
  // reduced problems within one solve): their comparison and analysis are skipped.
  bool Setup(const StagewiseQp& qp, bool reuse_a_analysis = false) {
    qp_ = &qp;
    N_ = qp.horizon;
    nx_ = qp.nx;
    ALPHRED_CHECK(NX == Eigen::Dynamic || NX == nx_, "state size differs from the fast path's");
    int n = 0, m = 0;
    bool consistent = true;
    h_.resize(internal::kMaxIpmSize);
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp.stages[k];
      ALPHRED_CHECK(s.A.rows() == nx_ && s.A.cols() == nx_ && s.B.rows() == nx_ &&
                        s.Q.rows() == nx_ && s.R.rows() == s.nu() && s.D.cols() == s.nu() &&
                        s.d.size() == s.ng() && s.lbu.size() == s.nu() &&
                        s.ubu.size() == s.nu() && s.b.size() == nx_ && s.q.size() == nx_,
                    "stagewise QP stage sizes inconsistent");
      u_begin_[k] = n;
      row_begin_[k] = m;
      for (int i = 0; i < s.nu(); ++i) {
        if (s.lbu[i] > s.ubu[i]) consistent = false;
        if (std::isfinite(s.lbu[i])) AddRow(m, i, -1.0, -s.lbu[i]);
        if (std::isfinite(s.ubu[i])) AddRow(m, i, 1.0, s.ubu[i]);
      }
      box_end_[k] = m;
      for (int i = 0; i < s.ng(); ++i) {
        if (std::isfinite(s.d[i])) AddRow(m, i, 1.0, s.d[i]);
      }
      n += s.nu();
      // Stages usually share one A (the MPC's A_d): analyse each distinct A once.
      if (reuse_a_analysis) {
        // a_index_[k], a_[k] kept.
      } else if (k > 0 && SameBits(s.A, qp.stages[a_index_[k - 1]].A)) {
        a_index_[k] = a_index_[k - 1];
      } else {
        a_index_[k] = k;
        AnalyseA(s, a_[k]);
      }
    }
    u_begin_[N_] = n;
    row_begin_[N_] = m;
    n_ = n;
    m_ = m;
    h_.conservativeResize(m);
    return consistent;
  }

  int n() const { return n_; }
  int m() const { return m_; }
  const IpmVector& h() const { return h_; }
  // Row layout: stage k's rows are [row_begin(k), row_begin(k + 1)), bounds before
  // box_end(k); row r constrains input row_index(r) of its stage (a bound, with sign
  // row_sign(r)) or is D row row_index(r).
  int u_begin(int k) const { return u_begin_[k]; }
  int row_begin(int k) const { return row_begin_[k]; }
  int box_end(int k) const { return box_end_[k]; }
  int row_index(int r) const { return index_[r]; }
  double row_sign(int r) const { return sign_[r]; }
  // The trajectory cached by the last Gradient() call.
  const VecX& x(int k) const { return x_[k]; }
  const VecX& pi(int k) const { return pi_[k]; }
  // Work counted since the last ResetWork() (qp_types.h QpWork: stage steps and flops).
  const QpWork& work() const { return work_; }
  void ResetWork() { work_ = QpWork{}; }

  void Gu(const IpmVector& u, IpmVector& out) const {
    out.resize(m_);
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp_->stages[k];
      const int ub = u_begin_[k];
      for (int r = row_begin_[k]; r < box_end_[k]; ++r) out[r] = sign_[r] * u[ub + index_[r]];
      for (int r = box_end_[k]; r < row_begin_[k + 1]; ++r) {
        out[r] = s.D.row(index_[r]).dot(u.segment(ub, s.nu()));
      }
    }
  }

  void AddGtv(const IpmVector& v, IpmVector& out) const {
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp_->stages[k];
      const int ub = u_begin_[k];
      for (int r = row_begin_[k]; r < box_end_[k]; ++r) out[ub + index_[r]] += sign_[r] * v[r];
      for (int r = box_end_[k]; r < row_begin_[k + 1]; ++r) {
        out.segment(ub, s.nu()) += v[r] * s.D.row(index_[r]).transpose();
      }
    }
  }

  // Rollout and adjoint (riccati_solver.h); caches x and pi for the solution.
  void Gradient(const IpmVector& u, IpmVector& out) {
    out.resize(n_);
    x_[0] = MapVX(qp_->x0.data(), nx_);
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp_->stages[k];
      const int nu = s.nu();
      const OffIdentity& a = a_[a_index_[k]];
      ++work_.rollout_stages;
      work_.flops += 4.0 * nx_ * nu + 2.0 * nx_ * nx_ + 2.0 * nu * nu + 4.0 * Nnz(a) + 2.0 * nx_;
      if (a.sparse) {
        ApplyA(a, x_[k], x_[k + 1]);
      } else {
        x_[k + 1].noalias() = A(s).lazyProduct(x_[k]);
      }
      if (nu > 0) x_[k + 1].noalias() += B(s).lazyProduct(u.segment(u_begin_[k], nu));
      x_[k + 1] += MapVX(s.b.data(), nx_);
    }
    for (int k = N_ - 1; k >= 0; --k) {
      const QpStage& s = qp_->stages[k];
      const int nu = s.nu();
      pi_[k].noalias() = MapX(s.Q.data(), nx_, nx_).lazyProduct(x_[k + 1]);
      pi_[k] += MapVX(s.q.data(), nx_);
      if (k + 1 < N_) {
        const OffIdentity& a = a_[a_index_[k + 1]];
        if (a.sparse) {
          ApplyAT(a, pi_[k + 1], tmp_x_);
          pi_[k] += tmp_x_;
        } else {
          pi_[k].noalias() += A(qp_->stages[k + 1]).transpose().lazyProduct(pi_[k + 1]);
        }
      }
      if (nu == 0) continue;
      auto g = out.segment(u_begin_[k], nu);
      g.noalias() = s.R * u.segment(u_begin_[k], nu);
      g += s.r;
      g.noalias() += B(s).transpose().lazyProduct(pi_[k]);
    }
  }

  // out = H u, H the Hessian of the objective in the inputs (dynamics eliminated): the
  // rollout from x_0 = 0 without b and the adjoint without q and r (Gradient()'s linear part,
  // D (4.62)). u is zero on stages below `first` (their states stay zero: not rolled out).
  // Caches nothing of Gradient()'s.
  template <class V>
  void ApplyHessian(const V& u, IpmVector& out, int first = 0) {
    out.resize(n_);
    first = std::max(first, 0);
    hx_[first].setZero(nx_);
    for (int k = first; k < N_; ++k) {
      const QpStage& s = qp_->stages[k];
      const int nu = s.nu();
      const OffIdentity& a = a_[a_index_[k]];
      if (a.sparse) {
        ApplyA(a, hx_[k], hx_[k + 1]);
      } else {
        hx_[k + 1].noalias() = A(s).lazyProduct(hx_[k]);
      }
      if (nu > 0) hx_[k + 1].noalias() += B(s).lazyProduct(u.segment(u_begin_[k], nu));
    }
    hpi_.setZero(nx_);
    for (int k = N_ - 1; k >= 0; --k) {
      const QpStage& s = qp_->stages[k];
      const int nu = s.nu();
      ++work_.rollout_stages;
      work_.flops += 4.0 * nx_ * nu + 2.0 * nx_ * nx_ + 2.0 * nu * nu + 4.0 * Nnz(a_[a_index_[k]]);
      // pi_k = Q x_{k+1} + A_{k+1}' pi_{k+1} (x_{k+1} = 0 below first).
      if (k + 1 < N_) {
        const OffIdentity& a = a_[a_index_[k + 1]];
        if (a.sparse) {
          ApplyAT(a, hpi_, tmp_x_);
        } else {
          tmp_x_.noalias() = A(qp_->stages[k + 1]).transpose().lazyProduct(hpi_);
        }
      } else {
        tmp_x_.setZero(nx_);
      }
      if (k >= first) tmp_x_.noalias() += MapX(s.Q.data(), nx_, nx_).lazyProduct(hx_[k + 1]);
      hpi_ = tmp_x_;
      if (nu == 0) continue;
      auto o = out.segment(u_begin_[k], nu);
      o.noalias() = B(s).transpose().lazyProduct(hpi_);
      if (k >= first) o.noalias() += s.R * u.segment(u_begin_[k], nu);
    }
  }

  // Square-root form: with H_uu = L L' and Lbar = L^{-1} H_ux, K = -L^{-T} Lbar and
  // P_k = Q_k + A' P A - Lbar' Lbar: one triangular solve per stage, symmetric updates. Lbar is
  // kept as its transpose LbarT_ (nx x nu).
  //
  // With top < N - 1 only stages top..0 are factorized again: stages above top (and the
  // P_{top+1} they give) are kept from the previous call, valid when their data and
  // weights are unchanged since (the active-set method changes a few stages per step).
  bool Factorize(const IpmVector& w) { return Factorize(w, N_ - 1); }
  bool Factorize(const IpmVector& w, int top) {
    if (N_ == 0 || top < 0) return true;
    // P_{k+1} is built in place in p_next_[k] (no copy per stage): stage k reads it, and
    // writes P_k into p_next_[k - 1].
    if (top == N_ - 1) p_next_[top] = MapX(qp_->stages[N_ - 1].Q.data(), nx_, nx_);
    for (int k = top; k >= 0; --k) {
      const QpStage& s = qp_->stages[k];
      const int nu = s.nu();
      const MatX& P = p_next_[k];
      ++work_.factorized_stages;
      work_.flops += 2.0 * nx_ * nx_ * nu + 2.0 * nx_ * nu * nu + nu * nu * nu / 3.0;
      if (nu > 0) {
        huu_ = s.R;
        for (int r = row_begin_[k]; r < box_end_[k]; ++r) huu_(index_[r], index_[r]) += w[r];
        // D' diag(w) D over the rows with weight (none in the unconstrained pass).
        int rows = 0;
        for (int r = box_end_[k]; r < row_begin_[k + 1]; ++r) {
          if (w[r] == 0.0) continue;
          wd_.row(rows).head(nu) = std::sqrt(w[r]) * s.D.row(index_[r]);
          ++rows;
        }
        work_.flops += 2.0 * rows * nu * nu;
        if (rows > 0) {
          huu_.noalias() += wd_.topLeftCorner(rows, nu).transpose().lazyProduct(
              wd_.topLeftCorner(rows, nu));
        }
        pb_.noalias() = P.lazyProduct(B(s));
        huu_.noalias() += B(s).transpose().lazyProduct(pb_);
        if (!llt_[k].Compute(huu_)) return false;
      }
      if (k == 0) break;   // x_0 is fixed: P_0 and K_0 are never used
      const OffIdentity& a = a_[a_index_[k]];
      work_.flops += 4.0 * nx_ * Nnz(a) + nx_ * nu * nu + 2.0 * nx_ * nx_ * nu + 3.0 * nx_ * nx_;
      if (a.sparse) {
        // A' P A = (W' A)' with W = P A = P + P N: two passes of column operations.
        pa_ = P;
        AddTimesN(a, P, pa_);
        wt_ = pa_.transpose();
        sym_ = wt_;
        AddTimesN(a, wt_, sym_);
      } else {
        pa_.noalias() = P.lazyProduct(A(s));
        sym_.noalias() = A(s).transpose().lazyProduct(pa_);
      }
      MatX& P_k = p_next_[k - 1];
      P_k = MapX(qp_->stages[k - 1].Q.data(), nx_, nx_);
      if (nu > 0) {
        // Stored transposed, LbarT = Lbar' = H_ux' L^{-T} (nx x nu): its columns have the
        // fixed length nx, so the products below vectorize along them.
        // H_ux' = A' P B = (I + N') (P B).
        if (a.sparse) {
          LbarT_[k] = pb_;
          for (int e = 0; e < a.nnz; ++e) LbarT_[k].row(a.col[e]) += a.val[e] * pb_.row(a.row[e]);
        } else {
          LbarT_[k].noalias() = A(s).transpose().lazyProduct(pb_);
        }
        llt_[k].SolveLtRight(LbarT_[k]);
        sym_.noalias() -= LbarT_[k].lazyProduct(LbarT_[k].transpose());
      } else {
        LbarT_[k].resize(nx_, 0);
      }
      // Symmetrize: rounding would otherwise let P drift from symmetric over the horizon.
      P_k += 0.5 * (sym_ + sym_.transpose());
    }
    return true;
  }

  // Backward: l_k = L^{-1} h_u, kff = -L^{-T} l_k, p_k = A' p_{k+1} - Lbar' l_k.
  // Forward: du_k = -L^{-T} (Lbar dx_k + l_k).
  void Solve(const IpmVector& rhs, IpmVector& du) {
    du.resize(n_);
    p_.setZero(nx_);
    for (int k = N_ - 1; k >= 0; --k) {
      const QpStage& s = qp_->stages[k];
      const int nu = s.nu();
      ++work_.solved_stages;
      work_.flops += 8.0 * nx_ * nu + 2.0 * nu * nu + 4.0 * Nnz(a_[a_index_[k]]);
      if (nu > 0) {
        l_[k] = rhs.segment(u_begin_[k], nu);
        l_[k].noalias() += B(s).transpose().lazyProduct(p_);
        llt_[k].SolveL(l_[k]);
      } else {
        l_[k].resize(0);
      }
      if (k == 0) break;
      const OffIdentity& a = a_[a_index_[k]];
      if (a.sparse) {
        ApplyAT(a, p_, tmp_x_);
      } else {
        tmp_x_.noalias() = A(s).transpose().lazyProduct(p_);
      }
      if (nu > 0) tmp_x_.noalias() -= LbarT_[k].lazyProduct(l_[k]);
      p_ = tmp_x_;
    }
    dx_.setZero(nx_);
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp_->stages[k];
      const int nu = s.nu();
      auto d = du.segment(u_begin_[k], nu);
      if (nu > 0) {
        hu_ = l_[k];
        if (k > 0) hu_.noalias() += LbarT_[k].transpose().lazyProduct(dx_);
        llt_[k].SolveLt(hu_);
        d = -hu_;
      }
      const OffIdentity& a = a_[a_index_[k]];
      if (a.sparse) {
        ApplyA(a, dx_, tmp_x_);
      } else {
        tmp_x_.noalias() = A(s).lazyProduct(dx_);
      }
      if (nu > 0) tmp_x_.noalias() += B(s).lazyProduct(d);
      dx_ = tmp_x_;
    }
  }

  // Stage k's factors (and the P_{k+1} they were made with) from `other`, which must have
  // factorized the same stage data on the same stages above k.
  void CopyFactors(const StagewiseSystem& other, int k) {
    llt_[k] = other.llt_[k];
    LbarT_[k] = other.LbarT_[k];
    p_next_[k] = other.p_next_[k];
  }

  // StagewiseObjective(qp, sol) of the problem given to Setup, with the fixed-size state
  // products of the recursion (the generic one's Q x is a run-time-size product, ~5x the cost).
  double Objective(const StagewiseSolution& sol) const {
    double j = 0.0;
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp_->stages[k];
      const MapVX x(sol.x[k + 1].data(), nx_);
      j += 0.5 * x.dot(MapX(s.Q.data(), nx_, nx_).lazyProduct(x)) + MapVX(s.q.data(), nx_).dot(x);
      const auto& u = sol.u[k];
      if (s.nu() > 0) j += 0.5 * u.dot(s.R * u) + s.r.dot(u);
    }
    return j;
  }

  // Writes u, the cached x and pi, and the multipliers into `sol` (already resized).
  void Extract(const IpmVector& u, const IpmVector& lam, StagewiseSolution& sol) const {
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp_->stages[k];
      sol.u[k] = u.segment(u_begin_[k], s.nu());
      sol.x[k + 1] = x_[k + 1];
      sol.pi[k] = pi_[k];
      sol.lam_lbu[k].setZero();
      sol.lam_ubu[k].setZero();
      sol.lam_d[k].setZero();
      for (int r = row_begin_[k]; r < box_end_[k]; ++r) {
        (sign_[r] < 0 ? sol.lam_lbu[k] : sol.lam_ubu[k])[index_[r]] = lam[r];
      }
      for (int r = box_end_[k]; r < row_begin_[k + 1]; ++r) sol.lam_d[k][index_[r]] = lam[r];
    }
  }

 private:
  MapX A(const QpStage& s) const { return MapX(s.A.data(), nx_, nx_); }
  // A's entries in products: off-identity ones when sparse, all when dense.
  int Nnz(const OffIdentity& a) const { return a.sparse ? a.nnz : nx_ * nx_; }
  MapXU B(const QpStage& s) const { return MapXU(s.B.data(), nx_, s.nu()); }

  // Identical bits give an identical analysis (a bitwise compare of the 169 entries instead
  // of element-wise ==; +0 / -0 or NaN only cost a fresh analysis).
  static bool SameBits(const StateMatrix& a, const StateMatrix& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
  }

  void AnalyseA(const QpStage& s, OffIdentity& a) const {
    a.nnz = 0;
    a.sparse = false;
    const int limit = SparseLimit(nx_);
    for (int j = 0; j < nx_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const double v = s.A(i, j) - (i == j ? 1.0 : 0.0);
        if (v == 0.0) continue;
        if (a.nnz == limit) return;   // too dense: the dense products are faster
        a.row[a.nnz] = i;
        a.col[a.nnz] = j;
        a.val[a.nnz] = v;
        ++a.nnz;
      }
    }
    a.sparse = true;
  }

  void AddRow(int& m, int index, double sign, double bound) {
    index_[m] = index;
    sign_[m] = sign;
    h_[m] = bound;
    ++m;
  }

  const StagewiseQp* qp_ = nullptr;
  QpWork work_;
  int N_ = 0, nx_ = 0, n_ = 0, m_ = 0;
  std::array<int, kMaxHorizon + 1> u_begin_{}, row_begin_{};
  std::array<int, kMaxHorizon> box_end_{};
  std::array<int, kMaxHorizon> a_index_{};   // stage k's A is analysed in a_[a_index_[k]]
  std::array<OffIdentity, kMaxHorizon> a_;
  std::array<int, internal::kMaxIpmSize> index_{};
  std::array<double, internal::kMaxIpmSize> sign_{};
  IpmVector h_;

  std::array<VecX, kMaxHorizon + 1> x_;
  std::array<VecX, kMaxHorizon> pi_;
  std::array<VecX, kMaxHorizon + 1> hx_;   // ApplyHessian's states
  VecX hpi_;                               // and its running adjoint
  std::array<SmallCholesky, kMaxHorizon> llt_;
  std::array<MatXU, kMaxHorizon> LbarT_;
  std::array<MatX, kMaxHorizon> p_next_;   // P_{k+1}, the input of stage k's factorization
  std::array<InputVector, kMaxHorizon> l_;
  ConstraintMatrix wd_ = ConstraintMatrix(kMaxNg, kMaxNu);
  MatX pa_, sym_, wt_;
  MatXU pb_;
  InputWeight huu_;
  VecX p_, dx_, tmp_x_;
  InputVector hu_;
};

inline int CountActive(const IpmVector& lam) {
  if (lam.size() == 0) return 0;
  const double thr = 1e-6 * std::max(1.0, lam.maxCoeff());
  return static_cast<int>((lam.array() > thr).count());
}

}  // namespace alphred::qp::internal
