// The support timeline shared by the ZMP QP (D 3.2) and the NLP (D 3.4): the plan's
// segments with their contacts, footholds and optimal loads, and the CoM height laid out
// beforehand from the coming terrain (D (3.22)-(3.23)).
//
// Segments. The breakpoints are 0, T, every liftoff and touchdown in (0, T), and the grid
// k * segment_s (a grid point closer than 0.3 segment_s to a contact event is dropped), so
// C_j (D (3.2)) is constant on each segment: a foot supports a segment iff it is in stance
// over all of it.
//
// Height (D (3.22)-(3.23)). Knots: (0, z0) and, at each distinct touchdown time t_i in (0, T],
//   zeta_i = r_z + mean of the stance feet's z just after t_i            D (3.22)
// (the mean over C_j is D's (sum_j C_j p_j^z) / sum_j C_j). Between knots i-1 and i
//   z(t) = zeta_{i-1} + (zeta_i - zeta_{i-1}) (s - sin s) / (2 pi),
//   s = 2 pi (t - t_{i-1}) / (t_i - t_{i-1}),                             D (3.23)
// so the height reaches the new level at the touchdown that needs it; after the last knot it
// is constant.
//
// CoP height. The ZMP dynamics D (3.14) need the CoM height above the CoP, z - u_z with
// u_z = sum_j lambda_j p_j^z. To keep the problem linear (D 3.2.4) we take u_z on each segment
// as the mean stance-foot height (lambda = lambda*): exact on level support, and on uneven
// support wrong by (lambda - lambda*)' p^z, a few cm against a 0.4 m lever.
#pragma once

#include <array>

#include "plan/plan_problem.h"

namespace alphred::plan {

inline constexpr int kMaxHeightKnots = kNumLimbs * kMaxStepsPerFoot + 1;

struct Segment {
  double t0_s = 0.0;
  double duration_s = 0.0;
  std::array<bool, kNumLimbs> contact{};     // C_j over the segment, D (3.2)
  std::array<int, kNumLimbs> foothold{};     // FootSchedule::Foothold index each foot is on / left from
  int num_contacts = 0;
  std::array<double, kNumLimbs> lambda_star{};   // D (3.10): C_j / sum_i C_i
  double z_cop_m = 0.0;                          // mean stance-foot height (see above)
  std::array<double, 3> omega2{};                // (g + z'') / (z - z_cop) at tau_c (0 in flight)
};

struct HeightKnot {
  double t_s = 0.0;
  double z_m = 0.0;
};

struct HeightSample {
  double z_m = 0.0, zd_mps = 0.0, zdd_mps2 = 0.0;
};

// D (3.23) through knots[0..n-1] (sorted by time) at t: constant outside them.
HeightSample HeightAt(const HeightKnot* knots, int n, double t_s);

enum class TimelineStatus {
  kOk,
  kTooManySegments,   // more than kMaxPlanSegments
  kBadHeight,         // z - z_cop <= 0.05 m or g + z'' <= 0 somewhere: D (3.14) breaks down
};
const char* ToString(TimelineStatus status);

struct SupportTimeline {
  int num_segments = 0;
  std::array<Segment, kMaxPlanSegments> segments{};
  int num_knots = 0;
  std::array<HeightKnot, kMaxHeightKnots> knots{};

  // D (3.23) at plan time t (clamped to the knots).
  HeightSample Height(double t_s) const { return HeightAt(knots.data(), num_knots, t_s); }
};

// C_j(t) of foot `foot` and the index of the foothold it stands on (or swings from).
bool FootInContact(const FootSchedule& foot, double t_s);
int FootholdIndex(const FootSchedule& foot, double t_s);

// Builds the timeline of a valid problem (ValidatePlanProblem). No allocation, no throw.
TimelineStatus BuildSupportTimeline(const PlanProblem& problem, SupportTimeline* timeline);

}  // namespace alphred::plan
