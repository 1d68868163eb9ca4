// Solve() allocates no heap memory (STYLE 11): this binary replaces malloc and the global
// operator new / delete with counting versions and counts over Solve() calls only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <string>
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

// The active-set backend's Schur-complement working-set steps (rows entering and leaving
// against a kept factorization): a recorded MPC problem (N = 16) and random neighbours, each
// warm-started from the one before.
TEST(QpAllocation, ActiveSetSchurStepsAllocateNothing) {
  auto base = std::make_unique<StagewiseQp>(), qp = std::make_unique<StagewiseQp>();
  LoadStagewiseQp(std::string(ALPHRED_SOURCE_DIR) + "/tests/qp/data/trot_n16_input261.qp", *base);
  auto solver = MakeStagewiseQpSolver(QpBackendKind::kActiveSet);
  auto sol = std::make_unique<StagewiseSolution>();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  int schur_columns = 0;
  for (int trial = 0; trial < 30; ++trial) {
    *qp = *base;
    for (int k = 0; k < qp->horizon; ++k) {
      for (int i = 0; i < qp->stages[k].ng(); ++i) qp->stages[k].d[i] += 2.0 * noise(rng);
    }
    QpResult res;
    EXPECT_EQ(CountAllocations(*solver, *qp, *sol, res), 0) << "trial " << trial;
    schur_columns += res.work.schur_columns;
  }
  EXPECT_GT(schur_columns, 0);
}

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
