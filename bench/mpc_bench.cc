// mpc_bench: formulate and solve times of the MPC (not a test: times are measured, never
// asserted). Records the inputs of a synthetic 0.4 m/s trot (SyntheticGait, 0.25 s / 0.25 s,
// joint-space swing predictions) driving the SRB plant in closed loop at 250 Hz, then replays
// the same inputs to every case, as D 4.3.4.3 replays one series of states:
// horizon (10, 16) x form (direct, indirect) x swing dynamics (on, off), our backends.
// Also the first-step force difference against IPOPT on every 25th problem.
//
// Usage: mpc_bench [ROBOT_DIR] [--samples N] [--no-ipopt] [--form direct|indirect] [--repeat R]
//   (default robots/alphred2, 2500 samples; --no-ipopt skips the reference check, whose
//   solves dominate the run time, e.g. for profiling; --form runs one form only; --repeat R
//   solves every input R times in a row and keeps the fastest time of each: for comparing
//   builds on a loaded machine, where preemption inflates single samples; default 1)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "mpc/mpc_solver.h"
#include "testing/synthetic_gait.h"
#include "qp/qp_solver.h"

namespace {

using namespace alphred;
using namespace alphred::mpc;

struct Stats {
  double median = 0.0, p99 = 0.0;
};

Stats Summarize(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Stats s;
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(v.size())))];
  return s;
}

std::vector<MpcInput> Record(const RobotModel& robot, const LegDynamics& dynamics, int horizon,
                             int samples, std::vector<double>* fill_us) {
  MpcConfig config = MakeMpcConfig(robot);
  config.horizon = horizon;
  Mpc mpc(config);
  SyntheticGait gait(robot, config, SyntheticGaitParams{}, &dynamics);
  SrbParams plant{config.mass_kg,
                  Vec3(config.inertia_kgm2.x(), config.inertia_kgm2.y(), config.EffectiveYawInertia()),
                  config.gravity_mps2};
  const double dt_ctrl = 0.004;
  StateVec x = StateVec::Zero();
  x[kPos + 2] = 0.4;
  x[kGrav] = config.gravity_mps2;
  ReferenceCommand cmd;
  std::vector<MpcInput> inputs;
  inputs.reserve(samples);
  MpcInput input;
  for (int s = 0; s < samples; ++s) {
    const double t = s * dt_ctrl;
    cmd.velocity.vx_mps = std::min(0.4, 0.4 * t / 1.0);   // ramp to 0.4 m/s over the first second
    const auto a = std::chrono::steady_clock::now();
    gait.Fill(t, x, cmd, &input);
    const auto b = std::chrono::steady_clock::now();
    fill_us->push_back(std::chrono::duration<double, std::micro>(b - a).count());
    inputs.push_back(input);
    const MpcResult r = mpc.Solve(input);
    for (int sub = 0; sub < 4; ++sub) {
      ContactArray stance;
      for (int i = 0; i < kNumLimbs; ++i) stance[i] = gait.InStance(i, t + sub * 0.001);
      x = SrbStep(plant, x, stance, input.p_WF[0], r.f_W, 0.001);
    }
  }
  return inputs;
}

}  // namespace

