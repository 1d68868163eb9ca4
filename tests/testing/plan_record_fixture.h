// A PlanRecord made the way the planning loop makes one, without a run: an 8-step trot plan
// (2 steps per foot, D (3.24)) whose targets are moved off the nominal footholds as a vision
// adjuster would move them, solved by the NLP (D 3.4), placed in W by a non-trivial origin and
// yaw, over a hand-filled elevation map (flat ground with a 0.04 m block ahead). Shared by
// the plan-record I/O and footstep-plot tests.
#pragma once

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "plan/footstep_nlp.h"
#include "plan/gait_problem.h"
#include "planner/plan_record.h"
#include "default_robot.h"

namespace alphred::testing {

inline constexpr double kRecordYawRad = 0.6;
inline const Vec3 kRecordOrigin_W_m(1.3, -0.4, 0.02);

inline PlanRecord MakeTestPlanRecord() {
  plan::GaitPlanSpec spec;
  spec.gait = GaitType::kTrot;
  spec.stance_s = 0.25;
  spec.swing_s = 0.25;
  spec.steps_per_foot = 2;
  spec.v_cmd_P_mps = Vec2(0.3, 0.0);
  spec.roles = DefaultRobot().roles;
  spec.v_nominal_P_m = plan::NominalOffsets(DefaultRobot().mode_pose(ModePoseId::kDynamic));
  for (int j = 0; j < kNumLimbs; ++j) spec.p0_P_m[j] << spec.v_nominal_P_m[j], 0.0;
  plan::PlanProblem problem = plan::MakeGaitPlanProblem(spec);

  PlanRecord r;
  r.index = 7;
  r.t_request_s = 2.5;
  r.t_ready_s = 2.512;
  r.t_start_s = 2.6;
  r.origin_W_m = kRecordOrigin_W_m;
  r.yaw_W_rad = kRecordYawRad;
  r.used = true;
  r.status = "solved";
  const Eigen::AngleAxisd R_WP(kRecordYawRad, Vec3::UnitZ());
  for (int j = 0; j < kNumLimbs; ++j) {
    for (int i = 0; i < 2; ++i) {
      plan::PlannedStep& s = problem.feet[j].steps[i];
      r.nominal_W_m[j][i] = r.origin_W_m + R_WP * s.p_P_m;
      // The "adjuster" moves the first steps 3-5 cm (alpha < 1: the NLP may move them back
      // towards its own optimum), the second steps 2 cm forward and pins them (alpha = 1).
      const Vec3 shift_P = i == 0 ? Vec3(0.03 + 0.01 * j, (j % 2 ? 1 : -1) * 0.02, 0.0) : Vec3(0.02, 0.0, 0.0);
      s.p_P_m += shift_P;
      s.alpha = i == 0 ? 0.02 + 0.05 * j : 1.0;
      r.adjusted_W_m[j][i] = r.origin_W_m + R_WP * s.p_P_m;
      r.alpha[j][i] = s.alpha;
    }
  }
  plan::FootstepNlpPlanner nlp;
  const plan::PlanResult result = nlp.Solve(problem, nullptr, &r.plan);
  if (result.status != plan::PlanStatus::kSolved) throw std::runtime_error("test plan did not solve");
  r.iterations = result.iterations;
  r.solve_ms = 3.25;
  // A 1.8 m square of 2 cm cells on the world grid (as the elevation map's), with a 0.04 m
  // block 0.5-0.7 m ahead of the plan's origin along its heading.
  for (int ix = 40; ix < 130; ++ix) {
    for (int iy = -65; iy < 25; ++iy) {
      const Vec3 p_W(0.02 * ix + 0.01, 0.02 * iy + 0.01, 0.0);
      const Vec3 p_P = R_WP.inverse() * (p_W - r.origin_W_m);
      const bool block = p_P.x() > 0.5 && p_P.x() < 0.7 && std::abs(p_P.y()) < 0.4;
      PlanMapCell c;
      c.x_W_m = static_cast<float>(p_W.x());
      c.y_W_m = static_cast<float>(p_W.y());
      c.height_m = block ? 0.04f : 0.0f;
      c.sigma_m = 0.002f + 0.0001f * static_cast<float>(ix - 40);
      r.map.push_back(c);
    }
  }
  return r;
}

}  // namespace alphred::testing
