#include "bench/bench_mpc.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "core/config_error.h"
#include "core/order_stats.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "mpc/mpc_solver.h"
#include "bench/exact_reference.h"
#include "qp/stagewise_qp.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

#include <sys/resource.h>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define ALPHRED_BENCH_CALLGRIND 1
#endif

namespace alphred::app {
namespace {

constexpr int kRecordHorizon = 16;

struct Stat {
  double median = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0;
};
Stat Stats(const std::vector<double>& v) {
  const OrderStats o = OrderStatsOf(v);
  return {o.median, Percentile(v, 0.9), o.p99, o.max};
}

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

// First-stage forces by limb from the first stage's inputs (stance feet in limb order).
LimbArray3 FirstStageForces(const mpc::MpcInput& input, const Eigen::VectorXd& z) {
  LimbArray3 f{};
  int col = 0;
  for (int l = 0; l < kNumLimbs; ++l) {
    f[l].setZero();
    if (!input.contact[0][l]) continue;
    f[l] = z.segment<3>(col);
    col += 3;
  }
  return f;
}

double MaxForceDiff(const LimbArray3& a, const LimbArray3& b) {
  double d = 0.0;
  for (int l = 0; l < kNumLimbs; ++l) d = std::max(d, (a[l] - b[l]).cwiseAbs().maxCoeff());
  return d;
}

// The exact reference (bench/exact_reference.h) of one horizon / swing setting, every input.
struct ReferenceSet {
  std::vector<LimbArray3> forces;
  std::vector<char> constrained;   // the reference has an active row
  int unverified = 0;
};

ReferenceSet ComputeReferences(const mpc::MpcConfig& config, const std::vector<mpc::MpcInput>& inputs,
                               const BenchMpcOptions& o) {
  ReferenceSet ref;
  auto qp = std::make_unique<qp::StagewiseQp>();
  qp::ExactReference exact;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    mpc::FormulateDirect(config, inputs[i], qp.get());
    const qp::ExactReferenceResult r = exact.Solve(*qp);
    if (!r.verified) ++ref.unverified;
    ref.forces.push_back(FirstStageForces(inputs[i], r.z));
    ref.constrained.push_back(r.active_rows > 0 ? 1 : 0);
    for (const auto& [index, path] : o.save_qps) {
      if (static_cast<std::size_t>(index) == i && config.horizon == kRecordHorizon && config.swing_dynamics) {
        qp::SaveStagewiseQp(*qp, path);
      }
    }
  }
  return ref;
}

struct Samples {
  std::vector<double> formulate, solve, total, iters;
  std::vector<double> c_solve, c_total;   // constrained problems only
  std::vector<double> c_eqps;             // active_set: working-set solves, constrained only
  int c_fallbacks = 0;                     // active_set: interior-point fallbacks
  double max_df = 0.0;                     // against the exact reference, every input
  std::size_t worst = 0;                   // input of max_df
  double max_df_ipopt = 0.0;               // against IPOPT, every ipopt_every-th input
  double max_error_bound = 0.0;            // the backend's own bound (active_set only)
  int failures = 0;
  int repeat = 1;                          // solver instances in lockstep
  std::vector<double> fastest_total;       // per input, the fastest of the `repeat` instances
  // Per input, of the first instance's solve (what one controller cycle sees): its minor page
  // faults, and the working-set solves it took (active_set).
  std::vector<long> faults;
  std::vector<int> eqps;
  // Per input, the first instance's QP work (qp::QpWork, load-independent): estimated kflop
  // and Riccati stage factorizations; c_kflop for the constrained inputs only.
  std::vector<double> kflop, factorized, c_kflop;
};

// Minor page faults of this thread so far (load-independent: first touches of memory).
long MinorFaults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

// The 1 % slowest inputs by the first instance's total time: where in the run they are and
// what they solved, to tell first-use cost (start of the run, page faults) from real work
// (constrained, several working-set solves) and from noise (spread, unconstrained).
struct Tail {
  double threshold_us = 0.0;
  std::vector<std::size_t> inputs;   // slowest first
  int constrained = 0, in_first_percent = 0, faulting = 0;
  long faults = 0, faults_all = 0;
  double eqps_mean = 0.0, eqps_mean_all = 0.0;
  // Work against time. An input is slow by work when, at the run's median time per kflop of
  // the solve (median solve / median kflop) plus the median formulation, its kflop alone
  // would put it at or above threshold_us; `top_work` are those also among the 1 % of inputs
  // with the most kflop. The rest of the slowest took time that their work does not explain.
  std::vector<std::size_t> slow_by_work;
  int top_work = 0;
  // Which part made them slow: formulation above its own p99, solve above its own p99.
  int form_above_p99 = 0, solve_above_p99 = 0, both_above_p99 = 0;
};

Tail TailOf(const Samples& c, const ReferenceSet& ref) {
  Tail t;
  const std::size_t n = c.total.size();
  if (n == 0) return t;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const std::size_t k = std::max<std::size_t>(1, n / 100);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                    [&](std::size_t a, std::size_t b) { return c.total[a] > c.total[b]; });
  t.inputs.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k));
  t.threshold_us = c.total[t.inputs.back()];
  for (std::size_t i : t.inputs) {
    t.constrained += ref.constrained[i];
    t.in_first_percent += i < k ? 1 : 0;
    t.faulting += c.faults[i] > 0 ? 1 : 0;
    t.faults += c.faults[i];
    t.eqps_mean += c.eqps[i];
  }
  t.eqps_mean /= static_cast<double>(k);
  for (std::size_t i = 0; i < n; ++i) {
    t.faults_all += c.faults[i];
    t.eqps_mean_all += c.eqps[i];
  }
  t.eqps_mean_all /= static_cast<double>(n);
  if (c.kflop.size() == n) {
    const double med_kflop = OrderStatsOf(c.kflop).median, med_solve = OrderStatsOf(c.solve).median;
    const double med_form = OrderStatsOf(c.formulate).median;
    std::vector<double> by_work = c.kflop;
    std::nth_element(by_work.begin(), by_work.end() - static_cast<std::ptrdiff_t>(k), by_work.end());
    const double top_work_threshold = by_work[n - k];
    const double form_p99 = OrderStatsOf(c.formulate).p99, solve_p99 = OrderStatsOf(c.solve).p99;
    for (std::size_t i : t.inputs) {
      if (med_kflop > 0.0 && med_form + med_solve * c.kflop[i] / med_kflop >= t.threshold_us) t.slow_by_work.push_back(i);
      t.top_work += c.kflop[i] >= top_work_threshold ? 1 : 0;
      const bool f = c.formulate[i] > form_p99, sv = c.solve[i] > solve_p99;
      t.form_above_p99 += f ? 1 : 0;
      t.solve_above_p99 += sv ? 1 : 0;
      t.both_above_p99 += f && sv ? 1 : 0;
    }
  }
  return t;
}

