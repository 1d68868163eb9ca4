// qp_bench: times each QP backend on random MPC-sized stagewise problems (random_qp.h) and
// prints median / p99 solve time in microseconds, iterations and the share of problems the
// unconstrained check solved.
// Usage: qp_bench [--problems K] [--repeats R] [--no-ipopt] [--backend riccati|dense|ipopt|active_set]
//                 [--disturbance D]   (initial velocity error scale; larger: more active rows)
//                 [--mass-kg M --inertia-kgm2 IXX,IYY,IZZ]   (the rigid body; default robots/alphred2's.
//                 82c521b's qp_bench used D Table 4.1's mass and inertia, as docs/performance.md
//                 writes them out: pass those to solve the same problems as that build)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli.h"
#include "model/robot_model.h"
#include "qp/qp_solver.h"
#include "testing/random_qp.h"

namespace {

using alphred::qp::QpBackendKind;

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace alphred::qp;
  int problems = 200, repeats = 5;
  bool ipopt = true;
  std::string only;
  double disturbance = RandomQpOptions{}.disturbance;
  using alphred::app::ValueCheck;
  alphred::app::Program program("solve times of each QP backend on random MPC-sized stagewise problems", "qp_bench");
  alphred::app::Arguments args = program.arguments();
  args.Option("--problems", problems, "random problems").Check(ValueCheck::Range(1, 1000000)).ShowDefault();
  args.Option("--repeats", repeats, "solves of each problem").Check(ValueCheck::Range(1, 1000)).ShowDefault();
  bool no_ipopt = false;
  args.Flag("--no-ipopt", no_ipopt, "skip the IPOPT backend");
  args.Option("--backend", only, "run one backend only")
      .Check(ValueCheck::OneOf({"riccati", "dense", "ipopt", "active_set"}));
  double mass_kg = 0.0;
  std::vector<double> inertia;
  args.Option("--mass-kg", mass_kg, "the rigid body's mass (default: robots/alphred2's)").Check(ValueCheck::PositiveNumber());
  args.Option("--inertia-kgm2", inertia, "the rigid body's principal inertia (default: robots/alphred2's)")
      .Expected(3)
      .Delimiter(',')
      .Check(ValueCheck::PositiveNumber());
  args.Option("--disturbance", disturbance, "initial velocity error scale (larger: more active rows)").ShowDefault();
  if (const auto status = alphred::app::ParseStandalone(program, argc, argv)) return *status;
  ipopt = !no_ipopt;
  // The rigid body of the default robot (robots/alphred2).
  const alphred::RobotModel robot = alphred::LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  std::printf("%-8s %3s %5s %-8s %10s %10s %10s %8s %8s %10s\n", "backend", "N", "feet", "warm",
              "min_us", "median_us", "p99_us", "iters", "uncon%", "max_dobj");
  for (int horizon : {10, 16}) {
    for (int feet : {2}) {
      RandomQpOptions ro;
      ro.mass_kg = mass_kg > 0.0 ? mass_kg : robot.total_mass_kg;
      ro.inertia_kgm2 = inertia.size() == 3 ? Eigen::Vector3d(inertia[0], inertia[1], inertia[2])
                                            : Eigen::Vector3d(robot.nominal_inertia_kgm2);
      ro.horizon = horizon;
      ro.stance_feet = feet;
      ro.disturbance = disturbance;
      std::vector<std::unique_ptr<StagewiseQp>> qps;
      for (int p = 0; p < problems; ++p) {
        qps.push_back(std::make_unique<StagewiseQp>());
        MakeRandomMpcQp(1000 + p, ro, *qps.back());
      }
      // Reference objectives for the accuracy column.
      std::vector<double> ref(problems, 0.0);
      {
        auto solver = MakeStagewiseQpSolver(QpBackendKind::kRiccati);
        auto sol = std::make_unique<StagewiseSolution>();
        for (int p = 0; p < problems; ++p) ref[p] = solver->Solve(*qps[p], *sol).objective;
      }
      struct Case { QpBackendKind kind; bool warm; };
      std::vector<Case> cases = {{QpBackendKind::kRiccati, false}, {QpBackendKind::kRiccati, true},
                                 {QpBackendKind::kDense, false}, {QpBackendKind::kActiveSet, false}};
      if (ipopt) cases.push_back({QpBackendKind::kIpopt, false});
      for (const Case& c : cases) {
        if (!only.empty() && only != ToString(c.kind)) continue;
        QpSolverOptions opt;
        opt.warm_start = c.warm;
        auto solver = MakeStagewiseQpSolver(c.kind, opt);
        auto sol = std::make_unique<StagewiseSolution>();
        std::vector<double> times;
        double iters = 0, uncon = 0, max_dobj = 0;
        const int reps = c.kind == QpBackendKind::kIpopt ? 1 : repeats;
        for (int r = 0; r < reps; ++r) {
          for (int p = 0; p < problems; ++p) {
            const auto t0 = std::chrono::steady_clock::now();
            const QpResult res = solver->Solve(*qps[p], *sol);
            const auto t1 = std::chrono::steady_clock::now();
            times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
            if (r == 0) {
              iters += res.iterations;
              uncon += res.iterations == 0 ? 1 : 0;
              max_dobj = std::max(max_dobj, std::abs(res.objective - ref[p]) /
                                                std::max(1.0, std::abs(ref[p])));
            }
          }
        }
        std::printf("%-8s %3d %5d %-8s %10.2f %10.2f %10.2f %8.2f %8.1f %10.2e\n",
                    std::string(ToString(c.kind)).c_str(), horizon, feet, c.warm ? "yes" : "no",
                    Percentile(times, 0.0), Percentile(times, 0.5), Percentile(times, 0.99), iters / problems,
                    100.0 * uncon / problems, max_dobj);
      }
    }
  }
  return 0;
}
