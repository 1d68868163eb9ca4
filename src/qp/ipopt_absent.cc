// The reference backend in a build without IPOPT (-DALPHRED_WITH_IPOPT=OFF): it cannot be
// made, and says so by name, so a scenario, bench or test asking for it ends with one line.
#include <string>

#include "core/check.h"
#include "core/config_error.h"
#include "qp/ipopt_solver.h"

namespace alphred::qp {

bool IpoptAvailable() { return false; }

IpoptQpSolver::IpoptQpSolver(const QpSolverOptions& options) : options_(options) {
  throw ConfigError("qp", "backend", std::string("'ipopt' ") + kNoIpoptMessage);
}

QpResult IpoptQpSolver::Solve(const StagewiseQp&, StagewiseSolution&) {
  // No object exists to call this on: the constructor has thrown.
  FailCheck("IpoptQpSolver constructed without IPOPT", __FILE__, __LINE__, "");
}

}  // namespace alphred::qp
