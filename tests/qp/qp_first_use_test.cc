// A solver's first solve after construction takes no page fault (qp/pre_touch.h): the
// workspace is mapped when the solver is built, so a controller's first cycle costs what the
// later ones do. Its own binary: M_MMAP_THRESHOLD makes every large block a fresh mmap,
// whose pages nothing has touched (no reuse of freed heap memory that hides the faults).
#include <gtest/gtest.h>

#include <malloc.h>
#include <sys/resource.h>

#include <memory>

#include "qp/qp_solver.h"
#include "qp_test_problems.h"

namespace alphred::qp::testing {
namespace {

long MinorFaults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

class QpFirstUse : public ::testing::TestWithParam<QpBackendKind> {};

TEST_P(QpFirstUse, FirstSolvesTakeNoPageFault) {
  ASSERT_EQ(mallopt(M_MMAP_THRESHOLD, 64 * 1024), 1);
  // The problems and the solution are the caller's memory: touched by another solver first
  // (its code and stack too).
  auto sol = std::make_unique<StagewiseSolution>();
  {
    auto warm = MakeStagewiseQpSolver(GetParam());
    for (const ProblemCase& c : ConformanceProblems()) warm->Solve(*c.qp, *sol);
  }
  auto fresh = MakeStagewiseQpSolver(GetParam());
  long faults = 0;
  for (const ProblemCase& c : ConformanceProblems()) {
    const long before = MinorFaults();
    fresh->Solve(*c.qp, *sol);
    faults += MinorFaults() - before;
  }
  EXPECT_EQ(faults, 0);
}

// The check can fail: a block of the workspace's size, fresh from mmap, faults when first
// written (what a solver without PreTouch does in its first solves).
TEST(QpFirstUseCheck, FreshBlockFaultsWhenFirstWritten) {
  ASSERT_EQ(mallopt(M_MMAP_THRESHOLD, 64 * 1024), 1);
  std::unique_ptr<unsigned char[]> block(new unsigned char[1 << 20]);   // default-initialized: not written
  const long before = MinorFaults();
  for (std::size_t i = 0; i < (1 << 20); i += 4096) block[i] = 1;
  EXPECT_GT(MinorFaults() - before, 100);
}

// The direct form's backends. The dense (condensing) backend keeps heap matrices and still
// faults in its first solves (357 pages here): not done.
INSTANTIATE_TEST_SUITE_P(OurBackends, QpFirstUse,
                         ::testing::Values(QpBackendKind::kRiccati, QpBackendKind::kActiveSet),
                         [](const auto& info) { return std::string(ToString(info.param)); });

}  // namespace
}  // namespace alphred::qp::testing
