// qp::QpWork, the load-independent work count of the stagewise backends (issue 17): the
// stage counts follow from the structure of each method (one recursion per Riccati pass, one
// factorization per interior-point iteration), and the flop estimate of one stage is the
// closed form of qp_types.h recomputed here from the stage's sizes.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "qp/active_set_solver.h"
#include "qp/riccati_solver.h"
#include "qp/stagewise_qp.h"
#include "qp/stagewise_system.h"

namespace alphred::qp::testing {
namespace {

using System = internal::StagewiseSystem<kMaxNx>;
using internal::IpmVector;

std::unique_ptr<StagewiseQp> Recorded261() {
  auto qp = std::make_unique<StagewiseQp>();
  LoadStagewiseQp(std::string(ALPHRED_SOURCE_DIR) + "/tests/qp/data/trot_n16_input261.qp", *qp);
  return qp;
}

// A's entries off the identity (the MPC's A_d is sparse: fewer than nx^2 / 4).
int OffIdentityEntries(const StateMatrix& A) {
  int nnz = 0;
  for (int j = 0; j < A.cols(); ++j) {
    for (int i = 0; i < A.rows(); ++i) nnz += A(i, j) != (i == j ? 1.0 : 0.0) ? 1 : 0;
  }
  return nnz;
}

TEST(QpWork, CountsEveryStageStepOfOneRiccatiPass) {
  const auto qp = Recorded261();
  auto sys = std::make_unique<System>();
  ASSERT_TRUE(sys->Setup(*qp));
  const int N = qp->horizon;
  IpmVector w = IpmVector::Zero(sys->m()), u = IpmVector::Zero(sys->n()), g, du;
  sys->ResetWork();
  ASSERT_TRUE(sys->Factorize(w));
  EXPECT_EQ(sys->work().factorized_stages, N);
  ASSERT_TRUE(sys->Factorize(w, 6));   // the partial refactorization: stages 6..0
  EXPECT_EQ(sys->work().factorized_stages, N + 7);
  sys->Gradient(u, g);
  sys->Solve(g, du);
  EXPECT_EQ(sys->work().rollout_stages, N);
  EXPECT_EQ(sys->work().solved_stages, N);
}

TEST(QpWork, FlopEstimateOfAStageIsTheDocumentedClosedForm) {
  const auto qp = Recorded261();
  auto sys = std::make_unique<System>();
  ASSERT_TRUE(sys->Setup(*qp));
  const IpmVector w = IpmVector::Zero(sys->m());
  ASSERT_TRUE(sys->Factorize(w));
  // Refactorize stage 3 alone (w = 0: no D rows weighted) and compare with qp_types.h.
  for (int k : {3, 0}) {
    sys->ResetWork();
    ASSERT_TRUE(sys->Factorize(w, k));
    double expected = 0.0;
    for (int j = k; j >= 0; --j) {
      const double nx = kMaxNx, nu = qp->stages[j].nu(), nnz = OffIdentityEntries(qp->stages[j].A);
      ASSERT_LT(nnz, nx * nx / 4) << "stage " << j << ": the sparse path is expected";
      expected += 2 * nx * nx * nu + 2 * nx * nu * nu + nu * nu * nu / 3;
      if (j > 0) expected += 4 * nx * nnz + nx * nu * nu + 2 * nx * nx * nu + 3 * nx * nx;
    }
    EXPECT_DOUBLE_EQ(sys->work().flops, expected) << "top " << k;
  }
}

TEST(QpWork, RiccatiBackendFactorizesOncePerIterationPlusTheShortcut) {
  const auto qp = Recorded261();
  RiccatiQpSolver solver;
  auto sol = std::make_unique<StagewiseSolution>();
  const QpResult r = solver.Solve(*qp, *sol);
  ASSERT_EQ(r.status, QpStatus::kConverged);
  ASSERT_GT(r.iterations, 0) << "input 261 has active rows";
  const int N = qp->horizon;
  EXPECT_EQ(r.work.factorized_stages, N * (1 + r.iterations));
  EXPECT_EQ(r.work.solved_stages, N * (1 + 2 * r.iterations));   // predictor and corrector
  EXPECT_EQ(r.work.rebuilt_stages, 0);
}

TEST(QpWork, ActiveSetWarmStartOnTheSameProblemIsOneRecursion) {
  const auto qp = Recorded261();
  ActiveSetQpSolver solver;
  auto sol = std::make_unique<StagewiseSolution>();
  const int N = qp->horizon;
  const QpResult cold = solver.Solve(*qp, *sol);
  ASSERT_EQ(cold.status, QpStatus::kConverged);
  ASSERT_GT(cold.active_set_iterations, 1);
  // Unconstrained pass (N stages), then at most N per working-set solve.
  EXPECT_GE(cold.work.factorized_stages, N);
  EXPECT_LE(cold.work.factorized_stages, N * cold.active_set_iterations);
  // Each working-set change is a null-space rebuild (refactorized) or a Schur column (solved
  // against the kept factors).
  EXPECT_GT(cold.work.rebuilt_stages + cold.work.schur_columns, 0);
  // Started from its own final working set: one working-set solve, every stage once.
  const QpResult warm = solver.Solve(*qp, *sol);
  ASSERT_EQ(warm.status, QpStatus::kConverged);
  EXPECT_EQ(warm.active_set_iterations, 1);
  EXPECT_EQ(warm.work.factorized_stages, N);
  EXPECT_EQ(warm.work.solved_stages, N);
  EXPECT_LT(warm.work.flops, cold.work.flops);
}

TEST(QpWork, ActiveSetUnconstrainedProblemIsOnePassWithoutRebuilds) {
  auto qp = Recorded261();
  for (int k = 0; k < qp->horizon; ++k) {   // loosen every row: the minimizer is feasible
    QpStage& s = qp->stages[k];
    s.lbu.setConstant(-kInf);
    s.ubu.setConstant(kInf);
    s.d.setConstant(kInf);
  }
  ActiveSetQpSolver solver;
  auto sol = std::make_unique<StagewiseSolution>();
  const QpResult r = solver.Solve(*qp, *sol);
  ASSERT_EQ(r.status, QpStatus::kConverged);
  EXPECT_EQ(r.active_set_iterations, 1);
  EXPECT_EQ(r.work.factorized_stages, qp->horizon);
  EXPECT_EQ(r.work.solved_stages, qp->horizon);
  EXPECT_EQ(r.work.rebuilt_stages, 0);
}

}  // namespace
}  // namespace alphred::qp::testing
