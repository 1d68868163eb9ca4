#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "core/config_error.h"
#include "qp/stagewise_qp.h"
#include "qp_test_problems.h"

namespace alphred::qp::testing {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/alphred_qp_" + name + ".txt";
}

template <class M>
bool SameBits(const M& a, const M& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!(a.data()[i] == b.data()[i])) return false;   // infinities compare equal too
  }
  return true;
}

TEST(StagewiseQpFile, RoundTripIsExact) {
  auto loaded = std::make_unique<StagewiseQp>();
  for (const ProblemCase& c : ConformanceProblems()) {
    if (c.expect == Expect::kNumericalFailure) continue;   // NaN is rejected on load
    const StagewiseQp& qp = *c.qp;
    const std::string path = TempPath(c.name);
    SaveStagewiseQp(qp, path);
    LoadStagewiseQp(path, *loaded);
    ASSERT_EQ(loaded->nx, qp.nx);
    ASSERT_EQ(loaded->horizon, qp.horizon);
    EXPECT_TRUE(SameBits(loaded->x0, qp.x0));
    for (int k = 0; k < qp.horizon; ++k) {
      const QpStage &a = qp.stages[k], &b = loaded->stages[k];
      EXPECT_TRUE(SameBits(a.A, b.A) && SameBits(a.B, b.B) && SameBits(a.b, b.b) &&
                  SameBits(a.Q, b.Q) && SameBits(a.q, b.q) && SameBits(a.R, b.R) &&
                  SameBits(a.r, b.r) && SameBits(a.lbu, b.lbu) && SameBits(a.ubu, b.ubu) &&
                  SameBits(a.D, b.D) && SameBits(a.d, b.d))
          << c.name << " stage " << k;
    }
    std::remove(path.c_str());
  }
}

std::string LoadError(const std::string& content) {
  const std::string path = TempPath("bad");
  std::ofstream(path) << content;
  auto qp = std::make_unique<StagewiseQp>();
  try {
    LoadStagewiseQp(path, *qp);
  } catch (const ConfigError& e) {
    std::remove(path.c_str());
    return e.key();
  }
  std::remove(path.c_str());
  return "no error";
}

TEST(StagewiseQpFile, MalformedFilesNameTheField) {
  EXPECT_EQ(LoadError("not a qp\n"), "header");
  EXPECT_EQ(LoadError("alphred_stagewise_qp 1\nnx 14 horizon 1\n"), "nx");
  EXPECT_EQ(LoadError("alphred_stagewise_qp 1\nnx 1 horizon 1\nx0 1 1 0.5\n"
                      "stage 0 nu 1 ng 0\nA 1 1 1\nB 1 1 x\n"),
            "stage 0: B");
  EXPECT_EQ(LoadError("alphred_stagewise_qp 1\nnx 1 horizon 1\nx0 1 1 0.5\n"
                      "stage 0 nu 1 ng 0\nA 1 1 1\nB 2 1 1 1\n"),
            "stage 0: B");
  // Finite content but a +inf lower bound: rejected by validation.
  EXPECT_EQ(LoadError("alphred_stagewise_qp 1\nnx 1 horizon 1\nx0 1 1 0.5\n"
                      "stage 0 nu 1 ng 0\nA 1 1 1\nB 1 1 1\nb 1 1 0\nQ 1 1 1\nq 1 1 0\n"
                      "R 1 1 1\nr 1 1 0\nlbu 1 1 inf\nubu 1 1 inf\nD 0 1\nd 0 1\n"),
            "stage 0: lbu");
}

}  // namespace
}  // namespace alphred::qp::testing
