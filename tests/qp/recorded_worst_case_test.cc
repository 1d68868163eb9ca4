// Issue 17's worst cases: three MPC QPs (N = 16, swing dynamics, direct form) of the trot
// that `alphred bench mpc` records (inputs 261, 266 and 8572 of the recording made by commit
// 82c521b, saved with `alphred bench mpc --save-qp`), on which the Riccati interior point's
// first-step forces were off by up to 3.9e-3 N. Kept as data: later model changes alter the
// trot. References: IPOPT, and the exact active-set solution of qp/exact_reference.h (its
// own condensing and dense factorizations), which must agree with each other.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "bench/exact_reference.h"
#include "qp/ipopt_solver.h"
#include "qp/qp_solver.h"
#include "qp/stagewise_qp.h"
#include "testing/ipopt.h"

namespace alphred::qp::testing {
namespace {

// Issue 17's acceptance: first-step forces within 1e-4 N of the reference.
constexpr double kForceTolN = 1e-4;
// IPOPT stops within 1e-4 N of the exact solution here too (5.2e-5 N on input 266, whose
// problem is degenerate), so it checks the exact reference at the issue's limit.
constexpr double kIpoptVsExactN = 1e-4;
// The active-set solution and the exact reference are both exact on the same active set:
// they agree to rounding, far below the limit.
constexpr double kExactVsExactN = 1e-8;

std::string DataFile(int input) {
  return std::string(ALPHRED_SOURCE_DIR) + "/tests/qp/data/trot_n16_input" + std::to_string(input) + ".qp";
}

double FirstStageDiff(const StagewiseQp& qp, const StagewiseSolution& sol, const Eigen::VectorXd& z) {
  return (sol.u[0] - z.head(qp.stages[0].nu())).cwiseAbs().maxCoeff();
}

class WorstCase : public ::testing::TestWithParam<int> {};

TEST_P(WorstCase, ActiveSetFirstStepForcesMatchTheReferences) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  auto qp = std::make_unique<StagewiseQp>();
  LoadStagewiseQp(DataFile(GetParam()), *qp);
  ASSERT_EQ(qp->horizon, 16);

  ExactReference exact;
  const ExactReferenceResult ref = exact.Solve(*qp);
  ASSERT_TRUE(ref.verified);
  ASSERT_GT(ref.active_rows, 0);   // a constrained problem

  auto ipopt_sol = std::make_unique<StagewiseSolution>();
  IpoptQpSolver ipopt;
  ASSERT_EQ(ipopt.Solve(*qp, *ipopt_sol).status, QpStatus::kConverged);
  EXPECT_LE(FirstStageDiff(*qp, *ipopt_sol, ref.z), kIpoptVsExactN);

  auto sol = std::make_unique<StagewiseSolution>();
  auto active_set = MakeStagewiseQpSolver(QpBackendKind::kActiveSet);
  const QpResult r = active_set->Solve(*qp, *sol);
  ASSERT_EQ(r.status, QpStatus::kConverged);
  EXPECT_LE(FirstStageDiff(*qp, *sol, ref.z), kExactVsExactN);
  EXPECT_LE((sol->u[0] - ipopt_sol->u[0]).cwiseAbs().maxCoeff(), kForceTolN);
  // The stopping rule's bound holds: |u - u*|_2 over the whole horizon.
  double err2 = 0.0;
  int offset = 0;
  for (int k = 0; k < qp->horizon; ++k) {
    const int nu = qp->stages[k].nu();
    err2 += (sol->u[k] - ref.z.segment(offset, nu)).squaredNorm();
    offset += nu;
  }
  EXPECT_LE(r.error_bound, kForceTolN);
  EXPECT_LE(std::sqrt(err2), r.error_bound + 1e-9);
}

// The same answer when the working set comes from another problem (the previous cycle's).
TEST(WorstCase, WarmStartFromAnotherProblemKeepsTheAnswer) {
  auto a = std::make_unique<StagewiseQp>(), b = std::make_unique<StagewiseQp>();
  LoadStagewiseQp(DataFile(261), *a);
  LoadStagewiseQp(DataFile(266), *b);
  ExactReference exact;
  const ExactReferenceResult ref_b = exact.Solve(*b);
  auto solver = MakeStagewiseQpSolver(QpBackendKind::kActiveSet);
  auto sol = std::make_unique<StagewiseSolution>();
  ASSERT_EQ(solver->Solve(*a, *sol).status, QpStatus::kConverged);
  ASSERT_EQ(solver->Solve(*b, *sol).status, QpStatus::kConverged);
  EXPECT_LE(FirstStageDiff(*b, *sol, ref_b.z), kForceTolN);
}

// The regression these files record: the interior point alone, at its default tolerance,
// misses the 1e-4 N limit on at least one of them (so the test above can fail).
TEST(WorstCase, InteriorPointAloneIsOffOnOneOfThem) {
  double worst = 0.0;
  for (int input : {261, 266, 8572}) {
    auto qp = std::make_unique<StagewiseQp>();
    LoadStagewiseQp(DataFile(input), *qp);
    ExactReference exact;
    const ExactReferenceResult ref = exact.Solve(*qp);
    auto sol = std::make_unique<StagewiseSolution>();
    auto riccati = MakeStagewiseQpSolver(QpBackendKind::kRiccati);
    ASSERT_EQ(riccati->Solve(*qp, *sol).status, QpStatus::kConverged);
    worst = std::max(worst, FirstStageDiff(*qp, *sol, ref.z));
  }
  EXPECT_GT(worst, kForceTolN);
}

INSTANTIATE_TEST_SUITE_P(Issue17, WorstCase, ::testing::Values(261, 266, 8572),
                         [](const auto& info) { return "input" + std::to_string(info.param); });

}  // namespace
}  // namespace alphred::qp::testing
