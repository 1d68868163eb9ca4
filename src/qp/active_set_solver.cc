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
#include "qp/schur_complement.h"
#include "qp/stagewise_system.h"

namespace alphred::qp {

namespace {

using internal::IpmVector;
using internal::kMaxIpmSize;
using internal::StagewiseSystem;
using SquareInput = CappedMatrix<kMaxNu, kMaxNu>;
using InputsVector = CappedVector<kMaxDenseVars>;   // [u_0; ...; u_{N-1}]
using internal::kMaxSchurColumns;

// Working-set changes before the interior point takes over (measured on the recorded trot:
// warm-started solves settle in 1-3).
constexpr int kMaxChanges = 12;
// A working row whose QR diagonal is below this fraction of its own norm is (nearly) a
// combination of the rows before it: it stays out of W.
constexpr double kRankTolerance = 1e-8;
constexpr double kEps = 2.220446049250313e-16;
// A Schur step whose pivots of the scaled Schur matrix (schur_complement.h) are below this, or a
// stationarity residual whose share of the error bound (|e| / sigma, active_set_solver.h)
// exceeds this fraction of solution_tolerance, send the step to a refactorization.
constexpr double kSchurPivotTolerance = 1e-10;
constexpr double kSchurResidualShare = 1e-3;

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
    base_valid_ = false;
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
  // A row that entered or left the base working set W0 of a Schur step: its stage, its
  // index among W0's rows of the stage (when it left), its response's slot in resp_.
  struct Change {
    int row, stage;
    bool entered;
    int pos, slot;
  };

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
    if (!u_.allFinite() || !g_.allFinite()) return false;
    SetBase(true);
    return true;
  }

  // The working set active_ was just solved by a factorization (full_'s with W empty, or
  // reduced_'s): it is the base W0 of the Schur steps that follow.
  void SetBase(bool full) {
    base_valid_ = true;
    base_full_ = full;
    std::copy(active_.begin(), active_.begin() + m_, base_active_.begin());
    u_base_ = u_;
    lam_base_ = lam_;
    schur_.Clear();
    used_slots_ = 0;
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
    if (opt_->schur_working_set_steps && base_valid_ && SchurStep(qp)) return true;
    base_valid_ = false;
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
    if (!u_.allFinite() || !lam_.allFinite()) return false;
    SetBase(false);
    return true;
  }

