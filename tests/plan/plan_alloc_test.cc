// What a tracking controller calls each cycle allocates nothing (STYLE 11): ComPlan::Sample
// and the stitching transform. This binary replaces malloc and operator new with counters.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "plan/plan_frame.h"
#include "plan/zmp_qp.h"
#include "plan_test_problems.h"

#include "../testing/allocation_counter.h"

namespace alphred::plan {
namespace {

TEST(PlanAllocation, CounterSeesAllocations) {
  long n = 0;
  {
    ::alphred::testing::AllocationWindow w;
    auto v = std::make_unique<std::vector<int>>(10);
    n = w.count();
  }
  EXPECT_GE(n, 2);
}

TEST(PlanAllocation, SampleAndTransformAllocateNothing) {
  const PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.4));
  ZmpQpPlanner planner;
  auto plan = std::make_unique<ComPlan>();
  auto moved = std::make_unique<ComPlan>();
  ASSERT_EQ(planner.Solve(pb, plan.get()).status, PlanStatus::kSolved);
  double sum = 0.0;
  long n = 0;
  {
    ::alphred::testing::AllocationWindow w;
    for (double t = -0.1; t < pb.duration_s + 0.1; t += 0.002) {
      const PlanSample s = plan->Sample(t);
      sum += s.p_PC_m.sum() + s.p_P_cop_m.sum();
    }
    TransformPlan(*plan, FrameAt(Vec2(0.2, 0.0), 0.3), plan->FirstStepsDone_s(), moved.get());
    sum += moved->Sample(0.1).a_PC_mps2.sum();
    n = w.count();
  }
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(PlanAllocation, ZmpQpSolveAllocatesNothingAfterConstruction) {
  const PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.4));
  ZmpQpPlanner planner;
  auto plan = std::make_unique<ComPlan>();
  ASSERT_EQ(planner.Solve(pb, plan.get()).status, PlanStatus::kSolved);
  long n = 0;
  {
    ::alphred::testing::AllocationWindow w;
    planner.Solve(pb, plan.get());
    n = w.count();
  }
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace alphred::plan
