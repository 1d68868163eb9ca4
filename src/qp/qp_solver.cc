#include "qp/qp_solver.h"

#include "qp/active_set_solver.h"
#include "qp/dense_solver.h"
#include "qp/ipopt_solver.h"
#include "qp/riccati_solver.h"

namespace alphred::qp {

std::unique_ptr<StagewiseQpSolver> MakeStagewiseQpSolver(QpBackendKind kind,
                                                         const QpSolverOptions& options) {
  switch (kind) {
    case QpBackendKind::kRiccati: return std::make_unique<RiccatiQpSolver>(options);
    case QpBackendKind::kDense: return std::make_unique<CondensingQpSolver>(options);
    case QpBackendKind::kIpopt: return std::make_unique<IpoptQpSolver>(options);
    case QpBackendKind::kActiveSet: return std::make_unique<ActiveSetQpSolver>(options);
  }
  return nullptr;
}

}  // namespace alphred::qp
