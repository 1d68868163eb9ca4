// `alphred bench mpc`: as D 4.3.4.3 replayed one series of robot states for every method,
// records the MPC inputs of the 0.4 m/s trot (scenarios/mpc_trot.yaml, run closed loop in
// MuJoCo with N = 16 and swing dynamics) once and replays them to every case:
// form (direct, indirect) x swing dynamics (on, off) x horizon (10, 16) x backend (ours,
// IPOPT). Shorter horizons use the first N stages of each recorded input. Every solution is
// compared with the exact active-set reference (bench/exact_reference.h) on every input, and
// with IPOPT on every ipopt_every-th; "constrained" problems are those whose reference has
// an active row.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/json.h"

namespace alphred::app {

struct BenchMpcOptions {
  std::string scenario;          // default: <repo>/scenarios/mpc_trot.yaml
  int samples = 10000;           // recorded inputs (the scenario is lengthened to reach them)
  int ipopt_every = 20;          // IPOPT cases and force agreement on every k-th input
  // Our backends' cases run `repeat` identical Mpc instances, each solving every input in
  // turn (so each carries the same warm start). The table's times are the first instance's:
  // one solve per input, as a controller cycle makes. The fastest of the instances per input
  // is printed apart: the later instances solve an input whose data, code and branch history
  // the first one just ran, so that minimum removes preemption and is optimistic too.
  int repeat = 1;
  // Under `valgrind --tool=callgrind --instr-atstart=no`: each listed input's first-instance
  // direct-form solve with swing dynamics (active_set, riccati) is counted alone and dumped as "input I FORM NN swing_S BACKEND"
  // (callgrind's per-dump totals: that input's instructions, load-independent). Ranges of
  // input indices, first and last included. Without valgrind: no effect.
  std::vector<std::pair<int, int>> callgrind_inputs;
  bool quiet = false;
  // Input index and file: the N = 16, swing-dynamics direct QP of that input is saved in
  // qp::SaveStagewiseQp's format (test data of issue 17).
  std::vector<std::pair<int, std::string>> save_qps;
  // Instead of the timing cases: run the scenario as it is (its horizon and rate) and, over
  // its MPC solves after 3 s, how far the first-stage stance forces' yaw moment about the CoM
  // leads the negated predicted stage-0 swing yaw moment (D (4.27)), by cross-correlation at
  // the MPC's rate with parabolic interpolation, and the least-squares gain at that lead
  // (issue 17, docs/performance.md "fifth pass"). Simulation figures: load-independent.
  bool yaw_lead = false;
};

int BenchMpc(const BenchMpcOptions& options, Json* cases);

}  // namespace alphred::app
