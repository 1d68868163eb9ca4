#include <gtest/gtest.h>

#include "core/config_error.h"
#include "qp/qp_types.h"

namespace alphred::qp {
namespace {

TEST(QpTypes, BackendKindRoundTrips) {
  for (QpBackendKind k : {QpBackendKind::kRiccati, QpBackendKind::kDense, QpBackendKind::kIpopt}) {
    EXPECT_EQ(ParseQpBackendKind(ToString(k)), k);
  }
  EXPECT_EQ(ToString(QpBackendKind::kRiccati), "riccati");
}

TEST(QpTypes, ParseRejectsUnknownBackendByName) {
  try {
    ParseQpBackendKind("qpoases");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "backend");
    EXPECT_NE(std::string(e.what()).find("qpoases"), std::string::npos);
  }
}

TEST(QpTypes, StatusNames) {
  EXPECT_EQ(ToString(QpStatus::kConverged), "converged");
  EXPECT_EQ(ToString(QpStatus::kMaxIterations), "max_iterations");
  EXPECT_EQ(ToString(QpStatus::kInfeasible), "infeasible");
  EXPECT_EQ(ToString(QpStatus::kNumericalFailure), "numerical_failure");
}

}  // namespace
}  // namespace alphred::qp
