// The active-set backend's Schur-complement working-set steps (active_set_solver.cc
// SchurStep, issue 17): a working-set change solved against the factorization of an earlier
// working set must give the exact solution on the new set. Reference: qp/exact_reference.h
// (its own condensing and dense KKT factorizations, independent of the Riccati code), and the
// same backend with the steps off (every change refactorized). Problems: issue 17's recorded
// MPC QPs (N = 16, nx = 13, friction pyramids), warm-started from a neighbouring problem so
// that rows enter and leave the working set, on the last stage (the top of the recursion)
// and at random.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "bench/exact_reference.h"
#include "qp/qp_solver.h"
#include "qp/stagewise_qp.h"

namespace alphred::qp::testing {
namespace {

// Both are exact on the same active set: they agree to rounding (forces of ~100 N).
constexpr double kExactN = 1e-8;

std::string DataFile(int input) {
  return std::string(ALPHRED_SOURCE_DIR) + "/tests/qp/data/trot_n16_input" + std::to_string(input) + ".qp";
}

double MaxInputDiff(const StagewiseQp& qp, const StagewiseSolution& sol, const Eigen::VectorXd& z) {
  double d = 0.0;
  int offset = 0;
  for (int k = 0; k < qp.horizon; ++k) {
    const int nu = qp.stages[k].nu();
    if (nu > 0) d = std::max(d, (sol.u[k] - z.segment(offset, nu)).cwiseAbs().maxCoeff());
    offset += nu;
  }
  return d;
}

QpSolverOptions Options(bool schur) {
  QpSolverOptions o;
  o.schur_working_set_steps = schur;
  return o;
}

// Stage k's pyramid row (D row) with the largest multiplier (active), or -1.
int MostActiveRow(const StagewiseSolution& sol, int k) {
  if (sol.lam_d[k].size() == 0) return -1;
  Eigen::Index i = 0;
  return sol.lam_d[k].maxCoeff(&i) > 1e-6 ? static_cast<int>(i) : -1;
}

// Stage k's D row with the smallest slack among the inactive ones (multiplier 0), or -1.
int ClosestInactiveRow(const StagewiseQp& qp, const StagewiseSolution& sol, int k) {
  const QpStage& s = qp.stages[k];
  int best = -1;
  double best_slack = kInf;
  for (int i = 0; i < s.ng(); ++i) {
    if (!std::isfinite(s.d[i]) || sol.lam_d[k][i] > 0.0) continue;
    const double slack = s.d[i] - s.D.row(i).dot(sol.u[k]);
    if (slack > 1e-6 && slack < best_slack) {
      best_slack = slack;
      best = i;
    }
  }
  return best;
}

struct Case {
  std::unique_ptr<StagewiseQp> qp = std::make_unique<StagewiseQp>();
  std::unique_ptr<StagewiseQp> next = std::make_unique<StagewiseQp>();
  std::unique_ptr<StagewiseSolution> sol = std::make_unique<StagewiseSolution>();
  ExactReference exact;
  double next_error = kInf;   // of SolveNextWarm's answer against the exact reference
  explicit Case(int input) {
    LoadStagewiseQp(DataFile(input), *qp);
    *next = *qp;
  }
  // qp (for its working set), then next warm from it; the reference's answer checked.
  QpResult SolveNextWarm(StagewiseQpSolver& solver) {
    const ExactReferenceResult ref = exact.Solve(*next);
    EXPECT_TRUE(ref.verified);
    EXPECT_EQ(solver.Solve(*qp, *sol).status, QpStatus::kConverged);
    const QpResult r = solver.Solve(*next, *sol);
    EXPECT_EQ(r.status, QpStatus::kConverged);
    next_error = ref.verified ? MaxInputDiff(*next, *sol, ref.z) : kInf;
    return r;
  }
};

// A row of the last stage that becomes violated enters: one Schur column, no factorization
// beyond the warm start's; the answer is the exact one.
TEST(ActiveSetSchur, RowEnteringOnTheLastStageIsASolveNotAFactorization) {
  int tested = 0;
  for (int input : {261, 266, 8572}) {
    Case c(input);
    const int N = c.qp->horizon;
    auto solver = MakeStagewiseQpSolver(QpBackendKind::kActiveSet, Options(true));
    ASSERT_EQ(solver->Solve(*c.qp, *c.sol).status, QpStatus::kConverged);
    const int k = N - 1;
    const int i = ClosestInactiveRow(*c.qp, *c.sol, k);
    if (i < 0) continue;
    // Tighten it past the current point: violated by 1 N.
    const double slack = c.qp->stages[k].d[i] - c.qp->stages[k].D.row(i).dot(c.sol->u[k]);
    c.next->stages[k].d[i] -= slack + 1.0;
    // Solved again from the same warm start (the first problem's working set).
    const QpResult r = c.SolveNextWarm(*solver);
    EXPECT_LE(c.next_error, kExactN) << input;
    EXPECT_GT(c.sol->lam_d[k][i], 0.0) << input;
    EXPECT_GE(r.work.schur_columns, 1) << input;
    if (r.active_set_iterations == 2) {
      // The warm set's solve, then the row's: factorized once (the warm start's N stages).
      EXPECT_EQ(r.work.factorized_stages, N) << input;
    }
    ++tested;
  }
  EXPECT_GT(tested, 0);
}

// An active row of the highest constrained stage whose bound is moved away leaves: its
// multiplier would turn negative. The Schur step frees it against the kept factorization
// (on input 266 freeing it sets off six more changes on the last stage, whose columns cost
// more than refactorizing: that input refactorizes, by the cost rule).
TEST(ActiveSetSchur, RowLeavingIsASolveNotAFactorization) {
  int tested = 0, by_schur = 0;
  for (int input : {261, 266, 8572}) {
    Case c(input);
    const int N = c.qp->horizon;
    auto solver = MakeStagewiseQpSolver(QpBackendKind::kActiveSet, Options(true));
    ASSERT_EQ(solver->Solve(*c.qp, *c.sol).status, QpStatus::kConverged);
    int k = N - 1, i = -1;
    for (; k >= 0 && i < 0; --k) i = MostActiveRow(*c.sol, k);
    ++k;
    if (i < 0) continue;
    c.next->stages[k].d[i] += 1e3;   // far away: inactive at the new solution
    const QpResult r = c.SolveNextWarm(*solver);
    EXPECT_LE(c.next_error, kExactN) << input;
    EXPECT_EQ(c.sol->lam_d[k][i], 0.0) << input;
    by_schur += r.work.schur_columns > 0;
    ++tested;
  }
  EXPECT_GE(tested, 2);   // input 8572 has no active pyramid row
  EXPECT_GE(by_schur, 1);
}

// Random neighbours (initial state and every pyramid row's bound perturbed), each solved
// warm from the previous one: the steps on and off give the reference's answer, and the
// steps are taken (rows enter and leave on many stages).
TEST(ActiveSetSchur, RandomNeighboursMatchTheReferenceAndTheRefactorizingMethod) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  int schur_columns = 0, multi_step = 0, solves = 0;
  double worst_on = 0.0, worst_off = 0.0;
  for (int input : {261, 266, 8572}) {
    Case c(input);
    auto on = MakeStagewiseQpSolver(QpBackendKind::kActiveSet, Options(true));
    auto off = MakeStagewiseQpSolver(QpBackendKind::kActiveSet, Options(false));
    auto sol_off = std::make_unique<StagewiseSolution>();
    for (int trial = 0; trial < 40; ++trial) {
      *c.next = *c.qp;
      for (Eigen::Index j = 0; j < c.next->x0.size(); ++j) c.next->x0[j] += 0.02 * noise(rng);
      for (int k = 0; k < c.next->horizon; ++k) {
        QpStage& s = c.next->stages[k];
        for (int i = 0; i < s.ng(); ++i) {
          if (std::isfinite(s.d[i])) s.d[i] += 2.0 * noise(rng);
        }
      }
      const ExactReferenceResult ref = c.exact.Solve(*c.next);
      if (!ref.verified) continue;
      const QpResult r_on = on->Solve(*c.next, *c.sol);
      const QpResult r_off = off->Solve(*c.next, *sol_off);
      ASSERT_EQ(r_on.status, QpStatus::kConverged) << input << " trial " << trial;
      ASSERT_EQ(r_off.status, QpStatus::kConverged) << input << " trial " << trial;
      worst_on = std::max(worst_on, MaxInputDiff(*c.next, *c.sol, ref.z));
      worst_off = std::max(worst_off, MaxInputDiff(*c.next, *sol_off, ref.z));
      EXPECT_EQ(r_off.work.schur_columns, 0);
      schur_columns += r_on.work.schur_columns;
      multi_step += r_on.active_set_iterations > 1;
      ++solves;
    }
  }
  EXPECT_GT(solves, 100);
  EXPECT_LE(worst_on, kExactN);
  EXPECT_LE(worst_off, kExactN);
  EXPECT_GT(multi_step, 20);
  EXPECT_GT(schur_columns, 20);
}

}  // namespace
}  // namespace alphred::qp::testing
