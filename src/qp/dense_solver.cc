#include "qp/dense_solver.h"

#include <array>
#include <cmath>
#include <optional>

#include <Eigen/Cholesky>

#include "core/check.h"
#include "qp/mehrotra_ipm.h"

namespace alphred::qp {

namespace {

using internal::IpmVector;

// The dense QP for the interior-point driver (mehrotra_ipm.h). Rows: finite lower bounds
// (-z_i <= -lb_i), finite upper bounds (z_i <= ub_i), then per A row a finite lower
// (-a_i z <= -lbA_i) and a finite upper (a_i z <= ubA_i) row.
class DenseSystem {
 public:
  bool Setup(const DenseQp& qp) {
    qp_ = &qp;
    n_ = qp.n();
    mA_ = qp.mA();
    ALPHRED_CHECK(qp.g.size() == n_ && qp.lb.size() == n_ && qp.ub.size() == n_ &&
                      qp.lbA.size() == mA_ &&
                      qp.ubA.size() == mA_,
                  "dense QP sizes inconsistent");
    bool consistent = true;
    int m = 0;
    h_.resize(internal::kMaxIpmSize);
    for (int i = 0; i < n_; ++i) {
      if (qp.lb[i] > qp.ub[i]) consistent = false;
      if (std::isfinite(qp.lb[i])) AddRow(m, i, -1.0, -qp.lb[i]);
      if (std::isfinite(qp.ub[i])) AddRow(m, i, 1.0, qp.ub[i]);
    }
    box_end_ = m;
    for (int i = 0; i < mA_; ++i) {
      // Nonzero span of row i: condensed rows touch one stage's inputs only, so the row
      // products below cost O(span) instead of O(n).
      int first = 0, last = n_;
      while (first < n_ && qp.A()(i, first) == 0.0) ++first;
      while (last > first && qp.A()(i, last - 1) == 0.0) --last;
      span_begin_[i] = first;
      span_size_[i] = last - first;
      if (qp.lbA[i] > qp.ubA[i]) consistent = false;
      if (std::isfinite(qp.lbA[i])) AddRow(m, i, -1.0, -qp.lbA[i]);
      if (std::isfinite(qp.ubA[i])) AddRow(m, i, 1.0, qp.ubA[i]);
    }
    m_ = m;
    h_.conservativeResize(m);
    return consistent;
  }

  int n() const { return n_; }
  int m() const { return m_; }
  const IpmVector& h() const { return h_; }

  void Gu(const IpmVector& u, IpmVector& out) const {
    out.resize(m_);
    for (int r = 0; r < box_end_; ++r) out[r] = sign_[r] * u[index_[r]];
    for (int r = box_end_; r < m_; ++r) {
      const int i = index_[r];
      out[r] = sign_[r] * qp_->A().row(i).segment(span_begin_[i], span_size_[i]).dot(
                              u.segment(span_begin_[i], span_size_[i]));
    }
  }

  void AddGtv(const IpmVector& v, IpmVector& out) const {
    for (int r = 0; r < box_end_; ++r) out[index_[r]] += sign_[r] * v[r];
    for (int r = box_end_; r < m_; ++r) {
      const int i = index_[r];
      out.segment(span_begin_[i], span_size_[i]) +=
          (sign_[r] * v[r]) * qp_->A().row(i).segment(span_begin_[i], span_size_[i]).transpose();
    }
  }

  void Gradient(const IpmVector& u, IpmVector& out) const {
    out.resize(n_);
    out.noalias() = qp_->H() * u;
    out += qp_->g;
  }

  bool Factorize(const IpmVector& w) {
    auto kkt = kkt_.topLeftCorner(n_, n_);
    kkt = qp_->H();
    for (int r = 0; r < box_end_; ++r) kkt(index_[r], index_[r]) += w[r];
    if (m_ > box_end_) {
      // Both rows of a two-sided A row share a_i: weight w_lower + w_upper.
      ya_.setZero(mA_);
      for (int r = box_end_; r < m_; ++r) ya_[index_[r]] += w[r];
      // Rank-one updates on each row's span (a rank-k product would allocate in Eigen).
      for (int i = 0; i < mA_; ++i) {
        if (ya_[i] <= 0.0 || span_size_[i] == 0) continue;
        const int b = span_begin_[i], len = span_size_[i];
        kkt.block(b, b, len, len).selfadjointView<Eigen::Lower>().rankUpdate(
            qp_->A().row(i).segment(b, len).transpose(), ya_[i]);
      }
    }
    // In place on the n x n corner: no allocation.
    llt_.emplace(kkt);
    return llt_->info() == Eigen::Success;
  }

