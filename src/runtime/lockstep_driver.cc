#include "runtime/lockstep_driver.h"

namespace alphred {

LockstepDriver::LockstepDriver(Stack& stack, double tick_s, const LockstepRates& rates)
    : stack_(stack),
      estimator_div_(rates.estimator_hz, tick_s),
      planner_div_(rates.planner_hz, tick_s),
      controller_div_(rates.controller_hz, tick_s),
      log_div_(rates.log_hz, tick_s) {}

void LockstepDriver::Tick(TickObserver* observer) {
  const double t = stack_.time_s();
  const double t_hal = stack_.robot().sensors().t_s;   // fault times are the HAL's
  const FaultSchedule& faults = stack_.faults();
  stack_.StepCommands(t);
  if (estimator_div_.Due(tick_) && !faults.Stopped(FaultProcess::kEstimator, t_hal)) {
    stack_.StepEstimator();
    if (observer) observer->OnEstimated();
  }
  // The planner between estimator and controller, outside the control cycle (it allocates).
  if (stack_.has_planner() && planner_div_.Due(tick_) && !faults.Stopped(FaultProcess::kPlanner, t_hal))
    stack_.StepPlanner(t);
  if (controller_div_.Due(tick_) && !faults.Stopped(FaultProcess::kController, t_hal)) {
    stack_.StepController(t);
    stack_.StepHalWrite();
  }
  if (observer && log_div_.Due(tick_)) observer->OnLogDue();
  stack_.StepHal();
  ++tick_;
  if (observer) observer->OnStepped();
}

}  // namespace alphred
