#include "bench/perception_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/order_stats.h"

namespace alphred::perception {

TimingStats Summarize(std::vector<double> us) {
  const OrderStats o = OrderStatsOf(std::move(us));
  TimingStats s;
  s.samples = static_cast<int>(o.samples);
  s.median_us = o.median;
  s.p99_us = o.p99;
  return s;
}

PerceptionBenchResult RunPerceptionBench(const std::vector<RecordedPerceptionInput>& inputs,
                                         const ElevationMapConfig& map_config,
                                         const FootholdAdjusterConfig& adjuster_config, int repeats) {
  using Clock = std::chrono::steady_clock;
  PerceptionBenchResult out;
  std::vector<double> update_us, adjust_us;
  update_us.reserve(inputs.size() * static_cast<std::size_t>(repeats));
  adjust_us.reserve(inputs.size() * static_cast<std::size_t>(repeats));
  ElevationMap map(map_config);
  FootholdAdjuster adjuster(adjuster_config, map.resolution_m());
  std::array<FootholdResult, kBenchFootholds> results{};
  long points = 0, frames = 0, moved = 0, no_safe = 0, unseen = 0, adjusted = 0;
  double alpha_sum = 0.0;
  for (int r = 0; r < repeats; ++r) {
    map.Clear();
    for (const RecordedPerceptionInput& in : inputs) {
      const auto t0 = Clock::now();
      const MapUpdateResult u = map.Update(*in.frame, in.body);
      const auto t1 = Clock::now();
      adjuster.AdjustAll(map, in.footholds.data(), kBenchFootholds, results.data());
      const auto t2 = Clock::now();
      update_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      adjust_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      if (r == 0) {
        points += u.points_fused + u.points_replaced + u.points_rejected + u.points_outside;
        ++frames;
        for (const FootholdResult& f : results) {
          moved += f.status == FootholdStatus::kMoved;
          no_safe += f.status == FootholdStatus::kNoSafeCell;
          unseen += f.status == FootholdStatus::kUnseen;
          alpha_sum += f.alpha;
          ++adjusted;
        }
      }
    }
  }
  out.map_update = Summarize(std::move(update_us));
  out.adjust = Summarize(std::move(adjust_us));
  if (frames > 0) out.points_per_frame = static_cast<double>(points) / static_cast<double>(frames);
  if (adjusted > 0) {
    out.moved_fraction = static_cast<double>(moved) / static_cast<double>(adjusted);
    out.no_safe_fraction = static_cast<double>(no_safe) / static_cast<double>(adjusted);
    out.unseen_fraction = static_cast<double>(unseen) / static_cast<double>(adjusted);
    out.mean_alpha = alpha_sum / static_cast<double>(adjusted);
  }
  return out;
}

std::array<FootholdRequest, kBenchFootholds> NominalFootholds(const RobotModel& robot, const ModePose& pose,
                                                              const BodyState& body, double period_s,
                                                              double reach_m) {
  std::array<FootholdRequest, kBenchFootholds> out{};
  const Vec3 x_B = body.q_WB * Vec3::UnitX();
  const double yaw = std::atan2(x_B.y(), x_B.x());
  const Mat3 R_yaw = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 v_xy(body.v_WB_mps.x(), body.v_WB_mps.y(), 0.0);
  for (int step = 0; step < 2; ++step) {
    const Vec3 ahead = v_xy * (period_s * (step + 1));
    for (int i = 0; i < kNumLimbs; ++i) {
      FootholdRequest& q = out[static_cast<std::size_t>(step * kNumLimbs + i)];
      const Vec3 foot_B(pose.foot_pos_B_m[i].x(), pose.foot_pos_B_m[i].y(), 0.0);
      q.p_nominal_W_m = body.p_WB_m + ahead + R_yaw * foot_B;
      q.p_nominal_W_m.z() = robot.foot_radius_m;
      q.p_hip_W_m = body.p_WB_m + ahead + R_yaw * robot.limbs[i].hip_pos_B_m;
      q.reach_m = reach_m;
      q.z_liftoff_W_m = robot.foot_radius_m;
    }
  }
  return out;
}

}  // namespace alphred::perception
