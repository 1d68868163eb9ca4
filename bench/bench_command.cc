#include "bench/bench_command.h"

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_mpc.h"
#include "bench/bench_perception.h"
#include "bench/bench_plan.h"
#include "bench/bench_sim.h"
#include "core/json.h"

namespace alphred::app {
namespace {

const char* kHelp =
    "--json prints one JSON object with a `cases` list instead of the table.\n"
    "Times are wall-clock on this machine: run on an idle machine and compare medians.\n";

const char* kSim =
    "Physics plus the HAL at 1 kHz on the standing scenario, no controller: per-tick median /\n"
    "p99 (us) and simulated seconds per wall second.\n";
const char* kMpc =
    "10000 MPC inputs recorded from the 0.4 m/s trot (scenarios/mpc_trot.yaml), replayed to\n"
    "form x swing dynamics x horizon x backend: formulate / solve / total median, p90, p99, max\n"
    "(us), iterations, the constrained problems' share and times, first-step force error vs the\n"
    "exact active-set solution (every input) and IPOPT (every 20th, or every K-th with\n"
    "--ipopt-every: IPOPT takes most of the run); --save-qp saves input INDEX's N = 16 QP to FILE.\n";
const char* kPlan =
    "The plan problems recorded from closed-loop runs of zmp_cinder_block.yaml (ZMP QP) and\n"
    "nlp_obstacle.yaml (NLP, cold and warm), 100 synthetic stitched 8-step trot plans\n"
    "(D 3.4.3.2) and 20 pace plans: solve (wall) and CPU median / p99 (us), iterations\n"
    "(--samples: the number of synthetic plans); then the depth frames of\n"
    "scenarios/nlp_obstacle.yaml (or --scenario) replayed to the elevation-map update and the\n"
    "adjustment of 8 footholds.\n";
const char* kPerception =
    "Depth frames of the camera on a 0.4 m/s trot (scenarios/perception_trot.yaml), replayed to\n"
    "the elevation map and the vision footstep adjuster: camera ray casts, map update (1 frame)\n"
    "and adjustment of 8 footholds, median and p99 (us).\n";

// The options of every part (each part declares the ones it uses).
struct BenchOptions {
  bool json = false;
  std::string scenario;
  int samples = 0;   // 0: the part's default
  int ipopt_every = 0;   // bench mpc; 0: the part's default
  int repeat = 1;        // bench mpc: solver instances in lockstep, the fastest kept
  std::vector<std::string> save_qps;   // bench mpc: INDEX:FILE
  std::vector<std::string> callgrind_inputs;   // bench mpc: I or I-J, counted alone under callgrind
  bool yaw_lead = false;                       // bench mpc: the yaw-moment lead instead of the timings
};

// "I" or "I-J" (0 <= I <= J): input indices, both ends included.
bool ParseRange(const std::string& v, int* first, int* last) {
  const auto dash = v.find('-');
  const std::string a = v.substr(0, dash), b = dash == std::string::npos ? a : v.substr(dash + 1);
  auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 6 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(a) || !digits(b)) return false;
  *first = std::stoi(a);
  *last = std::stoi(b);
  return *first <= *last;
}

std::string Default(const std::string& given, const char* scenario) {
  return given.empty() ? std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + scenario : given;
}

// Runs one part: `run` appends the part's cases; with --json they are printed as
// {"part": name, "cases": [...]}, else the part prints its table.
int RunPart(const char* part, const BenchOptions& o, const std::function<int(Json* cases, bool quiet)>& run) {
  Json cases = Json::array();
  const int status = run(&cases, o.json);
  if (status == 0 && o.json) std::printf("%s\n", Json{{"part", part}, {"cases", std::move(cases)}}.dump(2).c_str());
  return status;
}

}  // namespace

constexpr long long kMaxMpcSamples = 100000;
constexpr long long kMaxPlanSamples = 10000;