void PrintTail(const Tail& t, const Samples& c) {
  std::printf("  %31s   slowest 1 %% (%zu, total >= %.1f us): %d constrained, %d in the first 1 %% of inputs, "
              "%d with page faults (%ld of the run's %ld), working-set solves %.2f (all inputs %.2f); inputs",
              "", t.inputs.size(), t.threshold_us, t.constrained, t.in_first_percent, t.faulting, t.faults,
              t.faults_all, t.eqps_mean, t.eqps_mean_all);
  for (std::size_t j = 0; j < std::min<std::size_t>(12, t.inputs.size()); ++j) std::printf(" #%zu", t.inputs[j]);
  std::printf(" ...\n");
  if (!c.kflop.empty()) {
    const Stat w = Stats(c.kflop), fs = Stats(c.factorized), cw = Stats(c.c_kflop);
    std::printf("  %31s   work per input (load-independent): kflop med/p90/p99/max %.1f %.1f %.1f %.1f (p99/med %.2f; "
                "constrained med/p99 %.1f %.1f), Riccati stage factorizations med/p99/max %.0f/%.0f/%.0f\n",
                "", w.median, w.p90, w.p99, w.max, w.median > 0.0 ? w.p99 / w.median : 0.0, cw.median, cw.p99,
                fs.median, fs.p99, fs.max);
    std::printf("  %31s   slowest 1 %% against work: %zu slow by work (their kflop at the median time per kflop reach "
                "%.1f us), %d among the 1 %% most work; formulation above its p99 in %d, solve above its p99 in %d "
                "(both %d); slow by work:", "", t.slow_by_work.size(), t.threshold_us, t.top_work, t.form_above_p99,
                t.solve_above_p99, t.both_above_p99);
    for (std::size_t j = 0; j < std::min<std::size_t>(12, t.slow_by_work.size()); ++j) std::printf(" #%zu", t.slow_by_work[j]);
    std::fputs(t.slow_by_work.size() > 12 ? " ...\n" : "\n", stdout);
  }
  if (c.repeat > 1) {
    const Stat f = Stats(c.fastest_total);
    std::printf("  %31s   fastest of %d identical solves per input (not a controller's cycle): total med/p90/p99/max "
                "%.1f %.1f %.1f %.1f\n", "", c.repeat, f.median, f.p90, f.p99, f.max);
  }
}

