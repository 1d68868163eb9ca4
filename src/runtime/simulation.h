// Simulation: one scenario wired end to end — the MuJoCo robot behind the HAL, the state
// estimator, the controller and the scoring — advanced one HAL tick at a time in simulated
// time with every loop at its own rate (DESIGN.md "Rates"). Construction loads and allocates
// everything; Tick() allocates nothing, except the planning loop (planner: zmp_qp | nlp) when
// it makes a plan, once per gait period, outside the control cycle.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "core/timing_buffer.h"
#include "estimate/state_estimator.h"
#include "model/robot_model.h"
#include "runtime/estimation_metrics.h"
#include "runtime/log_buffer.h"
#include "runtime/plan_record.h"
#include "runtime/planning_loop.h"
#include "runtime/rate_divider.h"
#include "runtime/run_metrics.h"
#include "runtime/scenario.h"
#include "sim/mujoco_robot.h"

namespace alphred {

using LoopTimings = TimingBuffer;

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);
  // The robot, estimator and controllers keep references to params_: not copyable or movable.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One HAL tick: due loops run (estimator, controller, log), then the HAL steps.
  void Tick();
  bool Done() const;             // duration reached, 1 s after a fall, or a simulation failure
  // Why the simulation failed (a blow-up, sim::MujocoRobot::failure()), or nullptr.
  const char* simulation_failure() const { return robot_->failure(); }
  double time_s() const { return robot_->sensors().t_s; }

  const Scenario& scenario() const { return scenario_; }
  const RobotModel& params() const { return params_; }
  sim::MujocoRobot& robot() { return *robot_; }
  const sim::MujocoRobot& robot_const() const { return *robot_; }
  const Controller& controller() const { return *controller_; }
  const LogBuffer& log() const { return log_; }
  const LoopTimings& controller_timings() const { return ctrl_timing_; }
  const LoopTimings& estimator_timings() const { return est_timing_; }
  double controller_rate_hz() const { return controller_rate_hz_; }
  const hal::JointCommand& last_command() const { return command_; }   // what went to the HAL last
  RunMetrics metrics() const { return metrics_.Finish(); }
  EstimationMetrics estimation_metrics() const { return est_metrics_.Finish(); }
  const StateEstimator& estimator() const { return *estimator_; }
  // The trajectory planner's loop (planner: zmp_qp | nlp), nullptr on the straight line.
  const PlanningLoop* planning() const { return planning_.get(); }
  // Records every problem the planner solves from now on (bench plan); false without one.
  bool RecordPlanProblems(std::vector<RecordedPlanProblem>* sink) {
    if (!planning_) return false;
    planning_->RecordProblems(sink);
    return true;
  }
  // Every plan made, in order (empty on the straight line).
  const std::vector<PlanRecord>& plan_records() const;
  // timing.csv rows: t_s, controller_us (one per controller call).
  bool WriteTimingCsv(const std::string& path) const;

 private:
  void UpdateEstimator();
  void LogRow();
  VelocityCommand CommandAt(double t) const;

  Scenario scenario_;
  const RobotModel params_;   // loaded once; every part below shares it by const reference
  std::unique_ptr<sim::MujocoRobot> robot_;
  std::unique_ptr<StateEstimator> estimator_;
  std::unique_ptr<PlanTracker> plan_tracker_;   // before controller_, which reads it
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<PlanningLoop> planning_;
  double controller_rate_hz_ = 700.0;
  RateDivider estimator_div_, controller_div_, log_div_, planner_div_;
  hal::JointCommand command_;
  VelocityCommand velocity_command_;
  std::size_t next_command_ = 0;
  MetricsAccumulator metrics_;
  EstimationAccumulator est_metrics_;
  LogBuffer log_;
  LoopTimings ctrl_timing_, est_timing_;
  std::vector<float> ctrl_timing_t_;
  long tick_ = 0;
};

}  // namespace alphred
