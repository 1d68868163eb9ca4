#include "plan/footstep_nlp.h"

#include <algorithm>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace alphred::plan {
namespace {

using ::Ipopt::Index;
using ::Ipopt::Number;

class NlpAdapter : public ::Ipopt::TNLP {
 public:
  NlpAdapter(const FootstepNlpProblem& nlp, const ComPlan* warm, double warm_mu)
      : nlp_(nlp), warm_(warm), warm_mu_(warm_mu), x_(nlp.n()) {}

  ::Ipopt::SolverReturn status() const { return status_; }
  const std::vector<double>& x() const { return x_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.n();
    m = nlp_.m();
    nnz_jac_g = nlp_.nnz_jacobian();
    nnz_h_lag = nlp_.nnz_hessian();
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    nlp_.Bounds(x_l, x_u, g_l, g_u);
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (warm_ != nullptr) {
      nlp_.WarmStart(*warm_, x);
    } else {
      nlp_.ColdStart(x);
    }
    if (init_z) {
      // On the central path of mu = warm_mu for the bounded loads: z = mu / slack.
      std::vector<double> xl(n), xu(n), gl(m), gu(m);
      nlp_.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
      for (Index i = 0; i < n; ++i) {
        z_L[i] = xl[i] > -1e19 ? warm_mu_ / std::max(x[i] - xl[i], 1e-6) : 0.0;
        z_U[i] = xu[i] < 1e19 ? warm_mu_ / std::max(xu[i] - x[i], 1e-6) : 0.0;
      }
    }
    if (init_lambda) std::fill(lambda, lambda + m, 0.0);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = nlp_.Objective(x);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    nlp_.Gradient(x, g);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    nlp_.Constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    nlp_.Jacobian(x, iRow, jCol, values);
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    nlp_.Hessian(x, obj_factor, lambda, iRow, jCol, values);
    return true;
  }
  void finalize_solution(::Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const ::Ipopt::IpoptData*, ::Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    std::copy(x, x + n, x_.begin());
  }

 private:
  const FootstepNlpProblem& nlp_;
  const ComPlan* warm_;
  double warm_mu_;
  std::vector<double> x_;
  ::Ipopt::SolverReturn status_ = ::Ipopt::INTERNAL_ERROR;
};

}  // namespace

struct FootstepNlpPlanner::Ipopt {
  ::Ipopt::SmartPtr<::Ipopt::IpoptApplication> app;
  bool initialized = false;
};

FootstepNlpPlanner::FootstepNlpPlanner(const NlpOptions& options)
    : options_(options), nlp_(std::make_unique<FootstepNlpProblem>()), ipopt_(std::make_unique<Ipopt>()) {
  ipopt_->app = IpoptApplicationFactory();
  auto opt = ipopt_->app->Options();
  opt->SetIntegerValue("print_level", options_.print_level);
  opt->SetStringValue("sb", "yes");
  // A stray ipopt.opt in the working folder must not change the planner: read no file.
  opt->SetStringValue("option_file_name", "");
  opt->SetNumericValue("tol", options_.tolerance);
  // The plan's rows (sum lambda = 1, the collocated dynamics) must hold tightly, and the
  // loads must not leave [0, C_j]: no bound relaxation (IPOPT's default relaxes by 1e-8).
  opt->SetNumericValue("constr_viol_tol", options_.constraint_tolerance);
  opt->SetNumericValue("bound_relax_factor", 0.0);
  opt->SetIntegerValue("max_iter", options_.max_iterations);
  opt->SetStringValue("mu_strategy", options_.adaptive_mu ? "adaptive" : "monotone");
  opt->SetStringValue("nlp_scaling_method", options_.gradient_scaling ? "gradient-based" : "none");
  opt->SetStringValue("jac_d_constant", "yes");
  ipopt_->initialized = ipopt_->app->Initialize(std::string()) == ::Ipopt::Solve_Succeeded;
}

FootstepNlpPlanner::~FootstepNlpPlanner() = default;

PlanResult FootstepNlpPlanner::Solve(const PlanProblem& problem, const ComPlan* warm_start, ComPlan* plan) {
  PlanResult res;
  if (!ipopt_->initialized) return res;   // kSolverFailure
  if (nlp_->Configure(problem) != TimelineStatus::kOk) {
    res.status = PlanStatus::kBadTimeline;
    return res;
  }
  res.num_variables = nlp_->n();
  res.num_constraints = nlp_->m();
  auto opt = ipopt_->app->Options();
  const bool warm = warm_start != nullptr;
  opt->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
  if (warm) {
    opt->SetNumericValue("mu_init", options_.warm_mu_init);
    opt->SetNumericValue("warm_start_bound_push", 1e-8);
    opt->SetNumericValue("warm_start_mult_bound_push", 1e-8);
  } else {
    opt->SetNumericValue("mu_init", 0.1);
  }
  ::Ipopt::SmartPtr<NlpAdapter> adapter = new NlpAdapter(*nlp_, warm_start, options_.warm_mu_init);
  const ::Ipopt::ApplicationReturnStatus st = ipopt_->app->OptimizeTNLP(adapter);
  ::Ipopt::SmartPtr<::Ipopt::SolveStatistics> stats = ipopt_->app->Statistics();
  if (IsValid(stats)) res.iterations = stats->IterationCount();
  switch (st) {
    case ::Ipopt::Solve_Succeeded:
    case ::Ipopt::Solved_To_Acceptable_Level: res.status = PlanStatus::kSolved; break;
    case ::Ipopt::Infeasible_Problem_Detected: res.status = PlanStatus::kInfeasible; break;
    default: res.status = PlanStatus::kSolverFailure; break;
  }
  if (res.status != PlanStatus::kSolved) return res;
  nlp_->ToPlan(adapter->x().data(), plan);
  res.objective = PlanObjective(problem, nlp_->timeline(), *plan, true);
  return res;
}

}  // namespace alphred::plan