void PrintRow(const char* form, int horizon, bool swing, const char* backend, const Samples& c,
              std::size_t inputs) {
  const Stat sf = Stats(c.formulate), ss = Stats(c.solve), st = Stats(c.total), si = Stats(c.iters);
  const Stat cs = Stats(c.c_solve), ct = Stats(c.c_total);
  std::printf("  %-8s %3d %5s %10s | %5.1f %6.1f | %6.1f %6.1f %6.1f %7.1f | %6.1f %6.1f %6.1f %7.1f | %4.1f%% %6.1f %6.1f %6.1f | %4.1f | %9.2e #%-5zu %9.2e%s\n",
              form, horizon, swing ? "on" : "off", backend, sf.median, sf.p99, ss.median, ss.p90, ss.p99,
              ss.max, st.median, st.p90, st.p99, st.max,
              100.0 * static_cast<double>(c.c_solve.size()) / static_cast<double>(std::max<std::size_t>(1, inputs)),
              cs.median, cs.p99, ct.p99, si.median, c.max_df, c.worst, c.max_df_ipopt,
              c.failures ? " (failures!)" : "");
}

void WriteJson(Json* cases, const char* form, int horizon, bool swing, const char* backend, const Samples& c,
               std::size_t inputs, const ReferenceSet& ref, bool ours, const Tail* tail = nullptr) {
  const Stat sf = Stats(c.formulate), ss = Stats(c.solve), st = Stats(c.total), si = Stats(c.iters);
  auto stat = [](const Stat& s) { return Json{{"median", s.median}, {"p90", s.p90}, {"p99", s.p99}, {"max", s.max}}; };
  Json j = {{"form", form}, {"horizon", horizon}, {"swing_dynamics", swing}, {"backend", backend},
            {"samples", c.total.size()}, {"formulate_us", stat(sf)}, {"solve_us", stat(ss)},
            {"total_us", stat(st)}, {"iterations", stat(si)}, {"repeat", ours ? c.repeat : 1}};
  // Against the exact active-set reference on every sample (IPOPT: on its own samples).
  j["max_force_diff_n"] = c.max_df;
  j["reference"] = "exact_active_set";
  j["reference_unverified"] = ref.unverified;
  j["max_force_diff_ipopt_n"] = c.max_df_ipopt;
  if (ours) {
    j["failures"] = c.failures;
    j["worst_input"] = c.worst;
    j["max_error_bound_n"] = c.max_error_bound;
    if (std::string(backend) == "active_set") {
      j["constrained_working_set_solves"] = stat(Stats(c.c_eqps));
      j["ipm_fallbacks"] = c.c_fallbacks;
    }
    if (!c.kflop.empty()) {
      j["work"] = {{"kflop", stat(Stats(c.kflop))}, {"constrained_kflop", stat(Stats(c.c_kflop))},
                   {"factorized_stages", stat(Stats(c.factorized))}};
    }
    if (c.repeat > 1) j["total_us_fastest_of_repeat"] = stat(Stats(c.fastest_total));
    if (tail) {
      j["slowest_percent"] = {{"threshold_us", tail->threshold_us},     {"inputs", tail->inputs},
                              {"slow_by_work", tail->slow_by_work},     {"among_most_work", tail->top_work},
                              {"formulate_above_p99", tail->form_above_p99}, {"solve_above_p99", tail->solve_above_p99},
                              {"both_above_p99", tail->both_above_p99},
                              {"constrained", tail->constrained},       {"in_first_percent", tail->in_first_percent},
                              {"with_page_faults", tail->faulting},     {"page_faults", tail->faults},
                              {"page_faults_all_inputs", tail->faults_all}, {"working_set_solves_mean", tail->eqps_mean}};
    }
    j["constrained"] = {
        {"share", static_cast<double>(c.c_solve.size()) / static_cast<double>(std::max<std::size_t>(1, inputs))},
        {"solve_us", stat(Stats(c.c_solve))},
        {"total_us", stat(Stats(c.c_total))}};
  }
  cases->push_back(std::move(j));
}

}  // namespace

