#include "qp/active_set_solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include <Eigen/Householder>
#include <Eigen/QR>

#include "qp/mehrotra_ipm.h"
#include "qp/pre_touch.h"
#include "qp/stagewise_system.h"

namespace alphred::qp {

namespace {

using internal::IpmVector;
using internal::kMaxIpmSize;
using internal::StagewiseSystem;
using SquareInput = CappedMatrix<kMaxNu, kMaxNu>;

// Working-set changes before the interior point takes over (measured on the recorded trot:
// warm-started solves settle in 1-3).
constexpr int kMaxChanges = 12;
// A working row whose QR diagonal is below this fraction of its own norm is (nearly) a
// combination of the rows before it: it stays out of W.
constexpr double kRankTolerance = 1e-8;
constexpr double kEps = 2.220446049250313e-16;

template <int NX>
class Engine {
 public:
  QpResult Solve(const StagewiseQp& qp, const QpSolverOptions& opt, StagewiseSolution& sol) {
    QpResult result;
    opt_ = &opt;
    full_.ResetWork();
    reduced_.ResetWork();
    own_work_ = QpWork{};
    if (!full_.Setup(qp)) {
      result.status = QpStatus::kInfeasible;
      have_prev_ = false;
      return result;
    }
    N_ = qp.horizon;
    m_ = full_.m();
    prepared_ = false;
    reduced_built_ = false;
    full_factored_ = false;
    sigma_ = InputCurvature(qp);

    // Initial working set: the previous one where the stage's rows are the same.
    active_.fill(0);
    int warm_rows = 0;
    if (have_prev_ && opt.warm_start_active_set) {
      for (int k = 0; k < N_ && k < prev_N_; ++k) {
        const int rb = full_.row_begin(k), re = full_.row_begin(k + 1);
        if (prev_nu_[k] != qp.stages[k].nu() || prev_ng_[k] != qp.stages[k].ng() ||
            prev_end_[k] - prev_begin_[k] != re - rb || prev_box_[k] - prev_begin_[k] != full_.box_end(k) - rb) {
          continue;
        }
        for (int r = rb; r < re; ++r) {
          active_[r] = prev_active_[prev_begin_[k] + (r - rb)];
          warm_rows += active_[r];
        }
      }
    }
    if (!opt.try_unconstrained_first && warm_rows == 0) {
      // Without the shortcut the interior point is the method (for comparisons).
      return FallBack(qp, sol, 0);
    }

    int eqps = 0;
    if (warm_rows == 0) {
      // The unconstrained minimizer on the full system: the answer of most MPC problems.
      ++eqps;
      if (!SolveUnconstrained()) return FallBack(qp, sol, eqps);
      if (UnconstrainedIsFeasible()) return Finish(qp, sol, eqps, 0);
      if (Update(qp) == 0) return Finish(qp, sol, eqps, 0);
    }
    const Outcome o = Iterate(qp, &eqps);
    if (o == Outcome::kSolved) return Finish(qp, sol, eqps, 0);
    return FallBack(qp, sol, eqps);
  }

 private:
  enum class Outcome { kSolved, kNotSettled, kFailed };

  // W empty: one recursion on the original stages, no null-space copy.
  bool SolveUnconstrained() {
    use_full_ = true;
    w0_.setZero(m_);
    if (!full_.Factorize(w0_)) return false;
    full_factored_ = true;
    u_.setZero(full_.n());
    full_.Gradient(u_, g_);
    full_.Solve(g_, u_);
    full_.Gradient(u_, g_);   // caches x, pi; g_ = grad F: the residual e
    lam_.setZero(m_);
    return u_.allFinite() && g_.allFinite();
  }

  // The reduced problem's A, Q, q, x0 never change with W: copied once per solve.
  void PrepareReduced(const StagewiseQp& qp) {
    if (prepared_) return;
    prepared_ = true;
    red_.Resize(qp.nx, qp.horizon);
    red_.x0 = qp.x0;
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp.stages[k];
      QpStage& t = red_.stages[k];
      t.A = s.A;
      t.Q = s.Q;
      t.q = s.q;
      t.D.resize(0, 0);
      t.d.resize(0);
    }
  }

