#include "qp/ipopt_solver.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace alphred::qp {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInf = 1e20;   // IPOPT treats |bound| >= 1e19 as none

double ToIpopt(double v) { return std::clamp(v, -kIpoptInf, kIpoptInf); }

// Variable layout y = [u_0, x_1, u_1, x_2, ...]: stage k's u at u_at[k], x_{k+1} at x_at[k].
// Constraints: nx dynamics rows per stage (x_{k+1} - A_k x_k - B_k u_k = b_k, with A_0 x_0
// moved to the right side), then the stage's finite D rows.
class StagewiseTnlp : public Ipopt::TNLP {
 public:
  StagewiseTnlp(const StagewiseQp& qp, StagewiseSolution& sol) : qp_(qp), sol_(sol) {
    int y = 0, c = 0;
    for (int k = 0; k < qp.horizon; ++k) {
      u_at_[k] = y;
      y += qp.stages[k].nu();
      x_at_[k] = y;
      y += qp.nx;
      dyn_at_[k] = c;
      c += qp.nx;
      d_at_[k] = c;
      c += qp.stages[k].ng();
    }
    n_ = y;
    m_ = c;
  }

  Ipopt::SolverReturn status() const { return status_; }
  double objective() const { return objective_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    const int nx = qp_.nx;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    for (int k = 0; k < qp_.horizon; ++k) {
      const QpStage& s = qp_.stages[k];
      nnz_jac_g += nx + nx * s.nu() + (k > 0 ? nx * nx : 0) + s.ng() * s.nu();
      nnz_h_lag += s.nu() * (s.nu() + 1) / 2 + nx * (nx + 1) / 2;
    }
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l,
                       Number* g_u) override {
    const int nx = qp_.nx;
    for (int k = 0; k < qp_.horizon; ++k) {
      const QpStage& s = qp_.stages[k];
      for (int i = 0; i < s.nu(); ++i) {
        x_l[u_at_[k] + i] = ToIpopt(s.lbu[i]);
        x_u[u_at_[k] + i] = ToIpopt(s.ubu[i]);
      }
      for (int i = 0; i < nx; ++i) {
        x_l[x_at_[k] + i] = -kIpoptInf;
        x_u[x_at_[k] + i] = kIpoptInf;
      }
      StateVector rhs = s.b;
      if (k == 0) rhs += s.A * qp_.x0;
      for (int i = 0; i < nx; ++i) g_l[dyn_at_[k] + i] = g_u[dyn_at_[k] + i] = rhs[i];
      for (int i = 0; i < s.ng(); ++i) {
        g_l[d_at_[k] + i] = -kIpoptInf;
        g_u[d_at_[k] + i] = ToIpopt(s.d[i]);
      }
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    std::fill(x, x + n, 0.0);
    return true;
  }

  bool eval_f(Index, const Number* y, bool, Number& f) override {
    Load(y);
    f = StagewiseObjective(qp_, sol_);
    return true;
  }

  bool eval_grad_f(Index, const Number* y, bool, Number* grad) override {
    Load(y);
    for (int k = 0; k < qp_.horizon; ++k) {
      const QpStage& s = qp_.stages[k];
      Eigen::Map<Eigen::VectorXd>(grad + u_at_[k], s.nu()) = s.R * sol_.u[k] + s.r;
      Eigen::Map<Eigen::VectorXd>(grad + x_at_[k], qp_.nx) = s.Q * sol_.x[k + 1] + s.q;
    }
    return true;
  }

  bool eval_g(Index, const Number* y, bool, Index, Number* g) override {
    Load(y);
    for (int k = 0; k < qp_.horizon; ++k) {
      const QpStage& s = qp_.stages[k];
      StateVector dyn = sol_.x[k + 1] - s.B * sol_.u[k];
      if (k > 0) dyn -= s.A * sol_.x[k];
      Eigen::Map<Eigen::VectorXd>(g + dyn_at_[k], qp_.nx) = dyn;
      Eigen::Map<Eigen::VectorXd>(g + d_at_[k], s.ng()) = s.D * sol_.u[k];
    }
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    const int nx = qp_.nx;
    int e = 0;
    auto put = [&](int row, int col, double v) {
      if (values == nullptr) {
        iRow[e] = row;
        jCol[e] = col;
      } else {
        values[e] = v;
      }
      ++e;
    };
    for (int k = 0; k < qp_.horizon; ++k) {
      const QpStage& s = qp_.stages[k];
      for (int i = 0; i < nx; ++i) {
        put(dyn_at_[k] + i, x_at_[k] + i, 1.0);
        for (int j = 0; j < s.nu(); ++j) put(dyn_at_[k] + i, u_at_[k] + j, -s.B(i, j));
        if (k > 0) {
          for (int j = 0; j < nx; ++j) put(dyn_at_[k] + i, x_at_[k - 1] + j, -s.A(i, j));
        }
      }
      for (int i = 0; i < s.ng(); ++i) {
        for (int j = 0; j < s.nu(); ++j) put(d_at_[k] + i, u_at_[k] + j, s.D(i, j));
      }
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    int e = 0;
    auto block = [&](int at, const auto& M) {
      for (int i = 0; i < M.rows(); ++i) {
        for (int j = 0; j <= i; ++j) {
          if (values == nullptr) {
            iRow[e] = at + i;
            jCol[e] = at + j;
          } else {
            values[e] = obj_factor * 0.5 * (M(i, j) + M(j, i));
          }
          ++e;
        }
      }
    };
    for (int k = 0; k < qp_.horizon; ++k) {
      block(u_at_[k], qp_.stages[k].R);
      block(x_at_[k], qp_.stages[k].Q);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* y, const Number* z_L,
                         const Number* z_U, Index, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    objective_ = obj_value;
    Load(y);
    for (int k = 0; k < qp_.horizon; ++k) {
      const QpStage& s = qp_.stages[k];
      for (int i = 0; i < s.nu(); ++i) {
        // IPOPT reports multipliers of absent (1e20) bounds as ~0; keep them exactly 0.
        sol_.lam_lbu[k][i] = std::isfinite(s.lbu[i]) ? z_L[u_at_[k] + i] : 0.0;
        sol_.lam_ubu[k][i] = std::isfinite(s.ubu[i]) ? z_U[u_at_[k] + i] : 0.0;
      }
      // IPOPT: grad f + J' lambda - z_L + z_U = 0 with J = d(x_{k+1} - A x_k - B u_k);
      // ours has + B' pi_k, so pi_k = -lambda_k.
      for (int i = 0; i < qp_.nx; ++i) sol_.pi[k][i] = -lambda[dyn_at_[k] + i];
      for (int i = 0; i < s.ng(); ++i) sol_.lam_d[k][i] = lambda[d_at_[k] + i];
    }
  }

 private:
  void Load(const Number* y) {
    for (int k = 0; k < qp_.horizon; ++k) {
      sol_.u[k] = Eigen::Map<const Eigen::VectorXd>(y + u_at_[k], qp_.stages[k].nu());
      sol_.x[k + 1] = Eigen::Map<const Eigen::VectorXd>(y + x_at_[k], qp_.nx);
    }
  }

  const StagewiseQp& qp_;
  StagewiseSolution& sol_;
  std::array<int, kMaxHorizon> u_at_{}, x_at_{}, dyn_at_{}, d_at_{};
  int n_ = 0, m_ = 0;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  double objective_ = 0.0;
};

}  // namespace

bool IpoptAvailable() { return true; }

IpoptQpSolver::IpoptQpSolver(const QpSolverOptions& options) : options_(options) {}

QpResult IpoptQpSolver::Solve(const StagewiseQp& qp, StagewiseSolution& sol) {
  sol.Resize(qp);
  QpResult result;
  for (int k = 0; k < qp.horizon; ++k) {
    if ((qp.stages[k].lbu.array() > qp.stages[k].ubu.array()).any()) {
      result.status = QpStatus::kInfeasible;
      return result;
    }
  }
  if (qp.horizon == 0) {
    result.status = QpStatus::kConverged;
    return result;
  }
  Ipopt::SmartPtr<StagewiseTnlp> nlp = new StagewiseTnlp(qp, sol);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  // A stray ipopt.opt in the working folder must not change the reference: read no file.
  app->Options()->SetStringValue("option_file_name", "");
  app->Options()->SetNumericValue("tol", std::min(options_.tolerance, 1e-12));
  app->Options()->SetNumericValue("acceptable_tol", 1e-10);
  // Weakly active rows (f_z at f_min with a zero multiplier) keep an error ~sqrt(mu):
  // drive mu far down so the reference is accurate to well below 1e-4 N.
  app->Options()->SetNumericValue("mu_target", 0.0);
  app->Options()->SetNumericValue("compl_inf_tol", 1e-12);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  // IPOPT relaxes bounds by 1e-8 relative by default; the reference must satisfy them.
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetIntegerValue("max_iter", std::max(200, 10 * options_.max_iterations));
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize(std::string()) != Ipopt::Solve_Succeeded) {
    result.status = QpStatus::kNumericalFailure;
    return result;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (IsValid(stats)) result.iterations = stats->IterationCount();
  switch (st) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: result.status = QpStatus::kConverged; break;
    case Ipopt::Infeasible_Problem_Detected: result.status = QpStatus::kInfeasible; break;
    case Ipopt::Maximum_Iterations_Exceeded: result.status = QpStatus::kMaxIterations; break;
    default: result.status = QpStatus::kNumericalFailure; break;
  }
  const KktResiduals kkt = EvaluateKkt(qp, sol);
  result.objective = StagewiseObjective(qp, sol);
  result.primal_residual = std::max(kkt.dynamics, kkt.constraints);
  result.dual_residual = kkt.stationarity;
  result.complementarity = kkt.complementarity;
  bool finite = std::isfinite(result.objective) && std::isfinite(result.primal_residual) &&
                std::isfinite(result.dual_residual);
  if (!finite) {
    sol.Resize(qp);
    result = QpResult{};
    result.status = QpStatus::kNumericalFailure;
  } else if (result.status == QpStatus::kInfeasible || result.status == QpStatus::kNumericalFailure) {
    sol.Resize(qp);
  }
  return result;
}

}  // namespace alphred::qp
