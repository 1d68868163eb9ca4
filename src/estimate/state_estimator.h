// State estimators share one interface: fed every estimator tick with what the HAL gives.
#pragma once

#include <array>

#include "estimate/body_state.h"
#include "hal/robot_io.h"

namespace alphred {

// What an estimator sees each tick. The contact probabilities come from the controller's
// contact estimator (D 6.1's future work); a controller without one passes the switches
// (1 or 0).
struct EstimatorInput {
  const hal::SensorFrame* sensors = nullptr;
  const hal::GroundTruth* truth = nullptr;            // null on a real robot
  std::array<double, kNumLimbs> contact_probability{};
};

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;
  virtual const char* name() const = 0;
  // Called at the estimator rate (D 2.3: 400 Hz). Never allocates, never throws.
  virtual void Update(const EstimatorInput& in) = 0;
  virtual const BodyState& state() const = 0;
};

// Passes the simulator's ground truth through (simulation only; refuses to run without it).
class GroundTruthEstimator final : public StateEstimator {
 public:
  const char* name() const override { return "ground_truth"; }
  void Update(const EstimatorInput& in) override;
  const BodyState& state() const override { return state_; }

 private:
  BodyState state_;
};

}  // namespace alphred
