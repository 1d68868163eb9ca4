// Scorer: what summary.json and `alphred report` say about a run (DESIGN.md), from the
// simulator's ground truth: the run's metrics (eval/run_metrics.h: fall, speed, tracking,
// attitude, cost of transport, torques), fed every HAL tick, and the state estimator's
// (eval/estimation_metrics.h), fed every estimator tick. Apart from the stack: scoring reads
// the truth, which no loop of the stack may. No allocation after construction.
#pragma once

#include "eval/estimation_metrics.h"
#include "eval/run_metrics.h"

namespace alphred {

class Scorer {
 public:
  Scorer(const FallCriteria& criteria, double mass_kg, double peak_torque_nm)
      : run_(criteria, mass_kg, peak_torque_nm) {}

  // After each estimator update, with the truth at the same instant.
  void AddEstimate(const StateEstimator& estimator, const hal::GroundTruth& truth) { estimation_.Add(estimator, truth); }
  // After each HAL step (see MetricsAccumulator::Add).
  void AddTick(const hal::GroundTruth& truth, const VelocityCommand& command, const BodyReference& reference,
               const JointVector& motor_tau_nm, double positive_power_w, double dt_s) {
    run_.Add(truth, command, reference, motor_tau_nm, positive_power_w, dt_s);
  }

  // The current mode's nominal base height (MetricsAccumulator::SetNominalHeight).
  void SetNominalHeight(double nominal_height_m) { run_.SetNominalHeight(nominal_height_m); }
  RunMetrics run() const { return run_.Finish(); }
  EstimationMetrics estimation() const { return estimation_.Finish(); }
  bool fell() const { return run_.fell(); }
  double fall_time_s() const { return run_.fall_time_s(); }

 private:
  MetricsAccumulator run_;
  EstimationAccumulator estimation_;
};

}  // namespace alphred