CommandRunner SetUpBenchCommand(Arguments& bench) {
  auto o = std::make_shared<BenchOptions>();
  bench.Footer(std::string("`alphred bench PART --help` for what a part measures and its options.\n") + kHelp);
  auto part = [&](const char* name, const char* summary, const char* details, const char* scenario_help) {
    Arguments sub = bench.Subcommand(name, summary);
    sub.Flag("--json", o->json, "print the cases as JSON instead of the table");
    sub.Option("--scenario", o->scenario, scenario_help).TypeName("FILE");
    sub.Footer(std::string(details) + "\n" + kHelp);
    return sub;
  };
  Arguments sim = part("sim", "physics and the HAL, no controller", kSim, "the scenario (default scenarios/stand.yaml)");
  Arguments mpc = part("mpc", "MPC cycle times, ours vs IPOPT", kMpc,
                       "the recorded scenario, with controller: mpc (default scenarios/mpc_trot.yaml)");
  // Every recorded input is kept for the comparisons, and the recording run lasts samples / rate:
  // a cap keeps a typo (2000000000) from growing to gigabytes.
  mpc.Option("--samples", o->samples, "the number of recorded inputs (default 10000, at most 100000)")
      .TypeName("N")
      .Check(ValueCheck::PositiveIntegerAtMost(kMaxMpcSamples));
  mpc.Option("--ipopt-every", o->ipopt_every, "IPOPT on every K-th input (default 20)").TypeName("K").Check(ValueCheck::PositiveInteger());
  mpc.Option("--repeat", o->repeat,
             "R identical solver instances replay the inputs in lockstep; the table is the first instance's times, "
             "the fastest of the R per input is printed apart (default 1)")
      .TypeName("R")
      .Check(ValueCheck::PositiveIntegerAtMost(16));
  mpc.Option("--callgrind-inputs", o->callgrind_inputs,
             "under valgrind --tool=callgrind --instr-atstart=no: count these inputs' solves alone, one dump each")
      .TypeName("I[-J],...")
      .Delimiter(',')
      .Check(ValueCheck::Custom([](const std::string& v) {
        int first = 0, last = 0;
        return ParseRange(v, &first, &last) ? std::string() : "expected INDEX or FIRST-LAST, got '" + v + "'";
      }));
  mpc.Flag("--yaw-lead", o->yaw_lead,
           "instead of the timings: how far the stance forces' yaw moment leads the predicted swing yaw moment "
           "(the scenario as it is, its horizon and rate; issue 17)");
  mpc.Option("--save-qp", o->save_qps, "save input INDEX's N = 16 direct QP (swing dynamics) to FILE")
      .TypeName("INDEX:FILE")
      .Check(ValueCheck::Custom([](const std::string& v) {
        const auto colon = v.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == v.size() ||
            v.find_first_not_of("0123456789") < colon)
          return std::string("expected INDEX:FILE, got '") + v + "'";
        return std::string();
      }));
  Arguments plan = part("plan", "ZMP QP, footstep NLP, map update, footstep adjustment", kPlan,
                        "the scenario of the vision cases, with a camera (default scenarios/nlp_obstacle.yaml)");
  plan.Option("--samples", o->samples, "the number of synthetic plans (default 100, at most 10000)")
      .TypeName("N")
      .Check(ValueCheck::PositiveIntegerAtMost(kMaxPlanSamples));
  Arguments perception = part("perception", "depth camera, elevation map, footstep adjuster", kPerception,
                              "the scenario, with a camera (default scenarios/perception_trot.yaml)");
  return [o, sim, mpc, plan, perception]() -> int {
    if (sim.parsed()) {
      return RunPart("sim", *o, [&](Json* cases, bool quiet) {
        BenchSimOptions b;
        b.scenario = Default(o->scenario, "stand.yaml");
        return BenchSim(b, cases, quiet);
      });
    }
    if (mpc.parsed()) {
      return RunPart("mpc", *o, [&](Json* cases, bool quiet) {
        BenchMpcOptions b;
        b.scenario = Default(o->scenario, "mpc_trot.yaml");
        if (o->samples > 0) b.samples = o->samples;
        if (o->ipopt_every > 0) b.ipopt_every = o->ipopt_every;
        b.repeat = o->repeat;
        for (const std::string& v : o->callgrind_inputs) {
          int first = 0, last = 0;
          ParseRange(v, &first, &last);
          b.callgrind_inputs.emplace_back(first, last);
        }
        for (const std::string& v : o->save_qps) {
          const auto colon = v.find(':');
          b.save_qps.emplace_back(std::stoi(v.substr(0, colon)), v.substr(colon + 1));
        }
        b.quiet = quiet;
        b.yaw_lead = o->yaw_lead;
        return BenchMpc(b, cases);
      });
    }
    if (plan.parsed()) {
      return RunPart("plan", *o, [&](Json* cases, bool quiet) {
        BenchPlanOptions b;
        if (o->samples > 0) b.plans = o->samples;
        b.perception_scenario = Default(o->scenario, "nlp_obstacle.yaml");
        b.quiet = quiet;
        return BenchPlan(b, cases);
      });
    }
    if (perception.parsed()) {
      return RunPart("perception", *o, [&](Json* cases, bool quiet) {
        BenchPerceptionOptions b;
        b.scenario = Default(o->scenario, "perception_trot.yaml");
        b.quiet = quiet;
        return BenchPerception(b, cases);
      });
    }
    std::fputs("alphred bench: no part given: sim, mpc, plan or perception (alphred bench --help)\n", stderr);
    return 2;
  };
}

}  // namespace alphred::app