// BenchMpcOptions::yaw_lead.
int YawLead(const BenchMpcOptions& o, Json* json) {
  constexpr double kAfterS = 3.0;
  const Scenario s = LoadScenario(o.scenario);
  if (s.controller != ControllerKind::kMpc) throw ConfigError(o.scenario, "controller", "bench mpc needs controller: mpc");
  Simulation sim(s);
  const auto* loco = dynamic_cast<const LocomotionController*>(&sim.controller());
  const auto* stance = loco ? dynamic_cast<const MpcStance*>(&loco->stance()) : nullptr;
  if (!stance) return 2;
  std::vector<double> m_stance, m_swing;   // N m, about the CoM of x0, z
  std::size_t seen = 0;
  while (!sim.Done()) {
    sim.Tick();
    if (stance->solve_timings()->count == seen) continue;
    seen = stance->solve_timings()->count;
    if (sim.time_s() < kAfterS) continue;
    const mpc::MpcInput& in = stance->last_input();
    const mpc::MpcResult& r = stance->last_result();
    const Vec3 p_WC = in.x0.segment<3>(mpc::kPos);
    double st = 0.0, sw = 0.0;
    for (int i = 0; i < kNumLimbs; ++i) {
      const mpc::SwingLegPrediction& p = in.swing[0][i];
      if (in.contact[0][i]) st += (in.p_WF[0][i] - p_WC).cross(r.f_W[i]).z();
      else if (p.valid) sw += ((p.p_WF - p_WC).cross(p.f_W) + p.m_W).z();
    }
    m_stance.push_back(st);
    m_swing.push_back(-sw);
  }
  const int n = static_cast<int>(m_stance.size());
  const double period_s = 1.0 / s.mpc.rate_hz;
  const int max_lag = static_cast<int>(std::ceil(0.04 / period_s));
  if (n < 4 * max_lag + 10) {
    std::fprintf(stderr, "alphred bench mpc: %s: too few MPC solves after %.0f s for --yaw-lead\n", o.scenario.c_str(),
                 kAfterS);
    return 2;
  }
  // corr(M_st(t), -M_sw(t + L)) over the same rows for every lag L.
  auto corr = [&](int lag, double* gain) {
    double a = 0, b = 0, ab = 0, aa = 0, bb = 0;
    int m = 0;
    for (int i = max_lag; i < n - max_lag; ++i, ++m) {
      const double x = m_stance[i], y = m_swing[i + lag];
      a += x, b += y, ab += x * y, aa += x * x, bb += y * y;
    }
    const double cab = ab - a * b / m, caa = aa - a * a / m, cbb = bb - b * b / m;
    *gain = cab / cbb;
    return cab / std::sqrt(caa * cbb);
  };
  int best = -max_lag + 1;
  double best_c = -2.0, gain = 0.0;
  for (int lag = -max_lag + 1; lag < max_lag; ++lag) {
    double g = 0.0;
    const double c = corr(lag, &g);
    if (c > best_c) best_c = c, best = lag, gain = g;
  }
  double g = 0.0;
  const double c0 = corr(best - 1, &g), c2 = corr(best + 1, &g);
  const double den = c0 - 2.0 * best_c + c2;
  const double lead_s = (best + (den != 0.0 ? 0.5 * (c0 - c2) / den : 0.0)) * period_s;
  if (!o.quiet) {
    std::printf("bench mpc --yaw-lead: %s, %d MPC solves after %.0f s at %.0f Hz\n", o.scenario.c_str(), n, kAfterS,
                s.mpc.rate_hz);
    std::printf("  first-stage stance yaw moment leads the negated stage-0 swing yaw moment by %.1f ms "
                "(correlation %.3f), gain %.2f\n", 1e3 * lead_s, best_c, gain);
  }
  json->push_back(Json{{"scenario", o.scenario}, {"rate_hz", s.mpc.rate_hz}, {"solves", n}, {"lead_ms", 1e3 * lead_s},
                       {"correlation", best_c}, {"gain", gain}});
  return 0;
}

