// Simulation: one scenario in MuJoCo, composed of the parts that each do one thing:
//   sim::MujocoRobot   the HAL (hal::RobotInterface) over the physics;
//   ScenarioTimeline   the command source (runtime/command_source.h);
//   Stack              estimator, behaviour, controllers, MPC and planner (runtime/stack.h);
//   LockstepDriver     the simulated clock and the loops' rates (runtime/lockstep_driver.h);
//   LogWriter          log.csv rows (runtime/log_writer.h);
//   Scorer             summary.json's metrics (eval/scorer.h).
// Construction loads and allocates everything; Tick() allocates nothing, except the planning
// loop (planner: zmp_qp | nlp) when it makes a plan, once per gait period, outside the
// control cycle.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "core/timing_buffer.h"
#include "estimate/state_estimator.h"
#include "eval/scorer.h"
#include "eval/task_scorer.h"
#include "model/robot_model.h"
#include "runtime/command_source.h"
#include "runtime/lockstep_driver.h"
#include "runtime/log_buffer.h"
#include "runtime/log_writer.h"
#include "planner/plan_record.h"
#include "runtime/process_controller.h"
#include "runtime/process_estimator.h"
#include "runtime/process_mpc.h"
#include "runtime/process_planner.h"
#include "runtime/safety_layer.h"
#include "planner/planning_loop.h"
#include "runtime/scenario.h"
#include "runtime/stack.h"
#include "sim/mujoco_robot.h"

namespace alphred {

using LoopTimings = TimingBuffer;

class Simulation final : private TickObserver {
 public:
  explicit Simulation(const Scenario& scenario, const SafetyLayerConfig* safety = nullptr);
  // The same with the user's commands from `commands` (teleop, `alphred serve --teleop`)
  // instead of the scenario's timeline; commands must outlive the simulation.
  // With `safety`, the stack drives the robot through a SafetyLayer (runtime/safety_layer.h).
  Simulation(const Scenario& scenario, CommandSource& commands, const SafetyLayerConfig* safety = nullptr);
  ~Simulation() override;
  // The robot, estimator and controllers keep references to params_: not copyable or movable.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One HAL tick (LockstepDriver::Tick), with the log row and the score.
  void Tick();
  bool Done() const;             // duration reached, 1 s after a fall, or a simulation failure
  // Why the simulation failed (a blow-up, sim::MujocoRobot::failure()), or nullptr.
  // Or a state estimate that went non-finite (issue 15 item 9): nothing after it is control.
  const char* simulation_failure() const { return robot_->failure() ? robot_->failure() : estimate_failure_; }
  double time_s() const { return robot_->sensors().t_s; }

  const Scenario& scenario() const { return scenario_; }
  const RobotModel& params() const { return params_; }
  sim::MujocoRobot& robot() { return *robot_; }
  const sim::MujocoRobot& robot_const() const { return *robot_; }
  const Stack& stack() const { return *stack_; }
  const LockstepDriver& driver() const { return driver_; }
  // The MPC's own process (`runtime: {processes: true}` with controller: mpc), else nullptr.
  const ProcessMpc* process_mpc() const { return process_mpc_.get(); }
  // The controller's own process (`runtime: {processes: true}`: every scenario), else nullptr.
  const ProcessController* process_controller() const { return process_controller_.get(); }
  // The trajectory planner's own process (`runtime: {processes: true}` with planner: zmp_qp | nlp), else nullptr.
  const ProcessPlanner* process_planner() const { return process_planner_.get(); }
  // The estimator's own process (`runtime: {processes: true}`), else nullptr.
  const ProcessEstimator* process_estimator() const { return process_estimator_.get(); }
  // The HAL-side safety layer, when built with one.
  SafetyLayer* safety_layer() { return safety_.get(); }
  const SafetyLayer* safety_layer() const { return safety_.get(); }
  const Controller& controller() const { return stack_->controller(); }   // its name and kind (Stack::controller)
  const char* controller_name() const { return stack_->controller_name(); }   // wherever the cycle ran
  ControllerStats controller_stats() const { return stack_->controller_stats(); }
  const LogBuffer& log() const { return log_.log(); }
  const LoopTimings& controller_timings() const { return stack_->controller_timings(); }
  const LoopTimings& estimator_timings() const { return stack_->estimator_timings(); }
  double controller_rate_hz() const { return stack_->controller_rate_hz(); }
  const hal::JointCommand& last_command() const { return stack_->joint_command(); }   // what went to the HAL last
  RunMetrics metrics() const { return scorer_.run(); }
  EstimationMetrics estimation_metrics() const { return scorer_.estimation(); }
  // The tasks' ground-truth scores, by TaskRequest::index (eval/task_scorer.h).
  const TaskScorer& task_scores() const { return task_scorer_; }
  const StateEstimator& estimator() const { return stack_->estimator(); }
  // The trajectory planner's loop (planner: zmp_qp | nlp), nullptr on the straight line.
  const PlanningLoop* planning() const { return stack_->planning(); }
  // Records every problem the planner solves from now on (bench plan); false without one.
  bool RecordPlanProblems(std::vector<RecordedPlanProblem>* sink) {
    PlanningLoop* p = stack_->planning();
    if (!p) return false;
    p->RecordProblems(sink);
    return true;
  }
  // Every plan made, in order (empty on the straight line).
  const std::vector<PlanRecord>& plan_records() const;
  // timing.csv rows: t_s, controller_us (one per controller call).
  bool WriteTimingCsv(const std::string& path) const;

 private:
  Simulation(const Scenario& scenario, CommandSource* commands, const SafetyLayerConfig* safety);
  void OnEstimated() override;
  void OnLogDue() override;
  void OnStepped() override;
  double NominalHeightNow() const;   // the fall test's, of the mode machine's state

  Scenario scenario_;
  const RobotModel params_;   // loaded once; every part below shares it by const reference
  std::unique_ptr<sim::MujocoRobot> robot_;
  std::unique_ptr<SafetyLayer> safety_;   // between the stack and robot_, when asked for
  ScenarioTimeline timeline_;
  std::unique_ptr<Stack> stack_;
  LockstepDriver driver_;
  LogWriter log_;
  Scorer scorer_;
  TaskScorer task_scorer_;
  // Last: forked from the built stack, stopped first.
  std::unique_ptr<ProcessEstimator> process_estimator_;
  const char* estimate_failure_ = nullptr;
  std::unique_ptr<ProcessMpc> process_mpc_;
  std::unique_ptr<ProcessController> process_controller_;   // forked after the MPC's: inherits its topics
  std::unique_ptr<ProcessPlanner> process_planner_;         // forked last, stopped first
};

}  // namespace alphred
