// The belly lift's path onto the back (D 5.2.2, D 5.3, Fig. 5.5), in the package frame K
// (task/scan_geometry.h: X along the faced limb's heading u, Y = z x X, Z up from the support).
//
// The manipulation pair holds the box at its clamped faces' centres (the CoM assumed at the
// centre, D 5.2.3) in the lift's pad pose (PadPose: the servo turned by pi, the pad's hinge
// vertical) on one knee branch throughout, so the legs never pass through the straight leg
// while holding. The path of the pads' centres (X, Z):
//   0 clamp   1 lift-off (straight up, the pause of D 5.2.4)   2 away (up and out of the
//   faced limb's way, the box centred across between the hips)   -- the faced limb folds (its knee out of the box's way, below) --
//   3 over    (the box's near face past the folded leg, its bottom over it)
//   4 above   (over the back at the same height)   5 rest (on the back, over the magnet).
//
// Reading of D Fig. 5.5 taken ("lift the box away from the body first so the front leg can
// ... "): in this model the faced limb's parked leg stands in the box's way (its knee 0.22 m
// over the body's centre plane, 0.47 m out, inside the box's 31 cm across the heading), and a
// front leg stretched under the box cannot get there (its knee's circle about the hip-pitch
// axis, 0.57 m out, crosses any box the pads still reach). So once the box is lifted away the
// faced limb folds up (hip pitch up, knee shut) clear of the path and of the box's place on the
// back, and comes back down once the box is latched (docs/manipulation.md "The lift").
//
// Pure functions; no allocation, no exceptions.
#pragma once

#include <array>

#include "core/types.h"
#include "model/robot_model.h"
#include "task/clamp_force.h"
#include "task/grasp_feasibility.h"

namespace alphred::task {

struct LiftPathConfig {
  int knee_sign = -1;                  // the knee branch that reaches from the front over the back
  double lift_off_m = 0.03;            // 1: straight up off the support
  double away_dx_m = -0.015;           // 2: from the clamp point (toward the body)
  double away_dz_m = 0.10;             //    and up: the box's near face clear of the faced knee
  // The faced limb folded: femur up at the hip pitch's range (+-1.606 rad), knee shut near its
  // +-2.967: the foot 6 cm ahead of the pitch axis, the knee 0.30 m up.
  Vec3 tuck_q_rad{0.0, -1.60, 2.95};
  double clearance_m = 0.01;           // the box from the folded leg's capsules, along X
  double over_clearance_m = 0.012;     // and over it
  double femur_radius_m = 0.025;       // robots/generate.py: the femur capsule, the foot sphere
  double foot_radius_m = 0.02;
  double back_press_m = 0.005;         // 5: the rest target this far into the top face
  double sample_m = 0.005;             // every leg of the path checked this often
};

struct LiftWaypoint {
  double x_m = 0.0, z_m = 0.0;   // the pads' centres, K
  double shift = 0.0;            // the box centred between the hips: 0 in front, 1 from `away` on
};

// The folded faced limb as the box must clear it, K: its capsules' extent along X and their top.
struct TuckedLeg {
  double x_min_m = 0.0, x_max_m = 0.0, top_z_m = 0.0;
};

struct LiftPlan {
  bool ok = false;
  const char* reason = "";
  static constexpr int kWaypoints = 6;
  std::array<LiftWaypoint, kWaypoints> w{};
  TuckedLeg tucked;
  // The box centred between the hips over the leg to `away` (the pads reach the back only
  // narrowly, GraspFeasibilityLift: a box held 3.5 mm off centre needs one pad as far in as a
  // box 7 mm narrower). Centred in B: the body's roll on the casters (0.02 rad) moves B's centre
  // line across K by 1 cm at the path's top. Centre Y at height z: centre_y0_m + dy_dz z.
  double box_y_m = 0.0;           // the box's centre Y as clamped
  double centre_y0_m = 0.0, centre_dy_dz = 0.0;
  double fail_x_m = 0.0, fail_z_m = 0.0;   // the first sample out of the pads' reach (!ok)
};

// What the planner needs of the pick (all in K but the frame itself).
struct LiftScene {
  Mat3 R_KB = Mat3::Identity();   // K from B
  Vec3 p_BK_m = Vec3::Zero();     // K's origin in B
  std::array<int, 2> limbs{};     // the manipulation pair: side 0 at +Y of K
  std::array<double, 2> face_y_m{};   // the faces' Y in K as the pads hold them
  Vec3 size_K_m = Vec3::Zero();   // the box along X, Y, Z of K
  double clamp_x_m = 0.0;         // the pads' centres at the clamp
  double clamp_z_m = 0.0;
  double centre_dx_m = 0.0;       // the box's centre X less the pads' (their offset along the face)
  Vec3 magnet_K_m = Vec3::Zero(); // the magnet's site (top face), K
  double magnet_radius_m = 0.0;
};

// Side `side`'s joints holding its pad's face centre at (x, y_face, z) of K flush on the face
// of normal -+Y (into the box), and the pad's clamp geometry there (D (5.1)'s L and alpha).
bool LiftPadJoints(const RobotModel& model, const LiftScene& scene, int side, double x_m, double z_m,
                   double y_face_m, int knee_sign, Vec3* q_rad, double* tool_rad, ClampGeometry* g);

// The faces' Y of side `side` at a point of the path (its shift fraction, its height).
inline double FaceY(const LiftScene& scene, const LiftPlan& plan, int side, double shift, double z_m) {
  return scene.face_y_m[side] + shift * (plan.centre_y0_m + plan.centre_dy_dz * z_m - plan.box_y_m);
}

// The folded faced limb's capsules in K (robot model kinematics at config.tuck_q_rad).
TuckedLeg TuckedFacedLeg(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config);

// The path above, every sample every config.sample_m inside the pads' reach on the chosen
// knee branch (joint ranges, servo, passive pad), the box clear of the folded leg by
// construction, its centre on the back within the magnet's radius of the site.
LiftPlan PlanLift(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config = {});

// The drop-off re-aimed (D 5.3 in reverse): the path's ground end (0 clamp, 1 lift-off) moved by
// dx_m along X, `away` and above unchanged; true with *plan changed when the moved waypoints and
// the legs 2 -> 1 -> 0 lie inside the pads' reach (sampled as PlanLift), else false with *plan
// untouched.
bool ShiftSetDown(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config, double dx_m,
                  LiftPlan* plan);

}  // namespace alphred::task
