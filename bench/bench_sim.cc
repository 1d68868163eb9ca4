#include "bench/bench_sim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/config_error.h"
#include "core/order_stats.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "runtime/scenario.h"
#include "sim/mujoco_robot.h"

namespace alphred::app {

int BenchSim(const BenchSimOptions& options, Json* cases, bool quiet) {
  Scenario s;
  RobotModel params;
  try {
    s = LoadScenario(options.scenario);
    params = LoadRobotModel(s.robot_dir);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "alphred bench sim: %s\n", e.what());
    return 2;
  }
  sim::SimConfig config;
  config.terrain = s.terrain;
  config.ground = s.ground;
  config.sensors = s.sensors;
  config.seed = s.seed;
  config.start_pose = ModePoseId::kOmni;

  // Hold the nominal omni pose with the HAL's motor-level PD: no controller runs.
  const ModePose& pose = params.mode_pose(ModePoseId::kOmni);
  const LegKinematics& kin = params.kinematics();
  hal::JointCommand hold;
  hold.mode = hal::CommandMode::kPositionPd;
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 q;
    kin.InverseKinematics(i, pose.foot_pos_B_m[i], &q);
    hold.q_des_rad.segment<3>(3 * i) = q;
  }
  hold.kp_nm_per_rad.setConstant(150.0);
  hold.kd_nms_per_rad.setConstant(3.0);

  std::vector<double> tick_us, factors;
  for (int r = 0; r < options.repetitions; ++r) {
    sim::MujocoRobot robot(params, config);
    const long ticks = std::lround(options.sim_seconds / robot.tick_s());
    tick_us.reserve(tick_us.size() + ticks);
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < ticks; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      robot.Write(hold);
      robot.Step();
      tick_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    factors.push_back(options.sim_seconds / wall);
  }
  const double med = Percentile(tick_us, 0.5), p99 = Percentile(tick_us, 0.99);
  const double rtf = Percentile(factors, 0.5);
  if (!quiet) {
    std::printf("bench sim: %s, %d x %.0f s simulated, physics dt %.4f s, HAL 1 kHz, one thread\n",
                s.name.c_str(), options.repetitions, options.sim_seconds, params.physics_dt_s);
    std::printf("  %-10s %12s %12s %22s\n", "case", "median_us", "p99_us", "sim_s_per_wall_s");
    std::printf("  %-10s %12.1f %12.1f %22.1f\n", "stand", med, p99, rtf);
  }
  cases->push_back({{"scenario", s.name},
                    {"physics_dt_s", params.physics_dt_s},
                    {"tick_us", {{"median", med}, {"p99", p99}}},
                    {"sim_seconds_per_wall_second",
                     {{"median", rtf}, {"min", *std::min_element(factors.begin(), factors.end())}}}});
  return 0;
}

}  // namespace alphred::app
