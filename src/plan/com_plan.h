// The planners' output (D 3.2, D 3.4): the CoM trajectory as quartic segments with their
// foot loads, the CoM height, and the footholds with their times, all in the plan frame P.
// Sample() is what a tracking controller reads each cycle; it allocates nothing and never
// throws. The controllers' SwingTrajectory (D (4.1)-(4.4): the cycloid of D (3.20) in x-y,
// D (3.21)'s in z with the apex above the higher end point) turns `feet` into swing paths.
#pragma once

#include <array>

#include <Eigen/Core>

#include "plan/plan_problem.h"
#include "plan/segment_basis.h"
#include "plan/support_timeline.h"

namespace alphred::plan {

struct ComPlanSegment {
  double t0_s = 0.0;
  double duration_s = 0.0;
  // a(d, j): coefficient of tau^j of axis d (0: x, 1: y), tau = t - t0 (D (3.5)).
  Eigen::Matrix<double, 2, kNumCoeffs> a = Eigen::Matrix<double, 2, kNumCoeffs>::Zero();
  Vec4 lambda = Vec4::Zero();   // D (3.4): foot loads, sum 1 (all 0 in flight)
  std::array<bool, kNumLimbs> contact{};
  std::array<int, kNumLimbs> foothold{};   // index into feet[j].Foothold()
  double z_cop_m = 0.0;
};

struct PlanSample {
  Vec3 p_PC_m = Vec3::Zero();       // CoM position, velocity, acceleration in P
  Vec3 v_PC_mps = Vec3::Zero();
  Vec3 a_PC_mps2 = Vec3::Zero();
  Vec3 p_P_cop_m = Vec3::Zero();    // CoP of D (3.7) (z: the CoP height of the segment)
  Vec4 lambda = Vec4::Zero();
  int segment = 0;
};

struct ComPlan {
  double duration_s = 0.0;
  int num_segments = 0;
  std::array<ComPlanSegment, kMaxPlanSegments> segments{};
  int num_knots = 0;
  std::array<HeightKnot, kMaxHeightKnots> knots{};   // CoM height, D (3.22)-(3.23)
  // Planned footholds and times (optimized ones where the NLP moved them) and the targets
  // p* they came from (for plots: nominal / adjusted / optimized, D Fig. 3.8-3.10).
  std::array<FootSchedule, kNumLimbs> feet{};
  std::array<FootSchedule, kNumLimbs> targets{};

  // At plan time t; before 0 the start, after T the final state at rest (D 3.4.3.2).
  PlanSample Sample(double t_s) const;
  // Index of the segment holding t (clamped).
  int SegmentAt(double t_s) const;
  // The time right after every foot finished its first step: where the next plan stitches
  // on (D 3.4.3.2); 0 if no foot steps.
  double FirstStepsDone_s() const;
};

// Copies the problem's footholds and the timeline's segments' support data into `plan`
// (coefficients and loads are the planner's to fill).
void InitPlanFromTimeline(const PlanProblem& problem, const SupportTimeline& timeline, ComPlan* plan);

// The planners' common objective on a plan: theta_a int |r''|^2 (D (3.8)) + theta_l sum_k
// Delta_k |lambda_k - lambda*_k|^2 (D (3.10)) + sum of D (3.30) over the free footholds (the
// first step of each foot with alpha < 1) when `with_footholds`.
double PlanObjective(const PlanProblem& problem, const SupportTimeline& timeline,
                     const ComPlan& plan, bool with_footholds);

}  // namespace alphred::plan
