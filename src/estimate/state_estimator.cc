#include "estimate/state_estimator.h"

#include "core/check.h"

namespace alphred {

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
