// The conformance suite every StagewiseQpSolver backend runs (STYLE 13): each result is
// checked against the problem's KKT conditions and against IPOPT on the same problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <tuple>

#include "qp/ipopt_solver.h"
#include "qp/qp_solver.h"
#include "qp_test_problems.h"
#include "qp_tolerances.h"
#include "testing/ipopt.h"

namespace alphred::qp::testing {
namespace {

struct Reference {
  QpResult result;
  std::shared_ptr<StagewiseSolution> sol;
};

// IPOPT's answer per problem, computed once.
const Reference& IpoptReference(const ProblemCase& c) {
  static std::map<std::string, Reference> cache;
  auto it = cache.find(c.name);
  if (it == cache.end()) {
    Reference ref;
    ref.sol = std::make_shared<StagewiseSolution>();
    IpoptQpSolver ipopt;
    ref.result = ipopt.Solve(*c.qp, *ref.sol);
    it = cache.emplace(c.name, ref).first;
  }
  return it->second;
}

bool SolutionFinite(const StagewiseQp& qp, const StagewiseSolution& sol) {
  for (int k = 0; k < qp.horizon; ++k) {
    if (!sol.x[k + 1].allFinite() || !sol.u[k].allFinite() || !sol.pi[k].allFinite() ||
        !sol.lam_lbu[k].allFinite() || !sol.lam_ubu[k].allFinite() || !sol.lam_d[k].allFinite()) {
      return false;
    }
  }
  return true;
}

// Scale of the Lagrangian's gradient terms, for a relative stationarity test.
double GradientScale(const StagewiseQp& qp, const StagewiseSolution& sol) {
  double scale = 1.0;
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    if (s.nu() > 0) scale = std::max(scale, (s.R * sol.u[k] + s.r).cwiseAbs().maxCoeff());
    scale = std::max(scale, (s.Q * sol.x[k + 1] + s.q).cwiseAbs().maxCoeff());
  }
  return scale;
}

class QpConformance : public ::testing::TestWithParam<std::tuple<QpBackendKind, int>> {};

TEST_P(QpConformance, MatchesKktAndIpopt) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const auto [kind, index] = GetParam();
  const ProblemCase& c = ConformanceProblems()[index];
  const StagewiseQp& qp = *c.qp;
  auto solver = MakeStagewiseQpSolver(kind);
  ASSERT_EQ(solver->kind(), kind);
  auto sol = std::make_unique<StagewiseSolution>();
  const QpResult res = solver->Solve(qp, *sol);

  // Never NaN, whatever the status.
  EXPECT_TRUE(std::isfinite(res.objective));
  EXPECT_TRUE(std::isfinite(res.primal_residual) && std::isfinite(res.dual_residual));
  EXPECT_TRUE(SolutionFinite(qp, *sol));

  switch (c.expect) {
    case Expect::kInfeasible:
      EXPECT_EQ(res.status, QpStatus::kInfeasible) << ToString(res.status);
      return;
    case Expect::kNumericalFailure:
      EXPECT_EQ(res.status, QpStatus::kNumericalFailure) << ToString(res.status);
      return;
    case Expect::kSolvable: break;
  }
  ASSERT_EQ(res.status, QpStatus::kConverged) << ToString(res.status);

  const KktResiduals kkt = EvaluateKkt(qp, *sol);
  EXPECT_LE(kkt.constraints, kConstraintTol);
  EXPECT_LE(kkt.dynamics, kDynamicsTol);
  EXPECT_LE(kkt.dual_sign, kComplementarityTol);
  EXPECT_LE(kkt.complementarity, kComplementarityTol);
  EXPECT_LE(kkt.stationarity, kStationarityRelTol * GradientScale(qp, *sol));
  // The backend's own residuals are small too.
  EXPECT_LE(res.primal_residual, kConstraintTol);
  EXPECT_LE(res.dual_residual, kStationarityRelTol * GradientScale(qp, *sol));
  EXPECT_NEAR(res.objective, StagewiseObjective(qp, *sol), 1e-9 * std::max(1.0, std::abs(res.objective)));

  const Reference& ref = IpoptReference(c);
  ASSERT_EQ(ref.result.status, QpStatus::kConverged);
  EXPECT_NEAR(res.objective, ref.result.objective,
              kObjectiveRelTol * std::max(1.0, std::abs(ref.result.objective)));
  for (int k = 0; k < qp.horizon; ++k) {
    for (int i = 0; i < qp.stages[k].nu(); ++i) {
      EXPECT_NEAR(sol->u[k][i], ref.sol->u[k][i], kInputAbsTol) << "stage " << k << " input " << i;
    }
  }
}

