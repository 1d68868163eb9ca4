#include "plan/zmp_qp.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "qp/dense_qp.h"
#include "qp/dense_solver.h"

namespace alphred::plan {
namespace {

// Load variables before the terminal rows are eliminated.
constexpr int kMaxLoadVars = qp::kMaxDenseVars + 4;
constexpr int kStateRows = 4 * (kMaxPlanSegments + 1);   // [r_x, v_x, r_y, v_y] per boundary

using TerminalRows = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxLoadVars, 4>;
using TerminalQr = Eigen::HouseholderQR<TerminalRows>;
using RowWork = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, qp::kMaxDenseRows>;

// M <- H_i M for the Householder reflector H_i = I - tau_i v_i v_i' of `qr` (v_i = e_i + the
// essential part below the diagonal of column i), on the first n rows of M. No allocation.
template <class Mat>
void ApplyReflector(const TerminalQr& qr, int n, int i, Mat& M, RowWork& w) {
  const int tail = n - i - 1, cols = static_cast<int>(M.cols());
  const double tau = qr.hCoeffs()[i];
  const auto ess = qr.matrixQR().col(i).segment(i + 1, tail);
  w.resize(cols);
  for (int j = 0; j < cols; ++j) w[j] = M(i, j) + ess.dot(M.col(j).segment(i + 1, tail));
  for (int j = 0; j < cols; ++j) {
    M(i, j) -= tau * w[j];
    M.col(j).segment(i + 1, tail) -= (tau * w[j]) * ess;
  }
}

// Q' M and Q M with Q = H_0 H_1 H_2 H_3 (Q' = H_3 H_2 H_1 H_0, the reflectors are symmetric).
template <class Mat>
void ApplyQt(const TerminalQr& qr, int n, Mat&& M, RowWork& w) {
  for (int i = 0; i < 4; ++i) ApplyReflector(qr, n, i, M, w);
}
template <class Mat>
void ApplyQ(const TerminalQr& qr, int n, Mat&& M, RowWork& w) {
  for (int i = 3; i >= 0; --i) ApplyReflector(qr, n, i, M, w);
}

}  // namespace

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kBadTimeline: return "bad_timeline";
    case PlanStatus::kTooLarge: return "too_large";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kSolverFailure: return "solver_failure";
  }
  return "?";
}

struct ZmpQpPlanner::Workspace {
  SupportTimeline timeline;
  std::array<SegmentDynamics, kMaxPlanSegments> dyn{};
  std::array<int, kMaxPlanSegments> off{}, m{};
  std::array<std::array<int, kNumLimbs>, kMaxPlanSegments> stance{};
  std::array<Vec2, kMaxPlanSegments> u0{};
  // U[k](d, i): d u_d / d y_i on segment k.
  std::array<Eigen::Matrix<double, 2, kNumLimbs>, kMaxPlanSegments> U{};
  Eigen::MatrixXd S{kStateRows, kMaxLoadVars};   // state = c + S y
  Eigen::VectorXd c{kStateRows};
  Eigen::MatrixXd H{kMaxLoadVars, kMaxLoadVars};
  Eigen::VectorXd g{kMaxLoadVars};
  Eigen::MatrixXd J{3, kMaxLoadVars}, GJ{3, kMaxLoadVars};
  // Fixed capacity, so the QR needs no heap; Q is applied reflector by reflector.
  TerminalQr qr{kMaxLoadVars, 4};
  TerminalRows Et;
  Eigen::MatrixXd M1{kMaxLoadVars, kMaxLoadVars}, M2{kMaxLoadVars, kMaxLoadVars};
  Eigen::MatrixXd T{kMaxLoadVars, qp::kMaxDenseRows};
  RowWork work;
  Eigen::VectorXd yp{kMaxLoadVars}, y{kMaxLoadVars}, tmp{kMaxLoadVars};
  Eigen::MatrixXd Arow{qp::kMaxDenseRows, kMaxLoadVars};
  Eigen::VectorXd lo{qp::kMaxDenseRows}, hi{qp::kMaxDenseRows}, tmp_rows{qp::kMaxDenseRows};
  qp::DenseQp qp;
  qp::DenseSolution sol;
  std::unique_ptr<qp::DenseQpSolver> solver;
};

