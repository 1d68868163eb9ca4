#include "app/serve_loops.h"

namespace alphred::app {
namespace {

std::size_t MpcSolves(const Simulation& sim) {
  const TimingBuffer* t = sim.controller_stats().solve_timings;   // wherever the controller runs
  return t ? t->count : 0;
}

double MpcRate(const Simulation& sim) { return sim.scenario().mpc.rate_hz; }

// Records a unit's run when its count grew during the tick; interval: simulated time since its
// previous run (the schedule it was meant to keep).
void Unit(LoopTiming& timing, std::size_t count, std::size_t* last_count, double t_s, double* last_t, double start_s,
          double release_s) {
  if (count == *last_count) return;
  *last_count = count;
  timing.Record(start_s, release_s, *last_t >= 0.0 ? t_s - *last_t : 0.0);
  *last_t = t_s;
}

}  // namespace

ServeLoops::ServeLoops(const Simulation& sim)
    : hal(1.0 / sim.robot_const().tick_s()),
      estimator(sim.scenario().estimator_rate_hz),
      controller(sim.controller_rate_hz()),
      mpc(MpcRate(sim)),
      est_count_(sim.estimator_timings().count),
      ctrl_count_(sim.controller_timings().count),
      mpc_count_(MpcSolves(sim)) {}

void ServeLoops::AfterTick(const Simulation& sim, double start_s, double release_s, double t_before_s) {
  hal.Record(start_s, release_s, sim.time_s() - t_before_s);
  Unit(estimator, sim.estimator_timings().count, &est_count_, t_before_s, &est_t_, start_s, release_s);
  Unit(controller, sim.controller_timings().count, &ctrl_count_, t_before_s, &ctrl_t_, start_s, release_s);
  Unit(mpc, MpcSolves(sim), &mpc_count_, t_before_s, &mpc_t_, start_s, release_s);
}

}  // namespace alphred::app
