// The loops `alphred serve` times against the wall clock (summary.json `loops`,
// runtime/loop_timing.h). In the single-process runtime every unit runs inside the HAL tick
// that makes it due (runtime/lockstep_driver.h), so a unit's release is its tick's release.
#pragma once

#include <cstdint>

#include "runtime/loop_timing.h"
#include "runtime/simulation.h"

namespace alphred::app {

class ServeLoops {
 public:
  explicit ServeLoops(const Simulation& sim);
  // After each Simulation::Tick(): the tick began at wall time start_s, released at release_s,
  // simulated time t_before_s -> the simulation's time now.
  void AfterTick(const Simulation& sim, double start_s, double release_s, double t_before_s);

  LoopTiming hal, estimator, controller, mpc;

 private:
  std::size_t est_count_ = 0, ctrl_count_ = 0, mpc_count_ = 0;
  double est_t_ = -1.0, ctrl_t_ = -1.0, mpc_t_ = -1.0;
};

}  // namespace alphred::app