  void Solve(const IpmVector& rhs, IpmVector& du) const {
    du = rhs;
    llt_->solveInPlace(du);
    du = -du;
  }

  void Extract(const IpmVector& u, const IpmVector& lam, DenseSolution& sol) const {
    sol.z = u;
    sol.lam_lb.setZero(n_);
    sol.lam_ub.setZero(n_);
    sol.lam_lbA.setZero(mA_);
    sol.lam_ubA.setZero(mA_);
    for (int r = 0; r < box_end_; ++r) (sign_[r] < 0 ? sol.lam_lb : sol.lam_ub)[index_[r]] = lam[r];
    for (int r = box_end_; r < m_; ++r) {
      (sign_[r] < 0 ? sol.lam_lbA : sol.lam_ubA)[index_[r]] = lam[r];
    }
  }

 private:
  void AddRow(int& m, int index, double sign, double bound) {
    index_[m] = index;
    sign_[m] = sign;
    h_[m] = bound;
    ++m;
  }

  const DenseQp* qp_ = nullptr;
  int n_ = 0, mA_ = 0, m_ = 0, box_end_ = 0;
  std::array<int, internal::kMaxIpmSize> index_{};
  std::array<double, internal::kMaxIpmSize> sign_{};
  IpmVector h_;
  std::array<int, kMaxDenseRows> span_begin_{}, span_size_{};
  DenseRowsVector ya_;
  Eigen::MatrixXd kkt_ = Eigen::MatrixXd(kMaxDenseVars, kMaxDenseVars);
  std::optional<Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>>> llt_;
};

}  // namespace

struct DenseQpSolver::Workspace {
  DenseSystem system;
  internal::IpmState ipm;
};

DenseQpSolver::DenseQpSolver(const QpSolverOptions& options)
    : options_(options), ws_(std::make_unique<Workspace>()) {}

DenseQpSolver::~DenseQpSolver() = default;

QpResult DenseQpSolver::Solve(const DenseQp& qp, DenseSolution& sol) {
  QpResult result;
  DenseSystem& sys = ws_->system;
  sol.z.setZero(qp.n());
  sol.lam_lb.setZero(qp.n());
  sol.lam_ub.setZero(qp.n());
  sol.lam_lbA.setZero(qp.mA());
  sol.lam_ubA.setZero(qp.mA());
  if (!sys.Setup(qp)) {
    result.status = QpStatus::kInfeasible;
    return result;
  }
  const internal::IpmOutcome out = internal::SolveIpm(sys, options_, ws_->ipm);
  result.status = out.status;
  result.iterations = out.iterations;
  result.primal_residual = out.primal;
  result.dual_residual = out.dual;
  result.complementarity = out.complementarity;
  if (out.status == QpStatus::kNumericalFailure) {
    ws_->ipm.m_prev = -1;
    return result;
  }
  sys.Extract(ws_->ipm.u, ws_->ipm.lam, sol);
  result.objective = DenseObjective(qp, sol.z);
  const auto& lam = ws_->ipm.lam;
  if (lam.size() > 0) {
    const double thr = 1e-6 * std::max(1.0, lam.maxCoeff());
    result.num_active = static_cast<int>((lam.array() > thr).count());
  }
  if (!std::isfinite(result.objective)) {
    sol.z.setZero();
    result = QpResult{};
    result.status = QpStatus::kNumericalFailure;
    ws_->ipm.m_prev = -1;
  }
  return result;
}

CondensingQpSolver::CondensingQpSolver(const QpSolverOptions& options)
    : dense_solver_(options),
      dense_(std::make_unique<DenseQp>()),
      dense_sol_(std::make_unique<DenseSolution>()) {}

CondensingQpSolver::~CondensingQpSolver() = default;

QpResult CondensingQpSolver::Solve(const StagewiseQp& qp, StagewiseSolution& sol) {
  Condense(qp, *dense_);
  QpResult result = dense_solver_.Solve(*dense_, *dense_sol_);
  if (result.status == QpStatus::kNumericalFailure || result.status == QpStatus::kInfeasible) {
    sol.Resize(qp);
    return result;
  }
  ExpandDenseSolution(qp, *dense_sol_, sol);
  // The stagewise objective from the simulated trajectory, as the other backends report it.
  result.objective = StagewiseObjective(qp, sol);
  if (!std::isfinite(result.objective)) {
    sol.Resize(qp);
    result = QpResult{};
    result.status = QpStatus::kNumericalFailure;
  }
  return result;
}

}  // namespace alphred::qp
