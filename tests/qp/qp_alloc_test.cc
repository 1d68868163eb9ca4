// Solve() allocates no heap memory (STYLE 11): this binary replaces malloc and the global
// operator new / delete with counting versions and counts over Solve() calls only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include <Eigen/Core>

#include "qp/dense_solver.h"
#include "qp/qp_solver.h"
#include "qp_test_problems.h"

#include "../testing/allocation_counter.h"

namespace alphred::qp::testing {
namespace {

long CountAllocations(StagewiseQpSolver& solver, const StagewiseQp& qp, StagewiseSolution& sol,
                      QpResult& res) {
  ::alphred::testing::g_allocations = 0;
  ::alphred::testing::g_counting = true;
  res = solver.Solve(qp, sol);
  ::alphred::testing::g_counting = false;
  return ::alphred::testing::g_allocations.load();
}

TEST(QpAllocation, CountingOperatorNewSeesAllocations) {
  // The counter itself works: operator new and an Eigen heap matrix are both seen.
  ::alphred::testing::g_allocations = 0;
  ::alphred::testing::g_counting = true;
  auto* v = new std::vector<int>(100);
  Eigen::MatrixXd* m = new Eigen::MatrixXd(30, 30);
  ::alphred::testing::g_counting = false;
  delete v;
  delete m;
  EXPECT_GE(::alphred::testing::g_allocations.load(), 4);
}

class QpAllocation : public ::testing::TestWithParam<QpBackendKind> {};

TEST_P(QpAllocation, SolveAllocatesNothing) {
  auto solver = MakeStagewiseQpSolver(GetParam());
  auto sol = std::make_unique<StagewiseSolution>();
  int iterated = 0;
  for (const ProblemCase& c : ConformanceProblems()) {
    QpResult res;
    EXPECT_EQ(CountAllocations(*solver, *c.qp, *sol, res), 0) << c.name;
    iterated += res.iterations > 0 ? 1 : 0;
  }
  // The set covers both the unconstrained shortcut and interior-point iterations.
  EXPECT_GT(iterated, 0);
}

INSTANTIATE_TEST_SUITE_P(OurBackends, QpAllocation,
                         ::testing::Values(QpBackendKind::kRiccati, QpBackendKind::kDense,
                                           QpBackendKind::kActiveSet),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(QpAllocation, DenseSolveAndCondenseAllocateNothing) {
  auto dense = std::make_unique<DenseQp>();
  auto dsol = std::make_unique<DenseSolution>();
  DenseQpSolver solver;
  for (const ProblemCase& c : ConformanceProblems()) {
    ::alphred::testing::g_allocations = 0;
    ::alphred::testing::g_counting = true;
    Condense(*c.qp, *dense);
    solver.Solve(*dense, *dsol);
    ::alphred::testing::g_counting = false;
    EXPECT_EQ(::alphred::testing::g_allocations.load(), 0) << c.name;
  }
}

}  // namespace
}  // namespace alphred::qp::testing
