// The input of the CoM planners (D 3.2, D 3.4): per-foot step timing and footholds, the
// initial and final CoM state, the kinematic box and the cost weights.
//
// Frame P is the plan's local inertial frame (D 3.4.3.2): z up, origin and yaw chosen by the
// caller (the world frame W for a one-off plan; the nominal trajectory's point at t_s1 when
// stitching). Plan time t starts at 0 at the plan's start.
//
// Per foot (D (3.1), D (3.24)): the foot stands on p0 until steps[0].liftoff_s (a liftoff at
// or before 0 means the foot is already swinging and p0 is its liftoff point), swings, lands
// on steps[0].p_P_m at steps[0].touchdown_s, stands until steps[1].liftoff_s, and so on; it
// stays on its last foothold until the end of the plan. The indicator C_j(t) of D (3.2) is 1
// outside the swings. A foothold's z is the terrain height there (the CoM height of D (3.22)
// and the CoP height follow from it).
#pragma once

#include <array>

#include "core/types.h"

namespace alphred::plan {

inline constexpr int kMaxStepsPerFoot = 6;
inline constexpr int kMaxFootholds = kMaxStepsPerFoot + 1;   // p0 and one per step
inline constexpr int kMaxPlanSegments = 64;                  // 3.2 s of 0.05 s segments

struct PlannedStep {
  double liftoff_s = 0.0;
  double touchdown_s = 0.0;
  Vec3 p_P_m = Vec3::Zero();   // target foothold p* (D (3.30)); z: terrain height there
  // D (3.30): how much this exact spot matters, in [0, 1] (the vision adjuster's score).
  // The NLP (D 3.4) moves a free step's foothold at a cost growing with alpha; alpha = 1
  // pins it to p* (the adjuster's "this exact spot is needed"). The ZMP QP ignores it.
  double alpha = 1.0;
};

struct FootSchedule {
  Vec3 p0_P_m = Vec3::Zero();   // f_1 of D (3.1): the current foothold
  int num_steps = 0;            // <= kMaxStepsPerFoot
  std::array<PlannedStep, kMaxStepsPerFoot> steps{};

  // p0 for index 0, steps[index - 1].p_P_m otherwise.
  const Vec3& Foothold(int index) const { return index == 0 ? p0_P_m : steps[index - 1].p_P_m; }
};

struct PlanWeights {
  // D (3.8): weight of the integral of |r''|^2 (s^3/m^2). Raise it to smooth CoP jumps
  // between support polygons that do not overlap (pace, bound; D 3.3.2, Fig. 3.4).
  double theta_a = 2e-3;
  // D (3.10): weight of the integral of sum_j (lambda_j - lambda*_j)^2 (1/s). Must be > 0:
  // it makes the problem strictly convex. It pulls the CoP to the middle of the support.
  double theta_l = 1.0;
  // D (3.30): weight of a free foothold's distance to its target (1/m^2), times
  // 10 (e^{1.5 alpha} - 1) / (e^{1.5} - 1).
  double theta_p = 200.0;
};

struct PlanProblem {
  double duration_s = 1.0;    // T: the final conditions hold here
  double segment_s = 0.05;    // polynomial length (D 3.3: 0.05 s); liftoffs/touchdowns split segments
  std::array<FootSchedule, kNumLimbs> feet{};
  Vec2 r0_P_m = Vec2::Zero(), v0_P_mps = Vec2::Zero();   // D (3.12): x-y CoM at t = 0
  Vec2 rf_P_m = Vec2::Zero(), vf_P_mps = Vec2::Zero();   // D (3.12): at T (D 3.4.3.2: at rest)
  double z0_P_m = 0.4;         // CoM height at t = 0, the first knot of D (3.23)
  double com_height_m = 0.4;   // r_z of D (3.22): CoM above the mean stance-foot height
  // D (3.17): v_j, CoM to foot j in the nominal pose (P's axes; the plan keeps the heading),
  // and the half sizes r_xy of the box the foot must stay in around it.
  std::array<Vec2, kNumLimbs> v_nominal_P_m{};
  Vec2 kinematic_half_box_m = Vec2(0.15, 0.12);
  PlanWeights weights;
};

// Throws ConfigError(file "plan", key "<field>") naming the first bad field: non-positive
// durations or weights (theta_l must be > 0), steps out of order or beyond capacity,
// alpha outside [0, 1], non-finite numbers.
void ValidatePlanProblem(const PlanProblem& problem);

// D (3.30)'s foothold weight w(alpha) = theta_p 10 (e^{1.5 alpha} - 1) / (e^{1.5} - 1):
// 0 at alpha = 0, 10 theta_p at alpha = 1 (D prints e - 1 in the denominator; we normalize
// with e^{1.5} - 1 so theta_p alone sets the scale).
double FootholdWeight(double theta_p, double alpha);

}  // namespace alphred::plan
