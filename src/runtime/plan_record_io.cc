#include "runtime/plan_record_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace alphred {
namespace {

Vec3 ToW(const PlanRecord& r, const Vec3& p_P) {
  return r.origin_W_m + Eigen::AngleAxisd(r.yaw_W_rad, Vec3::UnitZ()) * p_P;
}

}  // namespace

PlanRecordW ToWorld(const PlanRecord& r) {
  PlanRecordW w;
  w.index = r.index;
  w.t_request_s = r.t_request_s;
  w.t_ready_s = r.t_ready_s;
  w.t_start_s = r.t_start_s;
  w.solve_ms = r.solve_ms;
  w.iterations = r.iterations;
  w.used = r.used;
  w.status = r.status != nullptr ? r.status : "";
  w.origin_W_m = r.origin_W_m;
  w.yaw_W_rad = r.yaw_W_rad;
  w.duration_s = r.plan.duration_s;
  if (r.plan.num_segments > 0) {
    // Sample times i dt, and T itself unless the grid already ends there.
    const int n = static_cast<int>(std::floor(r.plan.duration_s / kPlanPathStep_s + 1e-9));
    std::vector<double> times;
    for (int i = 0; i <= n; ++i) times.push_back(i * kPlanPathStep_s);
    if (r.plan.duration_s - n * kPlanPathStep_s > 1e-9) times.push_back(r.plan.duration_s);
    for (const double t : times) {
      const plan::PlanSample s = r.plan.Sample(t);
      w.com_W.push_back({t, ToW(r, s.p_PC_m)});
      w.cop_W.push_back({t, ToW(r, s.p_P_cop_m)});
    }
  }
  for (int j = 0; j < kNumLimbs; ++j) {
    const plan::FootSchedule& foot = r.plan.feet[j];
    PlanFootW& out = w.feet[j];
    out.p0_W_m = ToW(r, foot.p0_P_m);
    const int steps = std::min(foot.num_steps, 2);
    for (int i = 0; i < steps; ++i) {
      PlanStepW s;
      s.liftoff_s = foot.steps[i].liftoff_s;
      s.touchdown_s = foot.steps[i].touchdown_s;
      s.nominal_W_m = r.nominal_W_m[j][i];
      s.adjusted_W_m = r.adjusted_W_m[j][i];
      s.optimized_W_m = ToW(r, foot.steps[i].p_P_m);
      s.alpha = r.alpha[j][i];
      out.steps.push_back(s);
    }
  }
  w.map = r.map;
  return w;
}

std::vector<PlanRecordW> WritePlanRecords(const std::vector<PlanRecord>& records, const std::string& plans_dir,
                                          std::string* error) {
  std::vector<PlanRecordW> out;
  RemovePlanFiles(plans_dir, ".json");
  if (records.empty()) return out;
  std::error_code ec;
  std::filesystem::create_directories(plans_dir, ec);
  for (const PlanRecord& r : records) {
    out.push_back(ToWorld(r));
    const std::string path = (std::filesystem::path(plans_dir) / PlanFileName(r.index)).string();
    if (!WritePlanRecordJson(path, out.back())) *error = "cannot write " + path;
  }
  return out;
}

}  // namespace alphred
