// Hold rates of the biped mode (docs/modes.md): each run enters biped from omni under the
// EKF, balances 10 s with the free limbs moving, takes one body-velocity impulse at 4 s and
// exits; it holds when it returns to omni's stance without falling and with the CoM inside
// the support polygon throughout. Three sweeps: seeds x directions at 0.3 m/s, push sizes x
// directions (0.4 to 1.0 m/s, past the acceptance's 0.3), frictions x directions. Prints one
// line per run and the rates; exits 1 unless every run of the acceptance's size held.
//   build/tests/behavior/biped_robustness          # the full grid (72 runs)
//   build/tests/behavior/biped_robustness --quick  # a few runs
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "biped_driver.h"

using alphred::Vec3;
using namespace alphred::test;

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const alphred::RobotModel model = alphred::LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  struct Case {
    std::string sweep;
    unsigned seed;
    double dir_deg, size_mps, friction;
  };
  std::vector<Case> cases;
  const int n_dir = quick ? 4 : 8;
  for (unsigned seed = 1; seed <= (quick ? 1u : 4u); ++seed)
    for (int k = 0; k < n_dir; ++k) cases.push_back({"seed", seed, 360.0 * k / n_dir, 0.3, 1.0});
  for (double size : {0.4, 0.5, 0.7, 1.0})   // beyond the acceptance's 0.3 m/s: where it ends
    for (int k = 0; k < n_dir; ++k) cases.push_back({"size", 1, 360.0 * k / n_dir, size, 1.0});
  for (double mu : {0.4, 0.6})
    for (int k = 0; k < 4; ++k) cases.push_back({"friction", 2, 90.0 * k + 45.0, 0.3, mu});
  std::map<std::string, std::pair<int, int>> rate;   // key -> (held, runs)
  int held_03 = 0, runs_03 = 0;                      // at the acceptance's size
  for (const Case& c : cases) {
    BipedRunConfig cfg;
    cfg.seed = c.seed;
    cfg.friction = c.friction;
    cfg.balance_s = 10.0;
    const double a = c.dir_deg * M_PI / 180.0;
    cfg.pushes = {{4.0, Vec3(c.size_mps * std::cos(a), c.size_mps * std::sin(a), 0.0)}};
    const BipedRunResult r = RunBiped(model, cfg);
    const bool held = r.entered && r.exited && !r.fell && !r.failed && r.min_margin_m > 0.0;
    char key[96];
    std::snprintf(key, sizeof key, "%s seed=%u size=%.1f mu=%.1f", c.sweep.c_str(), c.sweep == "seed" ? c.seed : 0u,
                  c.size_mps, c.friction);
    if (c.size_mps <= 0.3) {
      held_03 += held ? 1 : 0;
      ++runs_03;
    }
    auto& [h, n] = rate[key];
    h += held ? 1 : 0;
    ++n;
    std::printf("%-8s seed %u dir %5.1f deg size %.2f m/s mu %.1f: %s  min margin %.4f m (balance %.4f m)  max tilt "
                "%.3f rad%s%s%s\n",
                c.sweep.c_str(), c.seed, c.dir_deg, c.size_mps, c.friction, held ? "held" : "LOST", r.min_margin_m,
                r.min_margin_balance_m, r.max_tilt_rad, r.fell ? "  fell" : "", r.reason.empty() ? "" : "  ",
                r.reason.c_str());
    std::fflush(stdout);
  }
  int held = 0, runs = 0;
  std::printf("\nhold rates\n");
  for (const auto& [key, hn] : rate) {
    std::printf("  %-40s %d / %d\n", key.c_str(), hn.first, hn.second);
    held += hn.first;
    runs += hn.second;
  }
  std::printf("  %-40s %d / %d\n", "all", held, runs);
  return held_03 == runs_03 ? 0 : 1;
}
