// StillStack: a scenario's whole Stack on a StillRobot (a fake HAL standing still, no
// simulator) with the ground truth for its estimate, driven in lockstep at the scenario's
// estimator rate and its controller's rate; for the allocation tests of the control cycle.
// Header-only: a test that includes it links alphred::runtime.
#pragma once

#include <memory>
#include <string>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "runtime/command_source.h"
#include "runtime/lockstep_driver.h"
#include "runtime/scenario.h"
#include "runtime/stack.h"
#include "still_robot.h"

namespace alphred::testing {

class StillStack {
 public:
  // scenario_path: the scenario file (robot, mode, commands, rates; its estimator replaced by
  // the ground truth). Ticks warmup_ticks times, past the controller's first-call latch.
  explicit StillStack(const std::string& scenario_path, int warmup_ticks = 100)
      : scenario_(OnGroundTruth(LoadScenario(scenario_path))),
        params_(LoadRobotModel(scenario_.robot_dir)),
        robot_(params_, PoseOf(scenario_.mode)),
        timeline_(scenario_.commands) {
    robot_.recording = false;
    stack_ = std::make_unique<Stack>(scenario_, params_, robot_, timeline_);   // large (the MPC's messages)
    LockstepRates rates;
    rates.estimator_hz = scenario_.estimator_rate_hz;
    rates.controller_hz = stack_->controller_rate_hz();
    driver_ = std::make_unique<LockstepDriver>(*stack_, robot_.tick_s(), rates);
    Tick(warmup_ticks);
  }
  StillStack(const StillStack&) = delete;
  StillStack& operator=(const StillStack&) = delete;

  void Tick(int n) {
    for (int k = 0; k < n; ++k) driver_->Tick(nullptr);
  }
  Stack& stack() { return *stack_; }
  const StillRobot& robot() const { return robot_; }
  const RobotModel& params() const { return params_; }
  // The MPC controller's stance (the scenario's controller must be the MPC's). The stack hands
  // its controller out read-only; the test owns the stack, so it may reconfigure the stance
  // between ticks, as the stack's own units do (MpcStance::SetBody).
  MpcStance& mpc_stance() {
    auto& loco = const_cast<LocomotionController&>(dynamic_cast<const LocomotionController&>(stack_->controller()));
    return dynamic_cast<MpcStance&>(loco.stance());
  }

 private:
  static Scenario OnGroundTruth(Scenario s) {
    s.estimator = EstimatorKind::kGroundTruth;
    return s;
  }

  Scenario scenario_;
  RobotModel params_;
  StillRobot robot_;
  ScenarioTimeline timeline_;
  std::unique_ptr<Stack> stack_;
  std::unique_ptr<LockstepDriver> driver_;
};

}  // namespace alphred::testing
