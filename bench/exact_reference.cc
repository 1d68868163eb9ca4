#include "bench/exact_reference.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "qp/dense_qp.h"
#include "qp/dense_solver.h"

namespace alphred::qp {

namespace {

constexpr double kFeasTol = 1e-9;
constexpr int kMaxCorrections = 30;

QpSolverOptions TightOptions() {
  QpSolverOptions o;
  o.tolerance = 1e-12;
  o.max_iterations = 200;
  return o;
}

}  // namespace

struct ExactReference::Workspace {
  DenseQp dense;
  DenseSolution dense_sol;
  DenseQpSolver solver{TightOptions()};
};

ExactReference::ExactReference() : ws_(std::make_unique<Workspace>()) {}
ExactReference::~ExactReference() = default;

ExactReferenceResult ExactReference::Solve(const StagewiseQp& qp) {
  ExactReferenceResult out;
  DenseQp& d = ws_->dense;
  Condense(qp, d);
  const int n = d.n();
  // Rows G z <= h: -z_i <= -lb_i, z_i <= ub_i, -a z <= -lbA, a z <= ubA (finite ones only),
  // each with the interior point's multiplier and slack for the first guess.
  const QpResult ipm = ws_->solver.Solve(d, ws_->dense_sol);
  const DenseSolution& ds = ws_->dense_sol;
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> h;
  std::vector<char> active;
  const bool have_ipm = ipm.status == QpStatus::kConverged || ipm.status == QpStatus::kMaxIterations;
  auto add = [&](const Eigen::VectorXd& g, double hi, double lam) {
    rows.push_back(g);
    h.push_back(hi);
    const double slack = hi - (have_ipm ? g.dot(ds.z.head(n)) : 0.0);
    active.push_back(have_ipm && lam > slack ? 1 : 0);
  };
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e[i] = 1.0;
    if (std::isfinite(d.lb[i])) add(-e, -d.lb[i], ds.lam_lb[i]);
    if (std::isfinite(d.ub[i])) add(e, d.ub[i], ds.lam_ub[i]);
  }
  for (int i = 0; i < d.mA(); ++i) {
    const Eigen::VectorXd a = d.A().row(i).transpose();
    if (std::isfinite(d.lbA[i])) add(-a, -d.lbA[i], ds.lam_lbA[i]);
    if (std::isfinite(d.ubA[i])) add(a, d.ubA[i], ds.lam_ubA[i]);
  }
  const int m = static_cast<int>(rows.size());
  const Eigen::MatrixXd H = d.H();
  const Eigen::VectorXd g = d.g.head(n);
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success) return out;
  const Eigen::VectorXd hinv_g = llt.solve(g);

  Eigen::VectorXd z, lam_w;
  std::vector<int> w;
  for (int pass = 0; pass <= kMaxCorrections; ++pass) {
    w.clear();
    for (int r = 0; r < m; ++r) {
      if (active[r]) w.push_back(r);
    }
    const int mw = static_cast<int>(w.size());
    Eigen::MatrixXd gw(mw, n);
    Eigen::VectorXd hw(mw);
    for (int j = 0; j < mw; ++j) {
      gw.row(j) = rows[w[j]].transpose();
      hw[j] = h[w[j]];
    }
    // lam from the Schur complement (least squares if W is dependent), then z.
    const Eigen::MatrixXd hinv_gwt = llt.solve(gw.transpose());
    const Eigen::MatrixXd schur = gw * hinv_gwt;
    lam_w = mw > 0 ? Eigen::VectorXd(schur.colPivHouseholderQr().solve(-hw - gw * hinv_g))
                   : Eigen::VectorXd();
    z = -hinv_g - hinv_gwt * lam_w;
    // Primal-dual active-set step, as the backend's (rows out with lam < 0, violated in).
    double lam_scale = 1.0;
    for (int j = 0; j < mw; ++j) lam_scale = std::max(lam_scale, std::abs(lam_w[j]));
    int changes = 0;
    for (int j = 0; j < mw; ++j) {
      if (lam_w[j] < -kFeasTol * lam_scale) {
        active[w[j]] = 0;
        ++changes;
      }
    }
    for (int r = 0; r < m; ++r) {
      if (!active[r] && rows[r].dot(z) - h[r] > kFeasTol * std::max(1.0, std::abs(h[r]))) {
        active[r] = 1;
        ++changes;
      }
    }
    out.corrections = pass;
    if (changes == 0) {
      out.verified = true;
      break;
    }
  }
  out.active_rows = static_cast<int>(w.size());
  out.z = z;
  return out;
}

}  // namespace alphred::qp