  // Working-set steps against the base factorization (schur_complement.h). With
  // K0 = [H G0'; G0 0] the KKT matrix of the base working set W0 (factorized: full_'s recursion
  // when W0 is empty, else reduced_'s in W0's null space) and z0 = (u0, lam0) its solution, a
  // row j that entered W0 since adds the column b_j = [g_j; 0] with right-hand side h_j, a row
  // that left it b_j = [0; e_j] with 0 (its multiplier held at zero, its equation freed by the
  // slack s_j). The current working set's KKT solution is
  //   z = z0 - sum_j K0^{-1} b_j s_j,   S s = B' z0 - c,   S = B' K0^{-1} B,
  // s_j the multiplier of an entered row. Each K0^{-1} b_j is one Riccati solve through the
  // kept factors (a row that left adds a Hessian product for its particular part
  // p = Y T^{-T} e_i), where a refactorization redoes the changed stage and every stage below
  // it: the recorded trot's later passes change rows of the last stage, the top of the
  // backward recursion, so they refactorized every stage.
  //
  // Returns false (the caller refactorizes) when the step would cost more flops than the
  // refactorization, needs more than kMaxSchurColumns changes, or is numerically doubtful.
  bool SchurStep(const StagewiseQp& qp) {
    if (!(sigma_ > 0.0) || std::isinf(sigma_)) return false;
    // Changes no longer wanted leave the set.
    for (int j = schur_.size() - 1; j >= 0; --j) {
      const Change& c = changes_[j];
      if (c.entered == (active_[c.row] != 0)) continue;
      schur_.Remove(j);
      used_slots_ &= ~(1u << c.slot);
      for (int i = j; i < schur_.size(); ++i) changes_[i] = changes_[i + 1];
    }
    // The new changes against W0 and the highest stage that differs from it.
    int pending = 0, top = -1, left_total = 0;
    for (int k = 0; k < N_; ++k) {
      for (int r = full_.row_begin(k); r < full_.row_begin(k + 1); ++r) {
        if (active_[r] == base_active_[r]) continue;
        top = k;
        if (!active_[r]) ++left_total;
        if (InSchurSet(r)) continue;
        if (schur_.size() + pending == kMaxSchurColumns) return false;
        pending_[pending++] = Change{r, k, active_[r] != 0, active_[r] ? -1 : BasePosition(k, r), -1};
      }
    }
    if (!SchurIsCheaper(qp, pending, left_total, top)) return false;
    pending = RejectDependentEntering(qp, pending);

    // The new columns: K0^{-1} b_j's u-part, and S's new row against the set and itself.
    for (int p = 0; p < pending; ++p) {
      Change c = pending_[p];
      c.slot = 0;
      while (used_slots_ & (1u << c.slot)) ++c.slot;
      InputsVector& uj = resp_[c.slot];
      if (!Response(qp, c, uj)) return false;
      if (left_total > 0) full_.ApplyHessian(uj, hu_);   // for the left rows' multipliers
      const int n = schur_.size();
      for (int i = 0; i < n; ++i) scol_[i] = Entry(qp, changes_[i], c, uj);
      const double diag = Entry(qp, c, c, uj);
      schur_.Append(scol_.data(), diag);
      changes_[n] = c;
      used_slots_ |= 1u << c.slot;
      ++own_work_.schur_columns;
    }

    // S s = B' z0 - c: an entered row's excess at u0, a left row's base multiplier.
    const int n = schur_.size();
    for (int i = 0; i < n; ++i) {
      const Change& c = changes_[i];
      srhs_[i] = c.entered ? RowTimes(qp, c.stage, c.row, u_base_, full_.u_begin(c.stage)) - full_.h()[c.row]
                           : lam_base_[c.row];
    }
    own_work_.flops += n * n * n / 1.5 + 2.0 * n * n;
    if (!schur_.Solve(srhs_.data(), sx_.data(), kSchurPivotTolerance)) return false;
    u_ = u_base_;
    for (int i = 0; i < n; ++i) u_.head(full_.n()) -= sx_[i] * resp_[changes_[i].slot].head(full_.n());
    own_work_.flops += 2.0 * n * full_.n();

    // x, pi and grad F at u; the multipliers: s_j for the entered rows, T lam = -Y' (grad F +
    // the entered rows' G' lam) for W0's rows of each stage (the left ones held at zero).
    use_full_ = true;
    full_.Gradient(u_, grad_);
    lam_.setZero(m_);
    for (int i = 0; i < n; ++i) {
      if (changes_[i].entered) lam_[changes_[i].row] = sx_[i];
    }
    if (!base_full_) {
      for (int k = 0; k < N_; ++k) {
        const int mk = mk_[k];
        if (mk == 0) continue;
        const QpStage& s = qp.stages[k];
        const int nu = s.nu();
        tmp_u_ = grad_.segment(full_.u_begin(k), nu);
        for (int i = 0; i < n; ++i) {
          const Change& c = changes_[i];
          if (!c.entered || c.stage != k) continue;
          gk_.resize(nu);
          RowVector(s, k, c.row, gk_);
          tmp_u_ += sx_[i] * gk_;
        }
        y_.resize(mk);
        y_.noalias() = q_[k].leftCols(mk).transpose().lazyProduct(tmp_u_);
        y_ = -y_;
        BackSubstituteT(k);
        for (int i = 0; i < mk; ++i) {
          const int r = rows_[k][i];
          if (active_[r]) lam_[r] = y_[i];
        }
        own_work_.flops += 2.0 * nu * mk + mk * mk;
      }
    }
    // The stationarity residual e = grad F + G_W' lam (in full: the steps' rounding).
    g_ = grad_;
    full_.AddGtv(lam_, g_);
    if (!u_.allFinite() || !lam_.allFinite() || !g_.allFinite()) return false;
    return g_.norm() <= kSchurResidualShare * opt_->solution_tolerance * sigma_;
  }

  bool InSchurSet(int r) const {
    for (int i = 0; i < schur_.size(); ++i) {
      if (changes_[i].row == r) return true;
    }
    return false;
  }

  // Index of W0's row r among stage k's working rows (rows_[k], reduced_'s null space).
  int BasePosition(int k, int r) const {
    for (int i = 0; i < mk_[k]; ++i) {
      if (rows_[k][i] == r) return i;
    }
    return -1;
  }

