// State estimators share one interface: fed every estimator tick with what the HAL gives.
#pragma once

#include "estimate/body_state.h"
#include "hal/robot_io.h"

namespace alphred {

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;
  virtual const char* name() const = 0;
  // Called at the estimator rate (D 2.3: 400 Hz). `truth` is null on a real robot.
  virtual void Update(const hal::SensorFrame& sensors, const hal::GroundTruth* truth) = 0;
  virtual const BodyState& state() const = 0;
};

// Passes the simulator's ground truth through (simulation only; refuses to run without it).
class GroundTruthEstimator final : public StateEstimator {
 public:
  const char* name() const override { return "ground_truth"; }
  void Update(const hal::SensorFrame& sensors, const hal::GroundTruth* truth) override;
  const BodyState& state() const override { return state_; }

 private:
  BodyState state_;
};

}  // namespace alphred
