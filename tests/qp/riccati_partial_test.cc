// StagewiseSystem::Factorize(w, top), the active-set backend's partial refactorization: with
// only stages 0..top changed, refactorizing those on the kept factors of the stages above
// must give the Newton step of a fresh, full factorization (the reference), on one of issue
// 17's recorded MPC problems (nx = 13, stages of 6 and 12 inputs, A = I + sparse N).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "qp/stagewise_qp.h"
#include "qp/stagewise_system.h"

namespace alphred::qp::testing {
namespace {

using System = internal::StagewiseSystem<kMaxNx>;
using internal::IpmVector;

// Both are the same recursion on the same data; only the order of evaluation of stages
// above top differs (none): the steps agree to rounding.
constexpr double kRelTol = 1e-10;

struct Fixture {
  std::unique_ptr<StagewiseQp> qp = std::make_unique<StagewiseQp>();
  std::unique_ptr<System> kept = std::make_unique<System>(), fresh = std::make_unique<System>();
  IpmVector w, rhs, du_kept, du_fresh;
  std::mt19937 rng{17};

  Fixture() {
    LoadStagewiseQp(std::string(ALPHRED_SOURCE_DIR) + "/tests/qp/data/trot_n16_input261.qp", *qp);
    EXPECT_TRUE(kept->Setup(*qp));
    EXPECT_TRUE(fresh->Setup(*qp));
    w.resize(kept->m());
    rhs.resize(kept->n());
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Eigen::Index i = 0; i < rhs.size(); ++i) rhs[i] = 100.0 * u(rng);
    RandomWeights(0, kept->m());
  }
  void RandomWeights(int row_begin, int row_end) {
    std::uniform_real_distribution<double> e(-3.0, 3.0);
    for (int r = row_begin; r < row_end; ++r) w[r] = std::pow(10.0, e(rng));
  }
  // max |du_kept - du_fresh| / max |du_fresh|
  double StepDifference() {
    kept->Solve(rhs, du_kept);
    EXPECT_TRUE(fresh->Factorize(w));
    fresh->Solve(rhs, du_fresh);
    return (du_kept - du_fresh).cwiseAbs().maxCoeff() / du_fresh.cwiseAbs().maxCoeff();
  }
};

TEST(RiccatiPartialFactorization, MatchesAFullOneWhenOnlyStagesUpToTopChanged) {
  Fixture f;
  ASSERT_EQ(f.qp->horizon, 16);
  ASSERT_TRUE(f.kept->Factorize(f.w));
  for (int top : {0, 3, 9, 15}) {
    f.RandomWeights(f.kept->row_begin(0), f.kept->row_begin(top + 1));
    ASSERT_TRUE(f.kept->Factorize(f.w, top));
    EXPECT_LE(f.StepDifference(), kRelTol) << "top " << top;
  }
  // top = -1: nothing changed, nothing refactorized.
  ASSERT_TRUE(f.kept->Factorize(f.w, -1));
  EXPECT_LE(f.StepDifference(), kRelTol);
}

TEST(RiccatiPartialFactorization, KeepsTheStagesAboveTop) {
  // A change above top that is not refactorized must show: the factors above top are the
  // kept ones, not recomputed (else the test above would hold for any implementation).
  Fixture f;
  ASSERT_TRUE(f.kept->Factorize(f.w));
  f.RandomWeights(f.kept->row_begin(0), f.kept->row_begin(10));
  ASSERT_TRUE(f.kept->Factorize(f.w, 8));   // stage 9 changed but not refactorized
  EXPECT_GT(f.StepDifference(), 1e-6);
}

}  // namespace
}  // namespace alphred::qp::testing
