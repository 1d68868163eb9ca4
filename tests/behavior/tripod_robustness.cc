// The tripod's press and strike over wall distances, press forces, ground frictions and
// seeds (MuJoCo + EKF, tests/behavior/tripod_harness.h): hold rates against the acceptance
// of issue 12 item 5 (press force RMSE <= 10 %, stance slip <= 1 cm, |roll|, |pitch| <= 0.1
// rad, strike >= 1 m/s, both tasks ok, the mode still running). A tool, not a test:
//   build/tests/behavior/tripod_robustness [seeds]      (default 5 seeds; prints a table)
//   build/tests/behavior/tripod_robustness offset_m force_n friction seed   (one run)
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tripod_harness.h"

namespace alphred {
namespace {

struct Outcome {
  bool held = false;
  testing::TripodScore score;
  bool tasks_ok = false;
};

Outcome RunOne(const RobotModel& model, double wall_offset_m, double force_n, double friction, unsigned seed) {
  constexpr double kPointX = 0.55;
  sim::SimConfig c;
  c.start_pose = ModePoseId::kTripod;
  c.seed = seed;
  c.ground.friction = friction;
  c.ground.elliptic_cone = true;
  c.ground.impratio = 10.0;
  sim::TerrainItem wall;
  wall.pos_W_m = {kPointX + wall_offset_m + 0.05, -0.3, 0.3};
  wall.size_m = {0.1, 0.6, 0.6};
  c.terrain.push_back(wall);
  testing::TripodHarness h(model, c);
  TaskRequest press;
  press.kind = TaskKind::kPress;
  press.limb = h.mode().free_limb();
  press.point_W_m = Vec3(kPointX, -0.25, 0.3);
  press.direction_W = Vec3::UnitX();
  press.force_n = force_n;
  press.duration_s = 3.0;
  TaskRequest strike = press;
  strike.kind = TaskKind::kStrike;
  strike.point_W_m = Vec3(kPointX, -0.35, 0.35);
  strike.speed_mps = 1.0;
  h.Run(12.0, {{1.0, press}, {7.0, strike}});
  Outcome o;
  o.score = h.score();
  o.tasks_ok = h.mode().task_count() == 2 && h.mode().tasks()[0].status == TaskStatus::kOk &&
               h.mode().tasks()[1].status == TaskStatus::kOk;
  const auto& s = o.score;
  o.held = o.tasks_ok && h.status() == ControlStatus::kRunning && s.press_samples >= 2990 &&
           s.press_rmse_frac <= 0.10 && s.max_slip_m <= 0.01 && s.max_abs_roll_rad <= 0.1 &&
           s.max_abs_pitch_rad <= 0.1 && s.strike_speed_mps >= 1.0 && !s.nonfinite_command;
  return o;
}

int Main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const RobotModel model = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  if (argc == 5) {   // one run: offset_m force_n friction seed (with ALPHRED_TRIPOD_TRACE to follow it)
    const Outcome o = RunOne(model, std::atof(argv[1]), std::atof(argv[2]), std::atof(argv[3]),
                             static_cast<unsigned>(std::atoi(argv[4])));
    std::printf("held %d tasks_ok %d rmse %.4f samples %d slip %.4f roll %.4f pitch %.4f strike %.3f peak %.1f\n",
                o.held, o.tasks_ok, o.score.press_rmse_frac, o.score.press_samples, o.score.max_slip_m,
                o.score.max_abs_roll_rad, o.score.max_abs_pitch_rad, o.score.strike_speed_mps,
                o.score.strike_peak_force_n);
    return 0;
  }
  const std::vector<double> offsets = {-0.03, 0.0, 0.03}, forces = {30, 45, 60, 80}, frictions = {0.6, 0.8, 1.0};
  std::map<std::string, std::pair<int, int>> by;   // "key=value" -> (held, runs)
  int held = 0, runs = 0;
  double worst_rmse = 0, worst_slip = 0, worst_tilt = 0, min_speed = 1e9, max_peak = 0;
  std::printf("offset_m force_n friction seed held rmse slip_m roll pitch strike_mps peak_n\n");
  for (double off : offsets)
    for (double f : forces)
      for (double mu : frictions)
        for (int seed = 1; seed <= seeds; ++seed) {
          const Outcome o = RunOne(model, off, f, mu, static_cast<unsigned>(seed));
          const auto& s = o.score;
          std::printf("%+.2f %4.0f %.1f %d %d %.4f %.4f %.4f %.4f %.3f %.1f\n", off, f, mu, seed, o.held ? 1 : 0,
                      s.press_rmse_frac, s.max_slip_m, s.max_abs_roll_rad, s.max_abs_pitch_rad, s.strike_speed_mps,
                      s.strike_peak_force_n);
          std::fflush(stdout);
          for (const std::string& k : {"offset_m=" + std::to_string(off).substr(0, 5),
                                       "force_n=" + std::to_string(static_cast<int>(f)),
                                       "friction=" + std::to_string(mu).substr(0, 3)}) {
            by[k].first += o.held ? 1 : 0;
            by[k].second += 1;
          }
          held += o.held ? 1 : 0;
          ++runs;
          worst_rmse = std::max(worst_rmse, s.press_rmse_frac);
          worst_slip = std::max(worst_slip, s.max_slip_m);
          worst_tilt = std::max({worst_tilt, s.max_abs_roll_rad, s.max_abs_pitch_rad});
          min_speed = std::min(min_speed, s.strike_speed_mps);
          max_peak = std::max(max_peak, s.strike_peak_force_n);
        }
  std::printf("\nhold rates\n");
  for (const auto& [k, v] : by) std::printf("  %-16s %d / %d\n", k.c_str(), v.first, v.second);
  std::printf("  all              %d / %d\n", held, runs);
  std::printf("worst press RMSE %.4f, slip %.4f m, tilt %.4f rad; slowest strike %.3f m/s; largest peak %.1f N\n",
              worst_rmse, worst_slip, worst_tilt, min_speed, max_peak);
  return 0;
}

}  // namespace
}  // namespace alphred

int main(int argc, char** argv) { return alphred::Main(argc, argv); }
