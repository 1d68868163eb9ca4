// Footstep planner: Raibert heuristic with yaw-rate rotation plus a capture-point correction,
// D (3.3), with a kinematic reach limit.
//
// Frames: W world (z up); H the body's heading frame at the planning time t: origin at the
// body origin, z along W's z, x along the body's heading (yaw psi). D plans "in the body
// frame"; H is that frame with roll and pitch removed, so footholds land on the ground plane.
// Footholds are foot-sphere centres (RobotModel: the foot centre is foot_radius above the
// ground), metres; velocities m/s; yaw rate rad/s.
//
// Derivation (D (3.3) prints 1/2 on the time and the capture point, and t_{2(j-1)} for the
// touchdown time; we derive it instead). Assume the body follows the command from now on:
// body-frame velocity v_d and yaw rate w_d, so after tau seconds the body origin is at
//   r(tau) = int_0^tau R(w_d s) v_d ds = (1/w_d) [[sin a, cos a - 1], [1 - cos a, sin a]] v_d,
//   a = w_d tau   (r = tau v_d when w_d = 0),
// and the nominal foot position p0 (ModePose::foot_pos_B_m, x-y) is at r(tau) + R(a) p0.
// A foot planted at touchdown time t_td stays put for T_stance; it sweeps symmetrically about
// the nominal position when it is placed where that nominal position will be at mid-stance,
//   tau_m = t_td + T_stance / 2:
//   p_H = r(tau_m) + R(w_d tau_m) p0                                 (Raibert, D (3.3))
//       = [hip at touchdown r(t_td) + R(w_d t_td) p0] + [(T_stance/2) v_d and the yaw over
//          T_stance/2, the Raibert term] + O(w_d T_stance) cross terms.
// The capture-point term (linear inverted pendulum: the instantaneous capture point lies
// sqrt(z/g) v beyond the CoM) corrects a velocity error v - v_d (v: measured, in H):
//   p_H += sqrt(z0/g) (v - v_d)   only if |v - v_d| > 0.15 m/s, and only for the first
// planned step of each leg (D 3.1: the controller is assumed to track after it).
// Kinematic awareness: the offset from the nominal foot position at touchdown,
//   delta_B = R(w_d t_td)^T (p_H - r(t_td) - R(w_d t_td) p0)   (body frame at touchdown),
// is clamped to a disc of radius reach_radius_m; Foothold::clamped says it was.
// World: p_W = (p_WB_xy + R(psi) p_H, ground_z_W + foot_radius).
//
// Plan() allocates nothing and throws nothing.
#pragma once

#include <array>
#include <string>

#include "core/types.h"
#include "gait/gait_schedule.h"
#include "model/robot_model.h"

namespace alphred {

inline constexpr int kMaxStepsPerLeg = 4;

struct FootstepConfig {
  // D 3.1: the capture-point correction is used only above this velocity error, m/s.
  double capture_point_threshold_mps = 0.15;
  // Radius of the disc around the nominal foot position (at touchdown, body frame) that the
  // foothold is kept in, m. The dynamic-mode leg reaches ~0.15 m from nominal at the
  // nominal height before the knee or hip pitch limits; smaller keeps margin for the
  // stance sweep (T_stance v_d) after touchdown.
  double reach_radius_m = 0.15;
  // Steps planned per leg, 1..kMaxStepsPerLeg: enough to cover the MPC horizon (a leg
  // touches down at most ceil(N dt / T) + 1 times within it).
  int num_steps = 2;
};

struct Foothold {
  double t_touchdown_s = 0.0;   // absolute time of the touchdown that starts this stance
  double t_liftoff_s = 0.0;     // and of the liftoff that ends it
  Vec3 p_W_m = Vec3::Zero();    // foot-sphere centre, world
  Vec2 offset_B_m = Vec2::Zero();   // delta_B above, after clamping
  bool clamped = false;             // the reach disc moved it
  bool capture_point = false;       // the capture-point term was added (first step only)
};

struct LegFootsteps {
  int num_steps = 0;            // 0 for the stand gait (no touchdown ahead)
  std::array<Foothold, kMaxStepsPerLeg> steps{};   // in touchdown order; steps[0] is the
                                                   // target of the current or coming swing
};

struct FootstepPlan {
  double t_s = 0.0;
  std::array<LegFootsteps, kNumLimbs> legs{};
};

// What the planner reads, all at time t_s.
struct FootstepInput {
  double t_s = 0.0;
  Vec3 p_WB_m = Vec3::Zero();       // body origin, world
  double yaw_rad = 0.0;             // body heading psi (ZYX yaw of R_WB)
  Vec3 v_WB_mps = Vec3::Zero();     // measured body velocity, world (x-y used)
  Vec2 v_des_B_mps = Vec2::Zero();  // commanded velocity, body frame (D 2.3)
  double yaw_rate_des_radps = 0.0;  // commanded yaw rate
  double ground_z_W_m = 0.0;        // ground height under the footholds
};

class FootstepPlanner {
 public:
  // `pose`: the nominal stance whose foot positions and base height (z0 of the capture
  // point) are used. Throws ConfigError for a config value out of range, naming it.
  FootstepPlanner(const RobotModel& params, ModePoseId pose, const FootstepConfig& config = {});

  void Plan(const GaitSchedule& schedule, const FootstepInput& in, FootstepPlan* out) const;

  // r(tau) above: displacement of the body origin in H after tau seconds at (v_d, w_d).
  static Vec2 BodyDisplacement(const Vec2& v_des, double yaw_rate, double tau_s);

  const FootstepConfig& config() const { return config_; }
  const Vec2& nominal_foot_B(int leg) const { return nominal_xy_B_[leg]; }

 private:
  FootstepConfig config_;
  std::array<Vec2, kNumLimbs> nominal_xy_B_{};
  double nominal_height_m_ = 0.0;
  double foot_radius_m_ = 0.0;
};

}  // namespace alphred