// Reported iterations and active-set size are consistent with the solution.
TEST_P(QpConformance, ReportsActiveRowsOnlyWithMultipliers) {
  const auto [kind, index] = GetParam();
  const ProblemCase& c = ConformanceProblems()[index];
  if (c.expect != Expect::kSolvable || kind == QpBackendKind::kIpopt) GTEST_SKIP();
  auto solver = MakeStagewiseQpSolver(kind);
  auto sol = std::make_unique<StagewiseSolution>();
  const QpResult res = solver->Solve(*c.qp, *sol);
  ASSERT_EQ(res.status, QpStatus::kConverged);
  double max_lam = 0.0;
  for (int k = 0; k < c.qp->horizon; ++k) {
    max_lam = std::max({max_lam, sol->lam_lbu[k].size() ? sol->lam_lbu[k].maxCoeff() : 0.0,
                        sol->lam_ubu[k].size() ? sol->lam_ubu[k].maxCoeff() : 0.0,
                        sol->lam_d[k].size() ? sol->lam_d[k].maxCoeff() : 0.0});
  }
  // Zero iterations means the unconstrained minimizer was accepted: no multiplier at all.
  if (res.iterations == 0) {
    EXPECT_EQ(res.num_active, 0);
    EXPECT_EQ(max_lam, 0.0);
  } else {
    EXPECT_GT(res.num_active, 0);
    EXPECT_GT(max_lam, 0.0);
  }
}

std::string CaseName(const ::testing::TestParamInfo<std::tuple<QpBackendKind, int>>& info) {
  return std::string(ToString(std::get<0>(info.param))) + "_" +
         ConformanceProblems()[std::get<1>(info.param)].name;
}

INSTANTIATE_TEST_SUITE_P(
    AllBackends, QpConformance,
    ::testing::Combine(::testing::Values(QpBackendKind::kRiccati, QpBackendKind::kDense,
                                         QpBackendKind::kIpopt, QpBackendKind::kActiveSet),
                       ::testing::Range(0, static_cast<int>(ConformanceProblems().size()))),
    CaseName);

// The unconstrained shortcut and the full interior-point run reach the same solution.
TEST(RiccatiQpSolver, ShortcutOffGivesSameSolution) {
  for (const ProblemCase& c : ConformanceProblems()) {
    if (c.expect != Expect::kSolvable) continue;
    QpSolverOptions off;
    off.try_unconstrained_first = false;
    auto a = MakeStagewiseQpSolver(QpBackendKind::kRiccati);
    auto b = MakeStagewiseQpSolver(QpBackendKind::kRiccati, off);
    auto sa = std::make_unique<StagewiseSolution>(), sb = std::make_unique<StagewiseSolution>();
    const QpResult ra = a->Solve(*c.qp, *sa), rb = b->Solve(*c.qp, *sb);
    ASSERT_EQ(rb.status, QpStatus::kConverged) << c.name;
    EXPECT_NEAR(ra.objective, rb.objective, kObjectiveRelTol * std::max(1.0, std::abs(ra.objective)))
        << c.name;
  }
}

// IPOPT reads ./ipopt.opt unless told not to: a stray one must not change the reference.
TEST(IpoptQpSolver, IgnoresStrayOptionFile) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const ProblemCase& c = ConformanceProblems()[4];   // has active rows: needs iterations
  {
    std::ofstream opt("ipopt.opt");
    opt << "max_iter 1\nprint_level 5\n";
  }
  IpoptQpSolver ipopt;
  auto sol = std::make_unique<StagewiseSolution>();
  const QpResult res = ipopt.Solve(*c.qp, *sol);
  std::remove("ipopt.opt");
  EXPECT_EQ(res.status, QpStatus::kConverged);
  EXPECT_GT(res.iterations, 1);
}

// Warm starting from the previous solve keeps the answer (the MPC solves similar problems).
TEST(RiccatiQpSolver, WarmStartSequenceMatchesCold) {
  QpSolverOptions warm;
  warm.warm_start = true;
  auto w = MakeStagewiseQpSolver(QpBackendKind::kRiccati, warm);
  auto cold = MakeStagewiseQpSolver(QpBackendKind::kRiccati);
  auto sw = std::make_unique<StagewiseSolution>(), sc = std::make_unique<StagewiseSolution>();
  for (const ProblemCase& c : ConformanceProblems()) {
    if (c.expect != Expect::kSolvable) continue;
    const QpResult rw = w->Solve(*c.qp, *sw), rc = cold->Solve(*c.qp, *sc);
    ASSERT_EQ(rw.status, QpStatus::kConverged) << c.name;
    EXPECT_NEAR(rw.objective, rc.objective, kObjectiveRelTol * std::max(1.0, std::abs(rc.objective)))
        << c.name;
  }
}

}  // namespace
}  // namespace alphred::qp::testing