  // Gershgorin lower bound on min_k lambda_min(R_k) (0: unknown / not positive; inf: no
  // inputs at all, nothing to be wrong).
  static double InputCurvature(const StagewiseQp& qp) {
    double sigma = kInf;
    for (int k = 0; k < qp.horizon; ++k) {
      const InputWeight& R = qp.stages[k].R;
      // R is symmetric: its column sums are its row sums, and columns are contiguous.
      for (int i = 0; i < R.cols(); ++i) {
        sigma = std::min(sigma, R(i, i) - (R.col(i).cwiseAbs().sum() - std::abs(R(i, i))));
      }
    }
    return sigma > 0.0 ? sigma : 0.0;
  }

  // PDAS from the current active_; eqps counts equality-constrained solves.
  Outcome Iterate(const StagewiseQp& qp, int* eqps) {
    for (int change = 0; change <= kMaxChanges; ++change) {
      ++*eqps;
      if (!SolveEqp(qp)) return Outcome::kFailed;
      if (Update(qp) == 0) return Outcome::kSolved;
    }
    return Outcome::kNotSettled;
  }

  // Builds the null-space problem of the working set active_ (dropping rows that would make
  // a stage's rows dependent), solves it, and fills u_, lam_, x and pi.
  bool SolveEqp(const StagewiseQp& qp) {
    PrepareReduced(qp);
    use_full_ = false;
    // Only stages whose working rows changed since the last solve in this Solve() are
    // rebuilt, and only stages top..0 refactorized (Riccati runs backwards: the stages
    // above the highest changed one keep their factors).
    const bool first = !reduced_built_;
    int top = -1;
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp.stages[k];
      QpStage& t = red_.stages[k];
      const int nu = s.nu();
      const int rb = full_.row_begin(k), re = full_.row_begin(k + 1);
      std::array<int, kMaxNu> cand;
      int mk = 0;
      for (int r = rb; r < re; ++r) {
        if (!active_[r]) continue;
        if (mk == nu) {
          active_[r] = 0;   // more rows than inputs: dependent
          continue;
        }
        cand[mk++] = r;
      }
      if (!first && mk == mk_[k] && std::equal(cand.begin(), cand.begin() + mk, rows_[k].begin())) {
        continue;   // unchanged: red_'s stage k and its factors stand
      }
      // The stage's working rows as columns of C'; a row whose QR diagonal shows it (nearly)
      // dependent on the rows before it leaves W, and the QR is redone without it (rare: one
      // QR per stage otherwise).
      ct_.resize(nu, nu);
      for (int j = 0; j < mk; ++j) {
        RowVector(s, k, cand[j], ct_.col(j));
        rows_[k][j] = cand[j];
      }
      bool independent = false;
      while (mk > 0 && !independent) {
        auto cols = ct_.leftCols(mk);
        qr_.compute(cols);
        independent = true;
        for (int j = 0; j < mk; ++j) {
          if (std::abs(qr_.matrixQR()(j, j)) > kRankTolerance * cols.col(j).norm()) continue;
          active_[rows_[k][j]] = 0;
          for (int p = j; p + 1 < mk; ++p) {
            ct_.col(p) = ct_.col(p + 1);
            rows_[k][p] = rows_[k][p + 1];
          }
          --mk;
          independent = false;
          break;
        }
      }
      for (int j = 0; j < mk; ++j) c_[k][j] = full_.h()[rows_[k][j]];
      mk_[k] = mk;
      ++own_work_.rebuilt_stages;
      // On the first build, stages without working rows equal full_'s (its factors reusable).
      if (!first || mk > 0) top = k;
      t.b = s.b;
      if (mk == 0) {
        t.B = s.B;
        t.R = s.R;
        t.r = s.r;
      } else {
        q_[k].setIdentity(nu, nu);
        q_[k].applyOnTheLeft(qr_.householderQ());
        t_[k] = qr_.matrixQR().topLeftCorner(mk, mk).template triangularView<Eigen::Upper>();
        // u_p = Y T^{-T} c: forward substitution with T' (lower).
        y_.resize(mk);
        for (int i = 0; i < mk; ++i) {
          double v = c_[k][i];
          for (int p = 0; p < i; ++p) v -= t_[k](p, i) * y_[p];
          y_[i] = v / t_[k](i, i);
        }
        up_[k].noalias() = q_[k].leftCols(mk).lazyProduct(y_);
        const int nv = nu - mk;
        auto Z = q_[k].rightCols(nv);
        t.B.resize(qp.nx, nv);
        t.B.noalias() = s.B.lazyProduct(Z);
        t.b.noalias() += s.B.lazyProduct(up_[k]);
        ru_.noalias() = s.R.lazyProduct(Z);
        t.R.resize(nv, nv);
        t.R.noalias() = Z.transpose().lazyProduct(ru_);
        tmp_u_ = s.r;
        tmp_u_.noalias() += s.R.lazyProduct(up_[k]);
        t.r.resize(nv);
        t.r.noalias() = Z.transpose().lazyProduct(tmp_u_);
        // QR of C' (nu x mk), [Y Z] formed, Y T^{-T} c, B Z, B u_p, R Z, Z' R Z, Z' (r + R u_p).
        own_work_.flops += 2.0 * mk * mk * (nu - mk / 3.0) + 4.0 * nu * nu * mk + mk * mk + 2.0 * nu * mk +
                           2.0 * qp.nx * nu * nv + 2.0 * qp.nx * nu + 2.0 * nu * nu * nv + 2.0 * nu * nv * nv +
                           2.0 * nu * nu + 2.0 * nu * nv;
      }
      t.lbu.setConstant(t.B.cols(), -kInf);
      t.ubu.setConstant(t.B.cols(), kInf);
      t.D.resize(0, t.B.cols());
    }
    if (!reduced_.Setup(red_, reduced_built_)) return false;
    w0_.resize(0);
    if (first) {
      if (full_factored_) {
        // full_ holds the unconstrained factors: stages above top (and P_{top+1}) are these.
        for (int k = std::max(top, 0); k < N_; ++k) reduced_.CopyFactors(full_, k);
      } else {
        top = N_ - 1;
      }
    }
    reduced_built_ = true;
    if (!reduced_.Factorize(w0_, top)) {
      reduced_built_ = false;
      return false;
    }
    v_.setZero(reduced_.n());
    reduced_.Gradient(v_, g_);
    reduced_.Solve(g_, v_);
    reduced_.Gradient(v_, g_);   // caches x, pi at v; g_ = Z' grad F: the residual e
    if (!v_.allFinite() || !g_.allFinite()) return false;