int BenchMpc(const BenchMpcOptions& o, Json* json) {
  if (o.yaw_lead) {
    try {
      return YawLead(o, json);
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "alphred bench mpc: %s\n", e.what());
      return 2;
    }
  }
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
    if (o.repeat > 1) {
      std::printf("  our backends: %d instances in lockstep; the table is the first instance's (one solve per input), "
                  "the fastest of the %d is printed below each row\n", o.repeat, o.repeat);
    }
    std::printf("  reference: the exact active-set solution (bench/exact_reference.h) on every input; IPOPT on every %d-th (%zu)\n",
                o.ipopt_every, (inputs.size() + o.ipopt_every - 1) / o.ipopt_every);
    std::printf("  %-8s %3s %5s %10s | %12s | %27s | %27s | %26s | %4s | %16s %9s\n", "form", "N", "swing", "backend",
                "form med/p99", "solve med/p90/p99/max", "total med/p90/p99/max", "constrained %/solve med/p99/total p99",
                "its", "max|df| N (input)", "vs IPOPT");
  }
  for (bool swing : {true, false}) {
    for (int horizon : {10, 16}) {
      mpc::MpcConfig base = mpc::MakeMpcConfig(params);
      base.swing_dynamics = swing;
      base.horizon = horizon;
      base.deadline_us = 1e9;   // measure, don't fall back
      const ReferenceSet ref = ComputeReferences(base, inputs, o);

      // IPOPT on the direct form of the same problem, every ipopt_every-th input.
      mpc::MpcConfig ref_config = base;
      ref_config.form = mpc::MpcForm::kDirect;
      ref_config.backend = qp::QpBackendKind::kIpopt;
      mpc::Mpc ipopt(ref_config);
      std::vector<LimbArray3> ipopt_forces;
      Samples ip;
      for (std::size_t i = 0; i < inputs.size(); i += o.ipopt_every) {
        const mpc::MpcResult r = ipopt.Solve(inputs[i]);
        ipopt_forces.push_back(r.f_W);
        ip.formulate.push_back(r.formulate_us);
        ip.solve.push_back(r.solve_us);
        ip.total.push_back(r.formulate_us + r.solve_us);
        ip.iters.push_back(r.iterations);
        const double df = MaxForceDiff(r.f_W, ref.forces[i]);
        if (df > ip.max_df) ip.max_df = df, ip.worst = i;
      }

      struct Case {
        mpc::MpcForm form;
        qp::QpBackendKind backend;
      };
      const Case cases[] = {{mpc::MpcForm::kDirect, qp::QpBackendKind::kActiveSet},
                            {mpc::MpcForm::kDirect, qp::QpBackendKind::kRiccati},
                            {mpc::MpcForm::kIndirect, qp::QpBackendKind::kDense}};
      for (const Case& cs : cases) {
        mpc::MpcConfig config = base;
        config.form = cs.form;
        config.backend = cs.backend;
        std::vector<std::unique_ptr<mpc::Mpc>> ours;
        for (int r = 0; r < o.repeat; ++r) ours.push_back(std::make_unique<mpc::Mpc>(config));
        Samples c;
        c.repeat = o.repeat;
        c.formulate.reserve(inputs.size());
        auto result = std::make_unique<mpc::MpcResult>();
        const std::string form = std::string(mpc::ToString(cs.form));
        const std::string backend = std::string(qp::ToString(cs.backend));
        // Counted inputs (direct form, swing dynamics: the headline rows): instrumentation runs
        // for the whole case (toggling
        // it flushes valgrind's translations), costs are zeroed before and dumped after each.
        std::vector<char> dump(inputs.size(), 0);
        bool dumping = false;
        if (cs.form == mpc::MpcForm::kDirect && swing) {
          for (const auto& [first, last] : o.callgrind_inputs) {
            for (int i = first; i <= last && static_cast<std::size_t>(i) < inputs.size(); ++i) dump[i] = 1, dumping = true;
          }
        }
#ifdef ALPHRED_BENCH_CALLGRIND
        if (dumping) CALLGRIND_START_INSTRUMENTATION;
#endif
        for (std::size_t i = 0; i < inputs.size(); ++i) {
          // The first instance's times are the single solve a controller cycle makes; the
          // others see this input's data and branches just run (the fastest is shown apart).
          const long faults0 = MinorFaults();
#ifdef ALPHRED_BENCH_CALLGRIND
          if (dump[i]) CALLGRIND_ZERO_STATS;
#endif
          ours[0]->Solve(inputs[i], result.get());
#ifdef ALPHRED_BENCH_CALLGRIND
          if (dump[i]) {
            const std::string name = "input " + std::to_string(i) + " " + form + " N" + std::to_string(horizon) +
                                     " swing_" + (swing ? "on " : "off ") + backend;
            CALLGRIND_DUMP_STATS_AT(name.c_str());
          }
#endif
          c.faults.push_back(MinorFaults() - faults0);
          if (cs.form == mpc::MpcForm::kDirect) {   // the stagewise backends count their work
            c.kflop.push_back(1e-3 * result->work.flops);
            c.factorized.push_back(result->work.factorized_stages);
            if (ref.constrained[i]) c.c_kflop.push_back(1e-3 * result->work.flops);
          }
          const double f_us = result->formulate_us, s_us = result->solve_us;
          const double t_us = f_us + s_us;
          double fastest = t_us;
          for (std::size_t r = 1; r < ours.size(); ++r) {   // identical results: the last is checked below
            ours[r]->Solve(inputs[i], result.get());
            fastest = std::min(fastest, result->formulate_us + result->solve_us);
          }
          if (result->status != mpc::MpcStatus::kOk) ++c.failures;
          c.formulate.push_back(f_us);
          c.solve.push_back(s_us);
          c.total.push_back(t_us);
          c.fastest_total.push_back(fastest);
          c.eqps.push_back(result->active_set_iterations);
          c.iters.push_back(result->iterations);
          if (ref.constrained[i]) {
            c.c_solve.push_back(s_us);
            c.c_total.push_back(t_us);
            c.c_eqps.push_back(result->active_set_iterations);
          }
          if (result->ipm_fallback) ++c.c_fallbacks;
          const double df = MaxForceDiff(result->f_W, ref.forces[i]);
          if (df > c.max_df) c.max_df = df, c.worst = i;
          if (i % o.ipopt_every == 0) {
            c.max_df_ipopt = std::max(c.max_df_ipopt, MaxForceDiff(result->f_W, ipopt_forces[i / o.ipopt_every]));
          }
          if (std::isfinite(result->error_bound_n)) c.max_error_bound = std::max(c.max_error_bound, result->error_bound_n);
        }
#ifdef ALPHRED_BENCH_CALLGRIND
        if (dumping) CALLGRIND_STOP_INSTRUMENTATION;
#else
        if (dumping) std::fprintf(stderr, "bench mpc: --callgrind-inputs ignored: built without valgrind/callgrind.h\n");
#endif
        const Tail tail = TailOf(c, ref);
        if (!o.quiet) PrintRow(form.c_str(), horizon, swing, backend.c_str(), c, inputs.size());
        if (!o.quiet && cs.backend == qp::QpBackendKind::kActiveSet) {
          const Stat e = Stats(c.c_eqps);
          std::printf("  %31s   constrained: working-set solves med/p90/p99/max %.0f/%.0f/%.0f/%.0f, interior-point fallbacks %d\n",
                      "", e.median, e.p90, e.p99, e.max, c.c_fallbacks);
        }
        if (!o.quiet) PrintTail(tail, c);
        WriteJson(json, form.c_str(), horizon, swing, backend.c_str(), c, inputs.size(), ref, true, &tail);
      }
      if (!o.quiet) PrintRow("direct", horizon, swing, "ipopt", ip, ip.total.size());
      WriteJson(json, "direct", horizon, swing, "ipopt", ip, ip.total.size(), ref, false);
      if (!o.quiet && ref.unverified > 0) {
        std::printf("  (N = %d, swing %s: %d reference solutions not verified)\n", horizon, swing ? "on" : "off",
                    ref.unverified);
      }
    }
  }
  return 0;
}

}  // namespace alphred::app