  // Flop estimates of qp_types.h (nnz of A taken as 2 nx, the MPC's 14 at nx = 13): the
  // refactorization of stages top..0 with its solve and two rollouts, against one solve per
  // new column (+ a Hessian product when rows left W0, + another for a left row's particular
  // part) and the final rollout.
  bool SchurIsCheaper(const StagewiseQp& qp, int pending, int left_total, int top) const {
    const double nx = qp.nx, nnz = 2.0 * qp.nx;
    double solve = 0.0, roll = 0.0, refactor = 0.0;
    for (int k = 0; k < N_; ++k) {
      const double nu = qp.stages[k].nu() - (base_full_ ? 0 : mk_[k]);   // the kept recursion's
      solve += 8.0 * nx * nu + 2.0 * nu * nu + 4.0 * nnz;
      roll += 4.0 * nx * nu + 2.0 * nx * nx + 2.0 * nu * nu + 4.0 * nnz + 2.0 * nx;
      if (k <= top) {
        refactor += 4.0 * nx * nx * nu + 3.0 * nx * nu * nu + nu * nu * nu / 3.0 + 4.0 * nx * nnz +
                    3.0 * nx * nx;
      }
    }
    refactor += solve + 2.0 * roll;
    double schur = roll;
    for (int p = 0; p < pending; ++p) {
      schur += solve + (left_total > 0 ? roll : 0.0) + (pending_[p].entered ? 0.0 : roll);
    }
    return schur < refactor;
  }

  // An entering row that would make its stage's working rows (nearly) dependent stays out of
  // W, as in SolveEqp: the stage's other working rows first, then its new ones, in one QR.
  // Returns the pending count left.
  int RejectDependentEntering(const StagewiseQp& qp, int pending) {
    for (int k = 0; k < N_; ++k) {
      int fresh = 0;
      for (int p = 0; p < pending; ++p) fresh += pending_[p].entered && pending_[p].stage == k;
      if (fresh == 0) continue;
      const QpStage& s = qp.stages[k];
      const int nu = s.nu();
      bool retry = true;
      while (retry) {
        retry = false;
        ct_.resize(nu, nu);
        int cols = 0, kept = 0;
        for (int r = full_.row_begin(k); r < full_.row_begin(k + 1); ++r) {
          if (!active_[r] || IsPendingEntered(r, pending)) continue;
          if (cols < nu) RowVector(s, k, r, ct_.col(cols++));
        }
        kept = cols;
        int order[kMaxNu];
        for (int p = 0; p < pending; ++p) {
          const Change& c = pending_[p];
          if (!c.entered || c.stage != k) continue;
          if (cols == nu) {   // more rows than inputs: dependent
            active_[c.row] = 0;
            pending = DropPending(p--, pending);
            continue;
          }
          order[cols - kept] = p;
          RowVector(s, k, c.row, ct_.col(cols++));
        }
        if (cols == kept) break;
        auto cc = ct_.leftCols(cols);
        qr_.compute(cc);
        for (int j = kept; j < cols; ++j) {
          if (std::abs(qr_.matrixQR()(j, j)) > kRankTolerance * cc.col(j).norm()) continue;
          active_[pending_[order[j - kept]].row] = 0;
          pending = DropPending(order[j - kept], pending);
          retry = true;
          break;
        }
        own_work_.flops += 2.0 * cols * cols * (nu - cols / 3.0);
      }
    }
    return pending;
  }

  bool IsPendingEntered(int r, int pending) const {
    for (int p = 0; p < pending; ++p) {
      if (pending_[p].entered && pending_[p].row == r) return true;
    }
    return false;
  }

  int DropPending(int p, int pending) {
    for (int i = p; i + 1 < pending; ++i) pending_[i] = pending_[i + 1];
    return pending - 1;
  }

  // uj = the u-part of K0^{-1} b_j (see SchurStep).
  bool Response(const StagewiseQp& qp, const Change& c, InputsVector& uj) {
    const QpStage& s = qp.stages[c.stage];
    const int nu = s.nu();
    const int ub = full_.u_begin(c.stage);
    if (base_full_) {
      // H u = g_j: u = -Solve(g_j).
      rhs_.setZero(full_.n());
      RowVector(s, c.stage, c.row, rhs_.segment(ub, nu));
      full_.Solve(rhs_, sol_);
      uj = -sol_;
      own_work_.flops += full_.n();
      return uj.allFinite();
    }
    rhs_.setZero(reduced_.n());
    if (c.entered) {
      // u = Z v, Z'H Z v = Z' g_j: v = -Solve(Z' g_j).
      gk_.resize(nu);
      RowVector(s, c.stage, c.row, gk_);
      ProjectToV(c.stage, gk_);
      reduced_.Solve(rhs_, sol_);
      sol_ = -sol_;
      ExpandV(qp, sol_, uj);
      return uj.allFinite();
    }
    // p = Y T^{-T} e_i on stage k, u = p + Z v with Z'H Z v = -Z'H p: v = Solve(Z'H p).
    const int mk = mk_[c.stage];
    y_.setZero(mk);
    y_[c.pos] = 1.0;
    for (int i = 0; i < mk; ++i) {   // T' y = e_i (lower)
      double v = y_[i];
      for (int p = 0; p < i; ++p) v -= t_[c.stage](p, i) * y_[p];
      y_[i] = v / t_[c.stage](i, i);
    }
    uj.setZero(full_.n());
    uj.segment(ub, nu).noalias() = q_[c.stage].leftCols(mk).lazyProduct(y_);
    full_.ApplyHessian(uj, hu_, c.stage);
    for (int k = 0; k < N_; ++k) ProjectToV(k, hu_.segment(full_.u_begin(k), qp.stages[k].nu()));
    reduced_.Solve(rhs_, sol_);
    tmp_n_ = uj;
    ExpandV(qp, sol_, uj);
    uj += tmp_n_;
    own_work_.flops += 2.0 * nu * mk + mk * mk + 2.0 * full_.n();
    return uj.allFinite();
  }

