#include "app/bench_command.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/bench_mpc.h"
#include "app/bench_plan.h"
#include "app/bench_perception.h"
#include "app/bench_sim.h"
#include "core/json_writer.h"

namespace alphred::app {
namespace {

const char* kHelp =
    "usage: alphred bench PART [--json] [--scenario FILE] [--samples N] [--ipopt-every K]\n"
    "                          [--save-qp INDEX:FILE]...\n"
    "\n"
    "parts:\n"
    "  sim    physics plus the HAL at 1 kHz on the standing scenario, no controller:\n"
    "         per-tick median / p99 (us) and simulated seconds per wall second\n"
    "  mpc    10000 MPC inputs recorded from the 0.4 m/s trot (scenarios/mpc_trot.yaml),\n"
    "         replayed to form x swing dynamics x horizon x backend: formulate / solve /\n"
    "         total median, p90, p99, max (us), iterations, the constrained problems' share\n"
    "         and times, first-step force error vs the exact active-set solution (every\n"
    "         input) and IPOPT (every 20th, or every K-th with --ipopt-every: IPOPT takes\n"
    "         most of the run); --save-qp saves input INDEX's N = 16 QP to FILE\n"
    "  plan   the plan problems recorded from closed-loop runs of zmp_cinder_block.yaml (ZMP QP)\n"
    "         and nlp_obstacle.yaml (NLP, cold and warm), 100 synthetic stitched 8-step trot\n"
    "         plans (D 3.4.3.2) and 20 pace plans: solve (wall) and CPU median / p99 (us),\n"
    "         iterations (--samples: the number of synthetic plans); then the depth frames of\n"
    "         scenarios/nlp_obstacle.yaml (or --scenario) replayed to the elevation-map update\n"
    "         and the adjustment of 8 footholds\n"
    "  perception  depth frames of the camera on a 0.4 m/s trot (scenarios/perception_trot.yaml),\n"
    "         replayed to the elevation map and the vision footstep adjuster: camera ray\n"
    "         casts, map update (1 frame) and adjustment of 8 footholds, median and p99 (us)\n"
    "\n"
    "--json prints one JSON object with a `cases` list instead of the table.\n"
    "Times are wall-clock on this machine: run on an idle machine and compare medians.\n";

}  // namespace

int BenchCommand(int argc, char** argv) {
  std::string part, scenario;
  bool as_json = false;
  int samples = 0;
  std::vector<std::pair<int, std::string>> save_qps;
  int ipopt_every = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--json") {
      as_json = true;
    } else if (a == "--samples") {
      if (++i >= argc || std::atoi(argv[i]) <= 0) {
        std::fputs("alphred bench: --samples needs a positive number\n", stderr);
        return 2;
      }
      samples = std::atoi(argv[i]);
    } else if (a == "--ipopt-every") {
      if (++i >= argc || std::atoi(argv[i]) <= 0) {
        std::fputs("alphred bench: --ipopt-every needs a positive number\n", stderr);
        return 2;
      }
      ipopt_every = std::atoi(argv[i]);
    } else if (a == "--save-qp") {
      const std::string v = ++i < argc ? argv[i] : "";
      const auto colon = v.find(':');
      if (colon == std::string::npos || colon == 0 || colon + 1 == v.size() ||
          v.find_first_not_of("0123456789") != colon) {
        std::fputs("alphred bench: --save-qp needs INDEX:FILE (e.g. 261:qp_261.txt)\n", stderr);
        return 2;
      }
      save_qps.emplace_back(std::atoi(v.substr(0, colon).c_str()), v.substr(colon + 1));
    } else if (a == "--scenario") {
      if (++i >= argc) {
        std::fputs("alphred bench: --scenario needs a file\n", stderr);
        return 2;
      }
      scenario = argv[i];
    } else if (part.empty() && !a.empty() && a[0] != '-') {
      part = a;
    } else {
      std::fprintf(stderr, "alphred bench: unexpected argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  JsonWriter json;
  json.BeginObject().Key("part").String(part).Key("cases").BeginArray();
  int status = 0;
  if (part == "sim") {
    BenchSimOptions o;
    o.scenario = scenario.empty() ? std::string(ALPHRED_SOURCE_DIR) + "/scenarios/stand.yaml" : scenario;
    status = BenchSim(o, &json, as_json);
  } else if (part == "mpc") {
    BenchMpcOptions o;
    o.scenario = scenario.empty() ? std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml" : scenario;
    o.samples = samples > 0 ? samples : o.samples;
    o.quiet = as_json;
    o.save_qps = save_qps;
    if (ipopt_every > 0) o.ipopt_every = ipopt_every;
    status = BenchMpc(o, &json);
  } else if (part == "plan") {
    BenchPlanOptions o;
    o.plans = samples > 0 ? samples : o.plans;
    o.perception_scenario =
        scenario.empty() ? std::string(ALPHRED_SOURCE_DIR) + "/scenarios/nlp_obstacle.yaml" : scenario;
    o.quiet = as_json;
    status = BenchPlan(o, &json);
  } else if (part == "perception") {
    BenchPerceptionOptions o;
    o.scenario = scenario.empty() ? std::string(ALPHRED_SOURCE_DIR) + "/scenarios/perception_trot.yaml" : scenario;
    o.quiet = as_json;
    status = BenchPerception(o, &json);
  } else {
    std::fprintf(stderr, "alphred bench: unknown part '%s' (see --help)\n", part.c_str());
    return 2;
  }
  json.EndArray().EndObject();
  if (status == 0 && as_json) std::printf("%s\n", json.str().c_str());
  return status;
}

}  // namespace alphred::app
