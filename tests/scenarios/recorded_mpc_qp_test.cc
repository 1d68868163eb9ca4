// QP conformance on recorded MPC problems (issue 3): the MPC QPs of a closed-loop MuJoCo trot
// (scenarios/mpc_trot.yaml, recorded while the test runs: the simulation is deterministic),
// solved by each of our backends and by IPOPT. Ours must agree with IPOPT to 1e-6 relative
// in objective, satisfy the constraints, and never return a non-finite number.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "qp/qp_solver.h"
#include "qp/stagewise_qp.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "testing/ipopt.h"

namespace alphred {
namespace {

constexpr int kProblems = 1000;
constexpr double kObjectiveRelTol = 1e-6;
constexpr double kConstraintTol = 1e-8;

std::vector<mpc::MpcInput> RecordInputs(mpc::MpcConfig* config) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.duration_s = 1.0 + kProblems / s.mpc.rate_hz;
  Simulation sim(s);
  const auto& stance = dynamic_cast<const MpcStance&>(dynamic_cast<const LocomotionController&>(sim.controller()).stance());
  *config = mpc::MakeMpcConfig(sim.params());
  config->horizon = s.mpc.horizon;
  config->dt_s = s.mpc.dt_s;
  config->swing_dynamics = s.mpc.swing_dynamics;
  std::vector<mpc::MpcInput> inputs;
  inputs.reserve(kProblems);
  std::size_t seen = 0;
  while (!sim.Done() && static_cast<int>(inputs.size()) < kProblems) {
    sim.Tick();
    if (stance.solve_timings()->count != seen) {
      seen = stance.solve_timings()->count;
      inputs.push_back(stance.last_input());
    }
  }
  return inputs;
}

TEST(RecordedMpcQp, OursAgreeWithIpopt) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  mpc::MpcConfig config;
  const std::vector<mpc::MpcInput> inputs = RecordInputs(&config);
  ASSERT_EQ(static_cast<int>(inputs.size()), kProblems);
  auto qp = std::make_unique<qp::StagewiseQp>();
  auto sol = std::make_unique<qp::StagewiseSolution>();
  auto ref = std::make_unique<qp::StagewiseSolution>();
  qp::QpSolverOptions options;
  auto riccati = qp::MakeStagewiseQpSolver(qp::QpBackendKind::kRiccati, options);
  auto dense = qp::MakeStagewiseQpSolver(qp::QpBackendKind::kDense, options);
  auto active_set = qp::MakeStagewiseQpSolver(qp::QpBackendKind::kActiveSet, options);
  auto ipopt = qp::MakeStagewiseQpSolver(qp::QpBackendKind::kIpopt, options);
  int active = 0;
  for (int p = 0; p < kProblems; ++p) {
    mpc::FormulateDirect(config, inputs[p], qp.get());
    ref->Resize(*qp);
    const qp::QpResult r_ref = ipopt->Solve(*qp, *ref);
    ASSERT_EQ(r_ref.status, qp::QpStatus::kConverged) << "problem " << p;
    for (qp::StagewiseQpSolver* solver : {riccati.get(), dense.get(), active_set.get()}) {
      sol->Resize(*qp);
      const qp::QpResult r = solver->Solve(*qp, *sol);
      const std::string what = std::string(qp::ToString(solver->kind())) + " on problem " + std::to_string(p);
      ASSERT_EQ(r.status, qp::QpStatus::kConverged) << what;
      ASSERT_TRUE(std::isfinite(r.objective)) << what;
      EXPECT_LE(std::abs(r.objective - r_ref.objective), kObjectiveRelTol * std::max(1.0, std::abs(r_ref.objective))) << what;
      const qp::KktResiduals kkt = qp::EvaluateKkt(*qp, *sol);
      EXPECT_LE(kkt.constraints, kConstraintTol) << what;
      for (int k = 0; k < qp->horizon; ++k) ASSERT_TRUE(sol->u[k].allFinite()) << what;
      if (solver == riccati.get() && r.num_active > 0) ++active;
    }
  }
  // The recording exercises the constrained path too (pushes against the friction cone or
  // the f_z bounds), not only the unconstrained shortcut.
  RecordProperty("problems_with_active_constraints", active);
  EXPECT_GT(active, 0);
}

}  // namespace
}  // namespace alphred