  // rhs_'s stage k in v (reduced_'s inputs) += Z_k' g (g itself on stages without W0 rows).
  template <class V>
  void ProjectToV(int k, const V& g) {
    const int mk = mk_[k];
    const int nu = static_cast<int>(g.size());
    auto out = rhs_.segment(reduced_.u_begin(k), nu - mk);
    if (mk == 0) {
      out += g;
    } else {
      out.noalias() += q_[k].rightCols(nu - mk).transpose().lazyProduct(g);
      own_work_.flops += 2.0 * nu * (nu - mk);
    }
  }

  // u = Z v stage by stage.
  void ExpandV(const StagewiseQp& qp, const IpmVector& v, InputsVector& u) {
    u.resize(full_.n());
    for (int k = 0; k < N_; ++k) {
      const int nu = qp.stages[k].nu(), mk = mk_[k];
      auto uk = u.segment(full_.u_begin(k), nu);
      const auto vk = v.segment(reduced_.u_begin(k), nu - mk);
      if (mk == 0) {
        uk = vk;
      } else {
        uk.noalias() = q_[k].rightCols(nu - mk).lazyProduct(vk);
        own_work_.flops += 2.0 * nu * (nu - mk);
      }
    }
  }

  // S(i, j) = b_i' K0^{-1} b_j with uj the response's u-part (and hu_ = H uj when rows left):
  // g_i' uj for an entered row i, its multiplier's component for a left one,
  // T lam = Y'(g_b - H uj) on its stage (g_b: b_j's gradient part there).
  double Entry(const StagewiseQp& qp, const Change& ci, const Change& cj, const InputsVector& uj) {
    const int k = ci.stage;
    const QpStage& s = qp.stages[k];
    if (ci.entered) return RowTimes(qp, k, ci.row, uj, full_.u_begin(k));
    const int mk = mk_[k];
    tmp_u_ = -hu_.segment(full_.u_begin(k), s.nu());
    if (cj.entered && cj.stage == k) {
      gk_.resize(s.nu());
      RowVector(s, k, cj.row, gk_);
      tmp_u_ += gk_;
    }
    y_.resize(mk);
    y_.noalias() = q_[k].leftCols(mk).transpose().lazyProduct(tmp_u_);
    BackSubstituteT(k);
    own_work_.flops += 2.0 * s.nu() * mk + mk * mk;
    return y_[ci.pos];
  }

  // y_ <- T_k^{-1} y_ (upper triangular).
  void BackSubstituteT(int k) {
    const int mk = mk_[k];
    for (int i = mk - 1; i >= 0; --i) {
      double v = y_[i];
      for (int p = i + 1; p < mk; ++p) v -= t_[k](i, p) * y_[p];
      y_[i] = v / t_[k](i, i);
    }
  }

  // g_r' u_k for row r of stage k (u_k at offset ub of u).
  template <class V>
  double RowTimes(const StagewiseQp& qp, int k, int r, const V& u, int ub) const {
    if (r < full_.box_end(k)) return full_.row_sign(r) * u[ub + full_.row_index(r)];
    const QpStage& s = qp.stages[k];
    return s.D.row(full_.row_index(r)).dot(u.segment(ub, s.nu()));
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
    base_valid_ = false;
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

  // Schur steps (SchurStep): the base W0 and its solution, the changes since.
  bool base_valid_ = false;   // a factorization of base_active_'s problem is kept
  bool base_full_ = false;    // it is full_'s (W0 empty), else reduced_'s
  std::array<std::uint8_t, kMaxIpmSize> base_active_{};
  IpmVector u_base_, lam_base_, grad_, rhs_, sol_, hu_;
  InputsVector tmp_n_;
  internal::SchurSystem schur_;
  std::array<Change, kMaxSchurColumns> changes_, pending_;
  std::array<InputsVector, kMaxSchurColumns> resp_;   // K0^{-1} b_j's u-part, by slot
  std::uint32_t used_slots_ = 0;
  std::array<double, kMaxSchurColumns> scol_{}, srhs_{}, sx_{};
  InputVector gk_;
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
