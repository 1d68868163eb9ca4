// One full MPC cycle (formulate and solve, Mpc::Solve) allocates no heap memory (STYLE 11,
// issue 3 acceptance). This binary replaces malloc (Eigen's allocator) and the global
// operator new / delete (the standard library's) with counting versions; the counting
// window covers Solve() only (and, separately, the synthetic input builder).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include <Eigen/Core>

#include "mpc/mpc_solver.h"
#include "mpc_test_util.h"

#include "../testing/allocation_counter.h"

namespace alphred::mpc {
namespace {

using Window = alphred::testing::AllocationWindow;

// The counter sees both allocators (so a zero below means something).
TEST(MpcAlloc, CounterSeesEigenAndNew) {
  long eigen_count, new_count;
  {
    Window w;
    Eigen::MatrixXd m(20, 20);
    m.setZero();
    eigen_count = w.count();
  }
  {
    Window w;
    auto p = std::make_unique<int>(3);
    new_count = w.count();
  }
  EXPECT_GT(eigen_count, 0);
  EXPECT_GT(new_count, 0);
}

class MpcAllocCase : public ::testing::TestWithParam<std::tuple<MpcForm, bool>> {};

TEST_P(MpcAllocCase, SolveAllocatesNothing) {
  const auto [form, swing] = GetParam();
  const RobotModel robot = testing::TestRobot();
  const LegDynamics dyn(robot);
  MpcConfig config = MakeMpcConfig(robot);
  config.form = form;
  config.swing_dynamics = swing;
  config.deadline_us = 1e9;
  Mpc mpc(config);
  SyntheticGait gait(robot, config, SyntheticGaitParams{}, &dyn);
  auto input = std::make_unique<MpcInput>();
  auto result = std::make_unique<MpcResult>();
  ReferenceCommand cmd;
  cmd.velocity.vx_mps = 0.4;
  StateVec x = testing::StandingState();
  gait.Fill(0.0, x, cmd, input.get());
  mpc.Solve(*input, result.get());   // first cycle outside the window
  long solve_allocs = 0, fill_allocs = 0;
  bool saw_ipm = false;
  for (int n = 1; n < 60; ++n) {
    x[kVel + 1] = n % 7 == 0 ? 0.7 : 0.05;   // some pushes: interior-point iterations too
    {
      Window w;
      gait.Fill(n * 0.01, x, cmd, input.get());
      fill_allocs += w.count();
    }
    {
      Window w;
      // Mid-run a package comes on board (MpcInput::body, MpcStance::SetBody): heavier, with
      // products of inertia (the 3x3 inverse path), from this request on.
      if (n == 30) {
        input->body_from_input = true;
        input->body = RobotSrbParams(config);
        input->body.mass_kg += 2.0;
        input->body.inertia_products_kgm2 = Vec3(0.0, -0.02, 0.0);
      }
      mpc.Solve(*input, result.get());
      solve_allocs += w.count();
    }
    EXPECT_EQ(result->status, MpcStatus::kOk);
    saw_ipm |= result->iterations > 0;
  }
  // A failing cycle (the fallback path) too.
  input->x0[0] = std::nan("");
  {
    Window w;
    mpc.Solve(*input, result.get());
    solve_allocs += w.count();
  }
  EXPECT_EQ(result->status, MpcStatus::kInvalidInput);
  EXPECT_EQ(solve_allocs, 0);
  EXPECT_EQ(fill_allocs, 0);
  EXPECT_TRUE(saw_ipm);
}

INSTANTIATE_TEST_SUITE_P(Forms, MpcAllocCase,
                         ::testing::Combine(::testing::Values(MpcForm::kDirect, MpcForm::kIndirect),
                                            ::testing::Bool()));

}  // namespace
}  // namespace alphred::mpc
