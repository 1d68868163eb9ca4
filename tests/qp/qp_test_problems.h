// The QP problem set every backend runs (STYLE 13): random MPC-sized stagewise QPs,
// degenerate ones (stages or the whole horizon without stance feet), infeasible ones and one
// with non-finite data.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "qp/stagewise_qp.h"

namespace alphred::qp::testing {

enum class Expect { kSolvable, kInfeasible, kNumericalFailure };

struct ProblemCase {
  std::string name;
  Expect expect = Expect::kSolvable;
  std::shared_ptr<const StagewiseQp> qp;   // shared by the parameterized instances
};

const std::vector<ProblemCase>& ConformanceProblems();

}  // namespace alphred::qp::testing
