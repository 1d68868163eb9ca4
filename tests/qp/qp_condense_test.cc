// Condensing (D (4.47)-(4.55)) against direct simulation, and the dense solver on the
// condensed problem against the Riccati solver on the stagewise one.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "qp/dense_solver.h"
#include "qp/riccati_solver.h"
#include "qp_test_problems.h"
#include "qp_tolerances.h"

namespace alphred::qp::testing {
namespace {

// For random inputs, the dense objective equals the stagewise cost of the simulated
// trajectory, and the dense rows equal D_k u_k: an independent check of H, g, constant, A.
TEST(Condense, ObjectiveAndRowsMatchSimulation) {
  auto dense = std::make_unique<DenseQp>();
  auto sol = std::make_unique<StagewiseSolution>();
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 50.0);
  for (const ProblemCase& c : ConformanceProblems()) {
    if (c.expect == Expect::kNumericalFailure) continue;
    const StagewiseQp& qp = *c.qp;
    Condense(qp, *dense);
    ASSERT_EQ(dense->n(), qp.TotalInputs());
    EXPECT_LE((dense->H() - dense->H().transpose()).cwiseAbs().maxCoeff(), 1e-12);
    sol->Resize(qp);
    DenseVector z(dense->n());
    int at = 0;
    for (int k = 0; k < qp.horizon; ++k) {
      for (int i = 0; i < qp.stages[k].nu(); ++i) sol->u[k][i] = z[at++] = normal(rng);
    }
    Rollout(qp, *sol);
    const double j = StagewiseObjective(qp, *sol);
    EXPECT_NEAR(DenseObjective(*dense, z), j, kCondenseRelTol * std::max(1.0, std::abs(j))) << c.name;
    int row = 0;
    for (int k = 0; k < qp.horizon; ++k) {
      const QpStage& s = qp.stages[k];
      for (int i = 0; i < s.ng(); ++i, ++row) {
        EXPECT_NEAR(dense->A().row(row).dot(z), s.D.row(i).dot(sol->u[k]), 1e-12);
        EXPECT_EQ(dense->ubA[row], s.d[i]);
      }
    }
  }
}

TEST(Condense, DenseSolveEqualsStagewiseSolve) {
  auto dense = std::make_unique<DenseQp>();
  auto dense_sol = std::make_unique<DenseSolution>();
  auto expanded = std::make_unique<StagewiseSolution>();
  auto sol = std::make_unique<StagewiseSolution>();
  DenseQpSolver dense_solver;
  RiccatiQpSolver riccati;
  for (const ProblemCase& c : ConformanceProblems()) {
    if (c.expect != Expect::kSolvable) continue;
    const StagewiseQp& qp = *c.qp;
    Condense(qp, *dense);
    const QpResult rd = dense_solver.Solve(*dense, *dense_sol);
    const QpResult rs = riccati.Solve(qp, *sol);
    ASSERT_EQ(rd.status, QpStatus::kConverged) << c.name;
    ASSERT_EQ(rs.status, QpStatus::kConverged) << c.name;
    EXPECT_NEAR(rd.objective, rs.objective, kObjectiveRelTol * std::max(1.0, std::abs(rs.objective)))
        << c.name;
    ExpandDenseSolution(qp, *dense_sol, *expanded);
    for (int k = 0; k < qp.horizon; ++k) {
      for (int i = 0; i < qp.stages[k].nu(); ++i) {
        EXPECT_NEAR(expanded->u[k][i], sol->u[k][i], kInputAbsTol) << c.name;
      }
    }
    // The expanded multipliers satisfy the stagewise KKT conditions.
    const KktResiduals kkt = EvaluateKkt(qp, *expanded);
    EXPECT_LE(kkt.constraints, kConstraintTol) << c.name;
    EXPECT_LE(kkt.complementarity, kComplementarityTol) << c.name;
  }
}

// A dense problem with general two-sided rows (not from condensing): min 1/2|z - t|^2 with
// 1 <= z_0 + z_1 <= 2 and z >= 0, t = (3, 0.5): z = (2, 0) with both rows strictly active.
TEST(DenseQpSolver, TwoSidedRowClosedForm) {
  auto qp = std::make_unique<DenseQp>();
  qp->Resize(2, 1);
  qp->H().setIdentity();
  qp->g << -3.0, -0.5;
  qp->lb.setZero();
  qp->A() << 1.0, 1.0;
  qp->lbA[0] = 1.0;
  qp->ubA[0] = 2.0;
  DenseQpSolver solver;
  auto sol = std::make_unique<DenseSolution>();
  const QpResult r = solver.Solve(*qp, *sol);
  ASSERT_EQ(r.status, QpStatus::kConverged);
  EXPECT_NEAR(sol->z[0], 2.0, 1e-8);
  EXPECT_NEAR(sol->z[1], 0.0, 1e-8);
  // Stationarity z - t + lam_ubA (1, 1) - lam_lb = 0: lam_ubA = 1, lam_lb = (0, 0.5).
  EXPECT_NEAR(sol->lam_ubA[0], 1.0, 1e-7);
  EXPECT_NEAR(sol->lam_lb[0], 0.0, 1e-7);
  EXPECT_NEAR(sol->lam_lb[1], 0.5, 1e-7);
  EXPECT_NEAR(sol->lam_lbA[0], 0.0, 1e-7);
  EXPECT_NEAR(r.objective, 0.5 * 4.0 - 6.0, 1e-8);   // 1/2|z|^2 + g'z
}

TEST(DenseQpSolver, CrossedRowBoundsAreInfeasible) {
  auto qp = std::make_unique<DenseQp>();
  qp->Resize(2, 1);
  qp->H().setIdentity();
  qp->A() << 1.0, -1.0;
  qp->lbA[0] = 3.0;
  qp->ubA[0] = 1.0;
  DenseQpSolver solver;
  auto sol = std::make_unique<DenseSolution>();
  EXPECT_EQ(solver.Solve(*qp, *sol).status, QpStatus::kInfeasible);
}

}  // namespace
}  // namespace alphred::qp::testing
