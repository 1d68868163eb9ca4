#include "bench/bench_perception.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/config_error.h"
#include "perception/foothold_adjuster.h"
#include "bench/perception_bench.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "sim/depth_camera.h"

namespace alphred::app {
namespace {

// Where the 8 nominal footholds go: one and two gait periods ahead (D 3.4: 2 steps per foot).
double GaitPeriod(const Scenario& s) { return s.gait.stance_s + s.gait.swing_s; }

Json Stats(const perception::TimingStats& t) {
  return {{"median", t.median_us}, {"p99", t.p99_us}};
}

}  // namespace

PerceptionRecording RecordPerception(const std::string& scenario) {
  const Scenario s = LoadScenario(scenario);
  if (!s.camera.enabled) throw ConfigError(scenario, "camera", "the perception benchmark needs the depth camera (a camera: block)");
  PerceptionRecording rec;
  rec.width_px = s.camera.width_px;
  rec.height_px = s.camera.height_px;
  rec.rate_hz = s.camera.rate_hz;
  Simulation sim(s);
  const RobotModel& robot = sim.params();
  const ModePose& pose = robot.mode_pose(PoseOf(s.mode));
  const double reach_m = 0.9 * perception::LegLengthM(robot);
  // A second camera of the same config on the same model, for timing the ray casts without
  // touching the run's own noise stream.
  const int body_id = mj_name2id(sim.robot().model(), mjOBJ_BODY, "body");
  sim::SimDepthCamera timing_camera(sim.robot().model(), s.camera, body_id, 1);
  auto scratch = std::make_unique<hal::DepthImage>();
  long seen = 0;
  while (!sim.Done()) {
    sim.Tick();
    const hal::DepthImage* frame = sim.robot().depth_image();
    if (!frame || frame->sequence == seen) continue;
    seen = frame->sequence;
    const hal::GroundTruth& x = *sim.robot().ground_truth();
    perception::RecordedPerceptionInput in;
    in.frame = std::make_unique<hal::DepthImage>(*frame);
    in.body.t_s = x.t_s;
    in.body.p_WB_m = x.p_WB_m;
    in.body.q_WB = x.q_WB;
    in.body.v_WB_mps = x.v_WB_mps;
    in.body.w_B_radps = x.w_B_radps;
    in.body.valid = true;
    in.footholds = perception::NominalFootholds(robot, pose, in.body, GaitPeriod(s), reach_m);
    rec.inputs.push_back(std::move(in));
    const auto t0 = std::chrono::steady_clock::now();
    timing_camera.Capture(sim.robot().model(), sim.robot().data(), scratch.get());
    rec.camera_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  if (sim.metrics().fell) std::fprintf(stderr, "bench: warning: the recording run fell at %.2f s\n", sim.metrics().fall_time_s);
  rec.map_config.noise_frac_at_2m = s.camera.noise ? s.camera.noise_frac_at_2m : 0.0;
  rec.adjuster_config = perception::MakeFootholdAdjusterConfig(robot);
  return rec;
}

int BenchPerception(const BenchPerceptionOptions& o, Json* cases) {
  PerceptionRecording rec;
  try {
    rec = RecordPerception(o.scenario);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "alphred bench perception: %s\n", e.what());
    return 2;
  }
  const std::vector<perception::RecordedPerceptionInput>& inputs = rec.inputs;
  const perception::ElevationMapConfig& map_config = rec.map_config;
  const perception::FootholdAdjusterConfig& adjuster_config = rec.adjuster_config;
  const perception::PerceptionBenchResult r =
      perception::RunPerceptionBench(inputs, map_config, adjuster_config, o.repeats);
  const perception::TimingStats camera = perception::Summarize(rec.camera_us);
  const int pixels = rec.width_px * rec.height_px;
  if (!o.quiet) {
    std::printf("bench perception: %zu frames recorded from %s (%d x %d at %.0f Hz), replayed %d times\n",
                inputs.size(), o.scenario.c_str(), rec.width_px, rec.height_px, rec.rate_hz, o.repeats);
    std::printf("  map %d x %d cells of %.0f mm; %.0f returns per frame; footholds: %.0f %% moved, %.0f %% no safe cell, %.0f %% unseen, mean alpha %.2f\n",
                map_config.size_cells, map_config.size_cells, 1000 * map_config.resolution_m, r.points_per_frame,
                100 * r.moved_fraction, 100 * r.no_safe_fraction, 100 * r.unseen_fraction, r.mean_alpha);
    std::printf("  %-28s %12s %12s\n", "case", "median_us", "p99_us");
    std::printf("  %-28s %12.1f %12.1f\n", "camera ray casts (1 frame)", camera.median_us, camera.p99_us);
    std::printf("  %-28s %12.1f %12.1f\n", "map update (1 frame)", r.map_update.median_us, r.map_update.p99_us);
    std::printf("  %-28s %12.1f %12.1f\n", "adjust 8 footholds", r.adjust.median_us, r.adjust.p99_us);
  }
  cases->push_back({{"case", "camera"}, {"pixels", pixels}, {"frames", camera.samples}, {"capture_us", Stats(camera)}});
  cases->push_back({{"case", "map_update"}, {"pixels", pixels}, {"cells", map_config.size_cells},
                    {"resolution_m", map_config.resolution_m}, {"frames", r.map_update.samples},
                    {"points_per_frame", r.points_per_frame}, {"update_us", Stats(r.map_update)}});
  cases->push_back({{"case", "adjust"}, {"footholds", perception::kBenchFootholds}, {"samples", r.adjust.samples},
                    {"moved_fraction", r.moved_fraction}, {"no_safe_fraction", r.no_safe_fraction},
                    {"unseen_fraction", r.unseen_fraction}, {"mean_alpha", r.mean_alpha}, {"adjust_us", Stats(r.adjust)}});
  return 0;
}

}  // namespace alphred::app