ZmpQpPlanner::ZmpQpPlanner(const qp::QpSolverOptions& options)
    : options_(options), ws_(std::make_unique<Workspace>()) {
  ws_->solver = std::make_unique<qp::DenseQpSolver>(options_);
}

ZmpQpPlanner::~ZmpQpPlanner() = default;

const SupportTimeline& ZmpQpPlanner::timeline() const { return ws_->timeline; }

PlanResult ZmpQpPlanner::Solve(const PlanProblem& pb, ComPlan* plan) {
  PlanResult res;
  Workspace& w = *ws_;
  SupportTimeline& tl = w.timeline;
  if (BuildSupportTimeline(pb, &tl) != TimelineStatus::kOk) {
    res.status = PlanStatus::kBadTimeline;
    return res;
  }
  const int N = tl.num_segments;

  // Load variables y (D (3.19) eliminated) and the CoP's dependence on them.
  int n = 0;
  for (int k = 0; k < N; ++k) {
    const Segment& s = tl.segments[k];
    w.m[k] = 0;
    for (int j = 0; j < kNumLimbs; ++j) {
      if (s.contact[j]) w.stance[k][w.m[k]++] = j;
    }
    w.off[k] = n;
    w.U[k].setZero();
    w.u0[k].setZero();
    if (w.m[k] > 0) {
      const int last = w.stance[k][w.m[k] - 1];
      const Vec2 p_last = pb.feet[last].Foothold(s.foothold[last]).head<2>();
      w.u0[k] = p_last;
      for (int i = 0; i + 1 < w.m[k]; ++i) {
        const int j = w.stance[k][i];
        w.U[k].col(i) = pb.feet[j].Foothold(s.foothold[j]).head<2>() - p_last;
      }
      n += w.m[k] - 1;
    }
  }
  res.num_variables = n - 4;
  if (n > kMaxLoadVars) {
    res.status = PlanStatus::kTooLarge;
    return res;
  }
  if (n < 4) {   // the final state D (3.12) cannot be reached in general
    res.status = PlanStatus::kInfeasible;
    return res;
  }

  // Condensing: states, acceleration cost D (3.8) and loading cost D (3.10).
  auto S = w.S.topLeftCorner(4 * (N + 1), n);
  auto c = w.c.head(4 * (N + 1));
  auto H = w.H.topLeftCorner(n, n);
  auto g = w.g.head(n);
  S.setZero();
  c.setZero();
  H.setZero();
  g.setZero();
  c.segment<4>(0) << pb.r0_P_m.x(), pb.v0_P_mps.x(), pb.r0_P_m.y(), pb.v0_P_mps.y();
  const double ta = pb.weights.theta_a, tload = pb.weights.theta_l;
  for (int k = 0; k < N; ++k) {
    const Segment& s = tl.segments[k];
    w.dyn[k] = MakeSegmentDynamics(s.duration_s, s.omega2);
    const SegmentDynamics& dy = w.dyn[k];
    const int nv = std::max(w.m[k] - 1, 0);
    const int cols = w.off[k] + nv;   // later columns are still zero (causality)
    const Eigen::Matrix3d G = AccelGram(s.duration_s);
    for (int d = 0; d < 2; ++d) {
      const int r = 4 * k + 2 * d, nx = 4 * (k + 1) + 2 * d;
      for (int e = 0; e < 2; ++e) {
        c[nx + e] = dy.Phi(e, 0) * c[r] + dy.Phi(e, 1) * c[r + 1] + dy.Phi(e, 2) * w.u0[k][d];
        S.row(nx + e).head(cols) = dy.Phi(e, 0) * S.row(r).head(cols) + dy.Phi(e, 1) * S.row(r + 1).head(cols);
        for (int i = 0; i < nv; ++i) S(nx + e, w.off[k] + i) += dy.Phi(e, 2) * w.U[k](d, i);
      }
      if (ta > 0.0) {
        // Products one at a time into preallocated blocks: Eigen would heap-allocate the
        // temporaries of a combined expression.
        auto J = w.J.topLeftCorner(3, cols);
        auto GJ = w.GJ.topLeftCorner(3, cols);
        J.noalias() = dy.K.col(0) * S.row(r).head(cols);
        J.noalias() += dy.K.col(1) * S.row(r + 1).head(cols);
        for (int i = 0; i < nv; ++i) J.col(w.off[k] + i) += dy.K.col(2) * w.U[k](d, i);
        const Eigen::Vector3d j0 = dy.K.col(0) * c[r] + dy.K.col(1) * c[r + 1] + dy.K.col(2) * w.u0[k][d];
        const Eigen::Matrix<double, 3, 3> G2 = 2.0 * ta * G;
        GJ.noalias() = G2 * J;
        H.topLeftCorner(cols, cols).noalias() += J.transpose() * GJ;
        g.head(cols).noalias() += J.transpose() * (G2 * j0);
      }
    }
    if (nv > 0) {
      const double wl = 2.0 * tload * s.duration_s;
      const double lam_last = s.lambda_star[w.stance[k][w.m[k] - 1]];
      for (int i = 0; i < nv; ++i) {
        for (int i2 = 0; i2 < nv; ++i2) H(w.off[k] + i, w.off[k] + i2) += wl * ((i == i2 ? 1.0 : 0.0) + 1.0);
        g[w.off[k] + i] += wl * (-s.lambda_star[w.stance[k][i]] - (1.0 - lam_last));
      }
    }
  }

  // Final state D (3.12): E y = b with E = S's last four rows; y = y_p + Z w.
  w.Et.resize(n, 4);
  w.Et = S.bottomRows(4).transpose();
  Eigen::Vector4d b;
  b << pb.rf_P_m.x() - c[4 * N], pb.vf_P_mps.x() - c[4 * N + 1], pb.rf_P_m.y() - c[4 * N + 2],
      pb.vf_P_mps.y() - c[4 * N + 3];
  auto& qr = w.qr;
  qr.compute(w.Et);
  const auto R = qr.matrixQR().topLeftCorner(4, 4).triangularView<Eigen::Upper>();
  double rmax = 0.0;
  for (int i = 0; i < 4; ++i) rmax = std::max(rmax, std::abs(qr.matrixQR()(i, i)));
  for (int i = 0; i < 4; ++i) {
    if (!(std::abs(qr.matrixQR()(i, i)) > 1e-10 * rmax)) {
      res.status = PlanStatus::kInfeasible;   // the loads cannot steer the final state
      return res;
    }
  }
  const Eigen::Vector4d z4 = R.transpose().solve(b);
  // y = Q [z4; w]: y_p = Q [z4; 0] and Z = Q's last n - 4 columns, never formed.
  auto yp = w.yp.head(n);
  yp.setZero();
  yp.head<4>() = z4;
  ApplyQ(qr, n, yp, w.work);
  const int nr = n - 4;

  // Rows on y: D (3.18) and D (3.17).
  int rows = 0;
  auto add_row = [&](double lo, double hi) {
    w.lo[rows] = lo;
    w.hi[rows] = hi;
    w.Arow.row(rows).head(n).setZero();
    return w.Arow.row(rows++).head(n);
  };
  int max_rows = 0;
  for (int k = 0; k < N; ++k) max_rows += (w.m[k] >= 2 ? w.m[k] : 0) + (k > 0 ? 2 * kNumLimbs : 0);
  if (nr > qp::kMaxDenseVars || max_rows > qp::kMaxDenseRows || max_rows > w.Arow.rows()) {
    res.status = PlanStatus::kTooLarge;
    return res;
  }
  for (int k = 0; k < N; ++k) {
    if (w.m[k] < 2) continue;
    for (int i = 0; i + 1 < w.m[k]; ++i) add_row(0.0, 1.0)(w.off[k] + i) = 1.0;
    auto row = add_row(-1.0, 0.0);
    for (int i = 0; i + 1 < w.m[k]; ++i) row(w.off[k] + i) = -1.0;
  }
  for (int k = 1; k < N; ++k) {
    const Segment& prev = tl.segments[k - 1];
    const Segment& cur = tl.segments[k];
    for (int j = 0; j < kNumLimbs; ++j) {
      if (!cur.contact[j] && !prev.contact[j]) continue;
      const int idx = cur.contact[j] ? cur.foothold[j] : prev.foothold[j];
      const Vec2 p = pb.feet[j].Foothold(idx).head<2>();
      for (int d = 0; d < 2; ++d) {
        const int r = 4 * k + 2 * d;
        const double v = pb.v_nominal_P_m[j][d], half = pb.kinematic_half_box_m[d];
        add_row(v - half - p[d] + c[r], v + half - p[d] + c[r]) = -S.row(r);
      }
    }
  }
  res.num_constraints = rows;

  // The reduced dense QP in w: Z' H Z = (Q' (Q' H)')[4:, 4:] (H symmetric), Z'(H y_p + g),
  // A Z = ((Q' A')[4:, :])'.
  w.qp.Resize(nr, rows);
  auto M1 = w.M1.topLeftCorner(n, n);
  auto M2 = w.M2.topLeftCorner(n, n);
  M1 = H;
  ApplyQt(qr, n, M1, w.work);
  M2 = M1.transpose();
  ApplyQt(qr, n, M2, w.work);
  w.qp.H() = M2.bottomRightCorner(nr, nr);
  auto v = w.tmp.head(n);
  v = g;
  v.noalias() += H * yp;
  ApplyQt(qr, n, v, w.work);
  w.qp.g = v.tail(nr);
  const auto A = w.Arow.topLeftCorner(rows, n);
  auto T = w.T.topLeftCorner(n, rows);
  T = A.transpose();
  ApplyQt(qr, n, T, w.work);
  w.qp.A() = T.bottomRows(nr).transpose();
  w.tmp_rows.head(rows).noalias() = A * yp;
  w.qp.lbA = w.lo.head(rows) - w.tmp_rows.head(rows);
  w.qp.ubA = w.hi.head(rows) - w.tmp_rows.head(rows);
  const qp::QpResult qr_res = w.solver->Solve(w.qp, w.sol);
  res.iterations = qr_res.iterations;
  if (qr_res.status != qp::QpStatus::kConverged) {
    res.status = qr_res.status == qp::QpStatus::kInfeasible ? PlanStatus::kInfeasible : PlanStatus::kSolverFailure;
    return res;
  }
  auto y = w.y.head(n);
  y.head<4>() = z4;
  y.tail(nr) = w.sol.z;
  ApplyQ(qr, n, y, w.work);

  // The plan: loads from y, coefficients by the segment dynamics from the initial state.
  InitPlanFromTimeline(pb, tl, plan);
  Eigen::Matrix<double, 2, 2> X;   // X(d, 0) = r_d, X(d, 1) = r_d'
  X << pb.r0_P_m.x(), pb.v0_P_mps.x(), pb.r0_P_m.y(), pb.v0_P_mps.y();
  for (int k = 0; k < N; ++k) {
    ComPlanSegment& ps = plan->segments[k];
    const int mk = w.m[k];
    double sum = 0.0;
    for (int i = 0; i + 1 < mk; ++i) {
      ps.lambda[w.stance[k][i]] = y[w.off[k] + i];
      sum += y[w.off[k] + i];
    }
    if (mk > 0) ps.lambda[w.stance[k][mk - 1]] = 1.0 - sum;
    Vec2 u = w.u0[k];
    for (int i = 0; i + 1 < mk; ++i) u += w.U[k].col(i) * y[w.off[k] + i];
    const Basis bT = BasisAt(ps.duration_s), bdT = BasisRateAt(ps.duration_s);
    for (int d = 0; d < 2; ++d) {
      ps.a(d, 0) = X(d, 0);
      ps.a(d, 1) = X(d, 1);
      ps.a.row(d).tail<3>() = (w.dyn[k].K * Eigen::Vector3d(X(d, 0), X(d, 1), u[d])).transpose();
      X(d, 0) = ps.a.row(d).dot(bT.transpose());
      X(d, 1) = ps.a.row(d).dot(bdT.transpose());
    }
  }
  res.objective = PlanObjective(pb, tl, *plan, false);
  res.status = PlanStatus::kSolved;
  return res;
}

}  // namespace alphred::plan