int main(int argc, char** argv) {
  std::string robot_dir = std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2";
  int samples = 2500;
  bool ipopt = true;
  std::string only_form;
  int repeat = 1;
  using alphred::app::ValueCheck;
  alphred::app::Program program("formulate and solve times of the MPC on synthetic trot inputs", "mpc_bench");
  alphred::app::Arguments args = program.arguments();
  args.Option("robot_dir", robot_dir, "the robot folder").ShowDefault();
  args.Option("--samples", samples, "synthetic inputs").Check(ValueCheck::Range(1, 1000000)).ShowDefault();
  args.Option("--form", only_form, "run one form only").Check(ValueCheck::OneOf({"direct", "indirect"}));
  args.Option("--repeat", repeat, "solves per input, the fastest kept").Check(ValueCheck::Range(1, 1000));
  bool no_ipopt = false;
  args.Flag("--no-ipopt", no_ipopt, "skip the reference check against IPOPT");
  if (const auto status = alphred::app::ParseStandalone(program, argc, argv)) return *status;
  ipopt = !no_ipopt;
  const RobotModel robot = LoadRobotModel(robot_dir);
  const LegDynamics dynamics(robot);

  std::printf("mpc_bench: %d synthetic 0.4 m/s trot inputs, robot %s\n", samples, robot.name.c_str());
  std::printf("%-8s %2s %-5s %-8s | %9s %9s | %9s %9s | %9s %9s | %5s %5s | %10s\n", "form", "N",
              "swing", "backend", "form_med", "form_p99", "solve_med", "solve_p99", "total_med",
              "total_p99", "it_md", "it_mx", "max_df_N");
  for (int horizon : {10, 16}) {
    std::vector<double> fill_us;
    const std::vector<MpcInput> inputs = Record(robot, dynamics, horizon, samples, &fill_us);
    const Stats fill = Summarize(fill_us);
    for (MpcForm form : {MpcForm::kDirect, MpcForm::kIndirect}) {
      if (!only_form.empty() && ToString(form) != only_form) continue;
      for (bool swing : {true, false}) {
        MpcConfig config = MakeMpcConfig(robot);
        config.horizon = horizon;
        config.form = form;
        config.swing_dynamics = swing;
        config.backend = form == MpcForm::kDirect ? qp::QpBackendKind::kRiccati
                                                  : qp::QpBackendKind::kDense;
        config.deadline_us = 1e9;   // measure, do not fall back
        Mpc mpc(config);
        auto reference = qp::MakeStagewiseQpSolver(qp::QpBackendKind::kIpopt);
        qp::StagewiseSolution ref_sol;
        std::vector<double> f_us, s_us, t_us, its;
        double max_df = 0.0;
        int failures = 0;
        MpcResult r;
        for (size_t n = 0; n < inputs.size(); ++n) {
          double f_best = 1e300, s_best = 1e300, t_best = 1e300;
          for (int rep = 0; rep < repeat; ++rep) {
            mpc.Solve(inputs[n], &r);
            f_best = std::min(f_best, r.formulate_us);
            s_best = std::min(s_best, r.solve_us);
            t_best = std::min(t_best, r.formulate_us + r.solve_us);
          }
          if (r.status != MpcStatus::kOk) ++failures;
          f_us.push_back(f_best);
          s_us.push_back(s_best);
          t_us.push_back(t_best);
          its.push_back(r.iterations);
          if (ipopt && n % 25 == 0) {
            const qp::QpResult q = reference->Solve(mpc.qp(), ref_sol);
            if (q.status != qp::QpStatus::kConverged) continue;
            int col = 0;
            for (int i = 0; i < kNumLimbs; ++i) {
              if (!inputs[n].contact[0][i]) continue;
              max_df = std::max(max_df, (ref_sol.u[0].segment<3>(col) - r.f_W[i]).cwiseAbs().maxCoeff());
              col += 3;
            }
          }
        }
        const Stats f = Summarize(f_us), s = Summarize(s_us), t = Summarize(t_us);
        std::sort(its.begin(), its.end());
        std::printf("%-8s %2d %-5s %-8s | %9.2f %9.2f | %9.2f %9.2f | %9.2f %9.2f | %5.0f %5.0f | %10.2e%s\n",
                    std::string(ToString(form)).c_str(), horizon, swing ? "on" : "off",
                    std::string(qp::ToString(config.backend)).c_str(), f.median, f.p99, s.median,
                    s.p99, t.median, t.p99, its[its.size() / 2], its.back(), max_df,
                    failures ? (" failures " + std::to_string(failures)).c_str() : "");
      }
    }
    std::printf("N = %d: synthetic input (swing predictions by IK + D (4.10), outside the MPC "
                "cycle): median %.2f us, p99 %.2f us\n", horizon, fill.median, fill.p99);
  }
  return 0;
}
