#include "qp/qp_types.h"

#include "core/config_error.h"

namespace alphred::qp {

std::string_view ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kConverged: return "converged";
    case QpStatus::kMaxIterations: return "max_iterations";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

std::string_view ToString(QpBackendKind kind) {
  switch (kind) {
    case QpBackendKind::kRiccati: return "riccati";
    case QpBackendKind::kActiveSet: return "active_set";
    case QpBackendKind::kDense: return "dense";
    case QpBackendKind::kIpopt: return "ipopt";
  }
  return "unknown";
}

QpBackendKind ParseQpBackendKind(std::string_view text) {
  for (QpBackendKind k : {QpBackendKind::kRiccati, QpBackendKind::kDense, QpBackendKind::kIpopt,
                         QpBackendKind::kActiveSet}) {
    if (text == ToString(k)) return k;
  }
  throw ConfigError("qp", "backend",
                    "unknown backend '" + std::string(text) + "' (riccati | dense | ipopt | active_set)");
}

}  // namespace alphred::qp