    // Full inputs and the working rows' multipliers.
    u_.resize(full_.n());
    lam_.setZero(m_);
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp.stages[k];
      const int nu = s.nu(), mk = mk_[k];
      auto u = u_.segment(full_.u_begin(k), nu);
      const auto v = v_.segment(reduced_.u_begin(k), nu - mk);
      if (mk == 0) {
        u = v;
        continue;
      }
      u = up_[k];
      u.noalias() += q_[k].rightCols(nu - mk).lazyProduct(v);
      tmp_u_ = s.r;
      tmp_u_.noalias() += s.R.lazyProduct(u);
      tmp_u_.noalias() += s.B.transpose().lazyProduct(reduced_.pi(k));
      y_.resize(mk);
      y_.noalias() = q_[k].leftCols(mk).transpose().lazyProduct(tmp_u_);
      y_ = -y_;
      for (int i = mk - 1; i >= 0; --i) {   // T lam = -Y' g
        double v_i = y_[i];
        for (int p = i + 1; p < mk; ++p) v_i -= t_[k](i, p) * y_[p];
        y_[i] = v_i / t_[k](i, i);
      }
      for (int i = 0; i < mk; ++i) lam_[rows_[k][i]] = y_[i];
      // u = u_p + Z v, r + R u + B' pi, Y' of it, T lam = -Y' g.
      own_work_.flops += 2.0 * nu * (nu - mk) + 2.0 * nu * nu + 2.0 * qp.nx * nu + 2.0 * nu * mk + mk * mk;
    }
    return u_.allFinite() && lam_.allFinite();
  }

  // Row r of G as a vector in stage inputs.
  template <class V>
  void RowVector(const QpStage& s, int k, int r, V&& out) const {
    if (r < full_.box_end(k)) {
      out.setZero();
      out[full_.row_index(r)] = full_.row_sign(r);
    } else {
      out = s.D.row(full_.row_index(r)).transpose();
    }
  }

  // W empty and every row satisfied (slack >= 0): Update() would change nothing and find no
  // excess, so its per-row pass is skipped (the common MPC case: ~85 % of the problems).
  bool UnconstrainedIsFeasible() {
    full_.Gu(u_, gu_);
    viol_ = m_ > 0 ? (gu_ - full_.h()).maxCoeff() : 0.0;
    if (!(viol_ <= 0.0)) return false;
    excess_ = neg_lam_ = comp_ = 0.0;
    return true;
  }

  // The PDAS step: returns the number of rows that change; records the residuals of u_.
  int Update(const StagewiseQp& qp) {
    full_.Gu(u_, gu_);
    const IpmVector& h = full_.h();
    const double tol_p = opt_->tolerance;
    // Dual tolerance: the interior point's (relative to the multipliers' size), and small
    // enough that the negative multipliers it accepts add at most a tenth of
    // solution_tolerance to the error bound (2 sum|lam_-| / sigma, ErrorBound()).
    double lmax = 0.0;
    for (int r = 0; r < m_; ++r) lmax = std::max(lmax, std::abs(lam_[r]));
    const double tol_d = std::min(opt_->tolerance * std::max(1.0, lmax),
                                  0.05 * sigma_ * opt_->solution_tolerance / std::max(1, m_));
    int changes = 0;
    viol_ = 0.0;
    excess_ = 0.0;
    neg_lam_ = 0.0;
    comp_ = 0.0;
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp.stages[k];
      const auto u = u_.segment(full_.u_begin(k), s.nu());
      for (int r = full_.row_begin(k); r < full_.row_begin(k + 1); ++r) {
        const double excess = gu_[r] - h[r];   // > 0: violated
        viol_ = std::max(viol_, excess);
        // Violation beyond rounding: of evaluating the row (gamma_n of a dot product of n = nu
        // terms) and of computing u itself (QR, recursion: ~16 ulp of the row's terms). No
        // floating-point solution, the reference's included, is more feasible than that.
        // Only a positive excess can raise excess_ (>= 0): the rest skip the terms' sum.
        if (excess > excess_) {
          const double terms = r < full_.box_end(k)
                                   ? std::abs(u[full_.row_index(r)])
                                   : s.D.row(full_.row_index(r)).cwiseAbs().dot(u.cwiseAbs());
          const double rounding = 16.0 * (s.nu() + 2) * kEps * (std::abs(h[r]) + terms);
          excess_ = std::max(excess_, excess - rounding);
        }
        if (active_[r]) {
          comp_ = std::max(comp_, std::abs(lam_[r] * excess));
          if (lam_[r] < -tol_d) {
            active_[r] = 0;
            ++changes;
          } else if (lam_[r] < 0.0) {
            neg_lam_ += -lam_[r];
          }
        } else if (excess > tol_p) {
          active_[r] = 1;
          ++changes;
        }
      }
    }
    return changes;
  }

  // This solve's work: both recursions' and the null-space rebuilds'.
  QpWork Work() const {
    QpWork w = own_work_;
    for (const QpWork* s : {&full_.work(), &reduced_.work()}) {
      w.factorized_stages += s->factorized_stages;
      w.solved_stages += s->solved_stages;
      w.rollout_stages += s->rollout_stages;
      w.flops += s->flops;
    }
    return w;
  }

  double ErrorBound() const {
    if (!(sigma_ > 0.0)) return kInf;
    if (std::isinf(sigma_)) return 0.0;
    // |e|_2 with the clipped negative multipliers folded in (each row has |G_r|_2 <= its
    // norm; bounds 1, the MPC's pyramid rows sqrt(1 + mu^2) < 2).
    const double e = g_.norm() + 2.0 * neg_lam_;
    const double lam1 = lam_.size() ? lam_.cwiseMax(0.0).sum() : 0.0;
    const double bound = e / sigma_ + std::sqrt(lam1 * std::max(excess_, 0.0) / sigma_);
    return std::isfinite(bound) ? bound : kInf;
  }

  QpResult Finish(const StagewiseQp& qp, StagewiseSolution& sol, int eqps, int ipm_iterations) {
    QpResult result;
    result.work = Work();
    result.error_bound = ErrorBound();
    // As the interior point counts them (0: the unconstrained minimizer was the answer).
    result.iterations = ipm_iterations + eqps - 1;
    result.active_set_iterations = eqps;
    result.primal_residual = std::max(viol_, 0.0);
    result.dual_residual = g_.size() ? g_.cwiseAbs().maxCoeff() : 0.0;
    result.complementarity = comp_;
    result.status = result.error_bound <= opt_->solution_tolerance ? QpStatus::kConverged
                                                                    : QpStatus::kMaxIterations;
    int active = 0;
    for (int k = 0; k < N_; ++k) {
      const QpStage& s = qp.stages[k];
      sol.u[k] = u_.segment(full_.u_begin(k), s.nu());
      sol.x[k + 1] = use_full_ ? full_.x(k + 1) : reduced_.x(k + 1);
      sol.pi[k] = use_full_ ? full_.pi(k) : reduced_.pi(k);
      sol.lam_lbu[k].setZero();
      sol.lam_ubu[k].setZero();
      sol.lam_d[k].setZero();
      for (int r = full_.row_begin(k); r < full_.box_end(k); ++r) {
        (full_.row_sign(r) < 0 ? sol.lam_lbu[k] : sol.lam_ubu[k])[full_.row_index(r)] =
            std::max(lam_[r], 0.0);
      }
      for (int r = full_.box_end(k); r < full_.row_begin(k + 1); ++r) {
        sol.lam_d[k][full_.row_index(r)] = std::max(lam_[r], 0.0);
      }
    }
    for (int r = 0; r < m_; ++r) active += active_[r];
    result.num_active = active;
    result.objective = full_.Objective(sol);
    if (!std::isfinite(result.objective)) {
      result = QpResult{};
      result.status = QpStatus::kNumericalFailure;
      result.work = Work();
      have_prev_ = false;
      return result;
    }
    Remember(qp);
    return result;
  }

  void Remember(const StagewiseQp& qp) {
    prev_N_ = N_;
    for (int k = 0; k < N_; ++k) {
      prev_nu_[k] = qp.stages[k].nu();
      prev_ng_[k] = qp.stages[k].ng();
      prev_begin_[k] = full_.row_begin(k);
      prev_box_[k] = full_.box_end(k);
      prev_end_[k] = full_.row_begin(k + 1);
    }
    std::copy(active_.begin(), active_.begin() + m_, prev_active_.begin());
    have_prev_ = true;
  }

  // The interior point, then the active-set method from its active rows.
  QpResult FallBack(const StagewiseQp& qp, StagewiseSolution& sol, int eqps) {
    full_factored_ = false;   // the interior point refactorizes full_ with its weights
    const internal::IpmOutcome out = internal::SolveIpm(full_, *opt_, ipm_);
    if (out.status == QpStatus::kNumericalFailure || out.status == QpStatus::kInfeasible) {
      QpResult result;
      result.status = out.status;
      result.iterations = out.iterations;
      result.active_set_iterations = eqps;
      result.ipm_fallback = true;
      result.work = Work();
      have_prev_ = false;
      return result;
    }
    for (int r = 0; r < m_; ++r) active_[r] = ipm_.lam[r] > ipm_.s[r] ? 1 : 0;
    if (Iterate(qp, &eqps) == Outcome::kSolved) {
      QpResult result = Finish(qp, sol, eqps, out.iterations);
      result.ipm_fallback = true;
      return result;
    }
    // The interior point's own answer (its KKT tolerances met, no exact bound).
    QpResult result;
    result.ipm_fallback = true;
    result.status = out.status;
    result.iterations = out.iterations;
    result.active_set_iterations = eqps;
    result.primal_residual = out.primal;
    result.dual_residual = out.dual;
    result.complementarity = out.complementarity;
    // sigma |u - u*|^2 / 2 <= F(u) - F(u*) <= s'lam (+ residual terms): the gap bound.
    result.error_bound = sigma_ > 0.0 ? std::sqrt(2.0 * std::max(ipm_.s.dot(ipm_.lam), 0.0) / sigma_) : kInf;
    full_.Gradient(ipm_.u, ipm_.grad);   // caches x, pi at the returned u
    full_.Extract(ipm_.u, ipm_.lam, sol);
    result.objective = full_.Objective(sol);
    result.num_active = internal::CountActive(ipm_.lam);
    result.work = Work();
    have_prev_ = false;
    if (!std::isfinite(result.objective)) {
      result = QpResult{};
      result.status = QpStatus::kNumericalFailure;
      result.work = Work();
    }
    return result;
  }

  const QpSolverOptions* opt_ = nullptr;
  StagewiseSystem<NX> full_, reduced_;
  StagewiseQp red_;
  internal::IpmState ipm_;
  int N_ = 0, m_ = 0;
  bool prepared_ = false;   // red_ holds this problem's A, Q, q, x0
  bool use_full_ = false;   // the last solve ran on full_ (W empty), not on reduced_
  bool full_factored_ = false;   // full_ holds the factors of the unconstrained problem
  bool reduced_built_ = false;   // red_ and reduced_'s factors hold this solve's last W
  QpWork own_work_;   // the null-space rebuilds and multipliers (the recursions count their own)
  double sigma_ = 0.0, viol_ = 0.0, excess_ = 0.0, neg_lam_ = 0.0, comp_ = 0.0;

  std::array<std::uint8_t, kMaxIpmSize> active_{};
  std::array<int, kMaxHorizon> mk_{};
  std::array<std::array<int, kMaxNu>, kMaxHorizon> rows_{};
  std::array<std::array<double, kMaxNu>, kMaxHorizon> c_{};
  std::array<SquareInput, kMaxHorizon> q_, t_;   // [Y Z] and T of the working rows' C'
  std::array<InputVector, kMaxHorizon> up_;
  SquareInput ct_, ru_;
  Eigen::HouseholderQR<SquareInput> qr_{kMaxNu, kMaxNu};
  InputVector y_, tmp_u_;
  IpmVector u_, v_, g_, lam_, gu_, w0_;

  bool have_prev_ = false;
  int prev_N_ = 0;
  std::array<int, kMaxHorizon> prev_nu_{}, prev_ng_{}, prev_begin_{}, prev_box_{}, prev_end_{};
  std::array<std::uint8_t, kMaxIpmSize> prev_active_{};
};

}  // namespace

struct ActiveSetQpSolver::Workspace {
  Engine<kMaxNx> mpc;                // nx = 13, the MPC's state
  Engine<Eigen::Dynamic> any;        // every other nx
};

ActiveSetQpSolver::ActiveSetQpSolver(const QpSolverOptions& options)
    : options_(options), ws_(std::make_unique<Workspace>()) {
  PreTouch(ws_.get(), sizeof(Workspace));
}

ActiveSetQpSolver::~ActiveSetQpSolver() = default;

QpResult ActiveSetQpSolver::Solve(const StagewiseQp& qp, StagewiseSolution& sol) {
  sol.Resize(qp);
  const QpResult result = qp.nx == kMaxNx ? ws_->mpc.Solve(qp, options_, sol)
                                          : ws_->any.Solve(qp, options_, sol);
  if (result.status == QpStatus::kNumericalFailure) sol.Resize(qp);
  return result;
}

}  // namespace alphred::qp
