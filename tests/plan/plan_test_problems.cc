#include "plan_test_problems.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include "../testing/default_robot.h"

namespace alphred::plan::testing {

GaitPlanSpec GaitSpec(GaitType gait, double stance_s, double swing_s, double vx_mps, int steps_per_foot) {
  GaitPlanSpec s;
  s.gait = gait;
  s.stance_s = stance_s;
  s.swing_s = swing_s;
  s.steps_per_foot = steps_per_foot;
  s.v_cmd_P_mps = Vec2(vx_mps, 0.0);
  s.roles = alphred::testing::DefaultRobot().roles;
  s.v_nominal_P_m = NominalOffsets(alphred::testing::DefaultRobot().mode_pose(ModePoseId::kDynamic));
  for (int j = 0; j < kNumLimbs; ++j) s.p0_P_m[j] << s.v_nominal_P_m[j], 0.0;
  return s;
}

GaitPlanSpec TrotSpec(double vx_mps) { return GaitSpec(GaitType::kTrot, 0.25, 0.25, vx_mps, 2); }

void ExpectFeasible(const PlanProblem& pb, const ComPlan& plan) {
  const PlanChecks c = CheckPlan(pb, plan);
  EXPECT_LT(c.max_dynamics_residual, kConstraintTol);
  EXPECT_LT(c.max_continuity_error, kConstraintTol);
  EXPECT_LT(c.max_boundary_error, kConstraintTol);
  EXPECT_LT(c.max_load_sum_error, kConstraintTol);
  EXPECT_LT(c.max_load_bound_violation, kConstraintTol);
  EXPECT_LT(c.max_box_violation, kConstraintTol);
}

PlanChecks CheckPlan(const PlanProblem& pb, const ComPlan& plan) {
  PlanChecks c;
  auto upd = [](double& m, double v) { m = std::max(m, std::abs(v)); };
  for (int k = 0; k < plan.num_segments; ++k) {
    const ComPlanSegment& s = plan.segments[k];
    Vec2 u = Vec2::Zero();
    double sum = 0.0;
    int contacts = 0;
    for (int j = 0; j < kNumLimbs; ++j) {
      const double C = s.contact[j] ? 1.0 : 0.0;
      c.max_load_bound_violation = std::max({c.max_load_bound_violation, -s.lambda[j], s.lambda[j] - C});
      sum += s.lambda[j];
      contacts += s.contact[j];
      u += s.lambda[j] * plan.feet[j].Foothold(s.foothold[j]).head<2>();
    }
    if (contacts > 0) upd(c.max_load_sum_error, sum - 1.0);
    for (double tau : {0.0, 0.5 * s.duration_s, s.duration_s}) {
      const double t = s.t0_s + tau;
      const HeightSample h = HeightAt(plan.knots.data(), plan.num_knots, t);
      const double w2 = contacts > 0 ? (kGravity + h.zdd_mps2) / (h.z_m - s.z_cop_m) : 0.0;
      const Vec2 r = s.a * BasisAt(tau), rdd = s.a * BasisAccelAt(tau);
      const Vec2 res = contacts > 0 ? Vec2(rdd - w2 * (r - u)) : rdd;
      upd(c.max_dynamics_residual, res.cwiseAbs().maxCoeff());
    }
    const Vec2 r_end = s.a * BasisAt(s.duration_s), v_end = s.a * BasisRateAt(s.duration_s);
    if (k + 1 < plan.num_segments) {
      const ComPlanSegment& n = plan.segments[k + 1];
      upd(c.max_continuity_error, (r_end - n.a.col(0)).cwiseAbs().maxCoeff());
      upd(c.max_continuity_error, (v_end - n.a.col(1)).cwiseAbs().maxCoeff());
      for (int j = 0; j < kNumLimbs; ++j) {
        if (!s.contact[j] && !n.contact[j]) continue;
        const int idx = n.contact[j] ? n.foothold[j] : s.foothold[j];
        const Vec2 e = plan.feet[j].Foothold(idx).head<2>() - r_end - pb.v_nominal_P_m[j];
        for (int d = 0; d < 2; ++d) {
          c.max_box_violation = std::max(c.max_box_violation, std::abs(e[d]) - pb.kinematic_half_box_m[d]);
          c.max_box_offset_m[d] = std::max(c.max_box_offset_m[d], std::abs(e[d]));
        }
      }
    } else {
      upd(c.max_boundary_error, (r_end - pb.rf_P_m).cwiseAbs().maxCoeff());
      upd(c.max_boundary_error, (v_end - pb.vf_P_mps).cwiseAbs().maxCoeff());
    }
  }
  upd(c.max_boundary_error, (plan.segments[0].a.col(0) - pb.r0_P_m).cwiseAbs().maxCoeff());
  upd(c.max_boundary_error, (plan.segments[0].a.col(1) - pb.v0_P_mps).cwiseAbs().maxCoeff());
  return c;
}

double PeakAccel(const ComPlan& plan) {
  double peak = 0.0;
  for (double t = 0.0; t <= plan.duration_s; t += 1e-3) {
    peak = std::max(peak, plan.Sample(t).a_PC_mps2.head<2>().norm());
  }
  return peak;
}

}  // namespace alphred::plan::testing
