#include "estimate/state_estimator.h"

#include <limits>

#include <Eigen/Cholesky>

#include "core/check.h"
#include "core/so3.h"

namespace alphred {

double BodyNees(const BodyState& estimate, const BodyCov& P, const Vec3& p_WB_m, const Quat& q_WB,
                const Vec3& v_WB_mps) noexcept {
  Eigen::Matrix<double, 9, 1> e;
  e.segment<3>(0) = p_WB_m - estimate.p_WB_m;
  e.segment<3>(3) = v_WB_mps - estimate.v_WB_mps;
  e.segment<3>(6) = Log(estimate.q_WB.toRotationMatrix().transpose() * q_WB.toRotationMatrix());
  const Eigen::LLT<BodyCov> llt(P);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return e.dot(llt.solve(e));
}

void GroundTruthEstimator::Update(const EstimatorInput& in) {
  const hal::GroundTruth* truth = in.truth;
  ALPHRED_CHECK(truth != nullptr, "the ground-truth estimator needs a simulated robot");
  state_.t_s = in.sensors->t_s;
  state_.p_WB_m = truth->p_WB_m;
  state_.q_WB = truth->q_WB;
  state_.v_WB_mps = truth->v_WB_mps;
  state_.w_B_radps = truth->w_B_radps;
  state_.valid = true;
}

}  // namespace alphred
