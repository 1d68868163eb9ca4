#include "app/bench_mpc.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "core/config_error.h"
#include "core/order_stats.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_solver.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred::app {
namespace {

constexpr int kRecordHorizon = 16;

using Stat = OrderStats;
Stat Stats(const std::vector<double>& v) { return OrderStatsOf(v); }

// Runs the scenario closed loop and copies every MPC input the controller solved.
bool Record(const BenchMpcOptions& o, std::vector<mpc::MpcInput>* inputs, std::string* robot_dir) {
  Scenario s = LoadScenario(o.scenario);
  if (s.controller != ControllerKind::kMpc) throw ConfigError(o.scenario, "controller", "bench mpc needs controller: mpc");
  s.mpc.horizon = kRecordHorizon;
  s.mpc.swing_dynamics = true;
  s.duration_s = std::max(s.duration_s, 1.0 + o.samples / s.mpc.rate_hz);
  *robot_dir = s.robot_dir;
  Simulation sim(s);
  const auto* loco = dynamic_cast<const LocomotionController*>(&sim.controller());
  const auto* stance = loco ? dynamic_cast<const MpcStance*>(&loco->stance()) : nullptr;
  if (!stance) return false;
  inputs->reserve(o.samples);
  std::size_t seen = 0;
  while (!sim.Done() && static_cast<int>(inputs->size()) < o.samples) {
    sim.Tick();
    if (stance->solve_timings()->count != seen) {
      seen = stance->solve_timings()->count;
      inputs->push_back(stance->last_input());
    }
  }
  if (sim.metrics().fell) std::fprintf(stderr, "bench mpc: warning: the recording run fell at %.2f s\n", sim.metrics().fall_time_s);
  return true;
}

}  // namespace

int BenchMpc(const BenchMpcOptions& o, Json* cases_json) {
  std::vector<mpc::MpcInput> inputs;
  std::string robot_dir;
  try {
    if (!Record(o, &inputs, &robot_dir)) {
      std::fprintf(stderr, "alphred bench mpc: the scenario's controller is not the MPC\n");
      return 2;
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "alphred bench mpc: %s\n", e.what());
    return 2;
  }
  const RobotModel params = LoadRobotModel(robot_dir);
  if (!o.quiet) {
    std::printf("bench mpc: %zu inputs recorded from %s (closed loop, N = %d, swing dynamics on)\n",
                inputs.size(), o.scenario.c_str(), kRecordHorizon);
    std::printf("  IPOPT cases and force agreement: every %d-th input (%zu)\n", o.ipopt_every,
                (inputs.size() + o.ipopt_every - 1) / o.ipopt_every);
    std::printf("  %-8s %3s %5s %7s | %17s | %17s | %17s | %6s | %12s\n", "form", "N", "swing", "backend",
                "formulate med/p99", "solve med/p99", "total med/p99", "iters", "max|df| N");
  }
  for (mpc::MpcForm form : {mpc::MpcForm::kDirect, mpc::MpcForm::kIndirect}) {
    for (bool swing : {true, false}) {
      for (int horizon : {10, 16}) {
        mpc::MpcConfig base = mpc::MakeMpcConfig(params);
        base.form = form;
        base.swing_dynamics = swing;
        base.horizon = horizon;
        base.deadline_us = 1e9;   // measure, don't fall back
        // The reference solutions: IPOPT on the direct form of the same problem.
        mpc::MpcConfig ref_config = base;
        ref_config.form = mpc::MpcForm::kDirect;
        ref_config.backend = qp::QpBackendKind::kIpopt;
        mpc::Mpc reference(ref_config);
        std::vector<LimbArray3> ref_forces;
        std::vector<double> ipopt_formulate, ipopt_solve, ipopt_total, ipopt_iters;
        for (std::size_t i = 0; i < inputs.size(); i += o.ipopt_every) {
          const mpc::MpcResult r = reference.Solve(inputs[i]);
          ref_forces.push_back(r.f_W);
          ipopt_formulate.push_back(r.formulate_us);
          ipopt_solve.push_back(r.solve_us);
          ipopt_total.push_back(r.formulate_us + r.solve_us);
          ipopt_iters.push_back(r.iterations);
        }
        // Ours on every input.
        mpc::Mpc ours(base);
        std::vector<double> formulate, solve, total, iters;
        formulate.reserve(inputs.size());
        double max_df = 0.0;
        int failures = 0;
        auto result = std::make_unique<mpc::MpcResult>();
        for (std::size_t i = 0; i < inputs.size(); ++i) {
          ours.Solve(inputs[i], result.get());
          if (result->status != mpc::MpcStatus::kOk) ++failures;
          formulate.push_back(result->formulate_us);
          solve.push_back(result->solve_us);
          total.push_back(result->formulate_us + result->solve_us);
          iters.push_back(result->iterations);
          if (i % o.ipopt_every == 0) {
            const LimbArray3& f_ref = ref_forces[i / o.ipopt_every];
            for (int l = 0; l < kNumLimbs; ++l) max_df = std::max(max_df, (result->f_W[l] - f_ref[l]).cwiseAbs().maxCoeff());
          }
        }
        struct Case {
          const char* backend;
          const std::vector<double>* f;
          const std::vector<double>* s;
          const std::vector<double>* t;
          const std::vector<double>* it;
          double df;
        };
        const char* ours_name = form == mpc::MpcForm::kDirect ? "riccati" : "dense";
        const Case cases[] = {{ours_name, &formulate, &solve, &total, &iters, max_df},
                              {"ipopt", &ipopt_formulate, &ipopt_solve, &ipopt_total, &ipopt_iters, 0.0}};
        for (const Case& c : cases) {
          if (form == mpc::MpcForm::kIndirect && std::string(c.backend) == "ipopt") continue;   // IPOPT solves the direct form
          const Stat sf = Stats(*c.f), ss = Stats(*c.s), st = Stats(*c.t), si = Stats(*c.it);
          if (!o.quiet)
            std::printf("  %-8s %3d %5s %7s | %8.1f %8.1f | %8.1f %8.1f | %8.1f %8.1f | %6.1f | %12.2e%s\n",
                        std::string(mpc::ToString(form)).c_str(), horizon, swing ? "on" : "off", c.backend, sf.median,
                        sf.p99, ss.median, ss.p99, st.median, st.p99, si.median, c.df,
                        (c.f == &formulate && failures) ? " (failures!)" : "");
          Json j = {{"form", std::string(mpc::ToString(form))},
                    {"horizon", horizon},
                    {"swing_dynamics", swing},
                    {"backend", c.backend},
                    {"samples", c.t->size()},
                    {"formulate_us", {{"median", sf.median}, {"p99", sf.p99}}},
                    {"solve_us", {{"median", ss.median}, {"p99", ss.p99}}},
                    {"total_us", {{"median", st.median}, {"p99", st.p99}}},
                    {"iterations", {{"median", si.median}, {"p99", si.p99}}},
                    {"max_force_diff_n", c.df}};
          if (c.f == &formulate) j["failures"] = failures;
          cases_json->push_back(std::move(j));
        }
      }
    }
  }
  return 0;
}

}  // namespace alphred::app
