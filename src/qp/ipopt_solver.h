// kIpopt: the reference backend, IPOPT 3.11 on the sparse direct form D (4.56)-(4.62) over
// y = [u_0, x_1, u_1, x_2, ..., u_{N-1}, x_N], the dynamics as equality constraints, the D
// rows as inequality constraints and lbu/ubu as variable bounds, with tight tolerances
// (tol 1e-12, no bound relaxation, no option file) so the other backends can be checked against it. It allocates in Solve() and
// is meant for tests and benchmarks, not the control loop.
#pragma once

#include "qp/qp_solver.h"

namespace alphred::qp {

// False in a build configured with -DALPHRED_WITH_IPOPT=OFF: then IpoptQpSolver's constructor
// and plan::FootstepNlpPlanner's throw ConfigError saying so, and the scenario loader
// rejects `mpc.backend: ipopt` and `planner: nlp` by key.
bool IpoptAvailable();
// The one line those errors say.
inline constexpr const char* kNoIpoptMessage =
    "is not available in this build: it needs IPOPT (configured with -DALPHRED_WITH_IPOPT=OFF)";

class IpoptQpSolver final : public StagewiseQpSolver {
 public:
  // options.max_iterations is scaled up (IPOPT needs more iterations than Mehrotra's method);
  // options.tolerance is tightened to at most 1e-12.
  explicit IpoptQpSolver(const QpSolverOptions& options = {});

  QpBackendKind kind() const override { return QpBackendKind::kIpopt; }
  // kInfeasible when IPOPT reports an infeasible problem or some lbu_i > ubu_i (which IPOPT
  // rejects as an invalid problem instead).
  QpResult Solve(const StagewiseQp& qp, StagewiseSolution& sol) override;

 private:
  QpSolverOptions options_;
};

}  // namespace alphred::qp
