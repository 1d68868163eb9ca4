// Can the manipulation pair clamp a box at all? The geometry of D 5.3 step 4 and D 5.4's
// "if the limbs go past 90 deg ... the robot will be unable to transfer the package": before
// any contact, the pick-up is refused when no joint configuration inside the robot's limits
// puts both pads flush on the box's side faces (D 5.2.1), with the box in front of the faced
// limb on the ground (the belly pick-up) and again on the back over the magnet (D 6.1).
//
// One pad (SolvePadContact), body frame B with z up (the body lying level on its casters):
// the tool servo keeps T's x pointing down (servo angle s = pi/2 - (q2 + q3): the pad's
// passive hinge axis vertical, D 5.1), so with the leg's heading psi = limb_angle + q1,
// e = (cos psi, sin psi, 0) and e_perp = z x e = T's y:
//   hinge   H = p_F + pad_up z + side (pad_face - pad_thickness) e_perp       (MJCF limb<i>_pad)
//   face    C = H + pad_thickness n_pad,   n_pad = side (cos phi e_perp + sin phi e)
// with p_F = h + rho e + z_F z the foot-sphere centre (h the hip, rho the signed horizontal
// reach of the leg plane, FootPositionLimb's rho) and phi the passive pad angle. For a contact
// point C with the face normal n (horizontal, pointing into the box): n_pad = n fixes phi; H
// follows; d = H_xy - h_xy = rho e + side a e_perp (a = pad_face - pad_thickness) gives
// |rho| = sqrt(|d|^2 - a^2) and psi = atan2(d) - atan2(side a, rho), two branches (rho > 0:
// the foot beyond the yaw axis; rho < 0: folded behind it). The hip pitch and knee then place
// the foot at (rho, z_F) in the leg plane (the planar two-link inverse, both knee branches).
// A branch is feasible when q1, q2, q3, s and phi all lie inside their ranges.
//
// Pure functions; no allocation, no exceptions.
#pragma once

#include <array>
#include <cstdint>

#include "core/types.h"
#include "model/robot_model.h"

namespace alphred::task {

enum class PadReach : std::uint8_t {
  kOk,
  kPadAngleLimit,   // the face is turned further from the leg's side than the passive pad turns
  kHipYawLimit,     // only a hip yaw outside its range points the pad at the face
  kOutOfReach,      // the foot point is beyond the leg (or inside its folded reach)
  kLegJointLimit,   // reachable only with the hip pitch or the knee outside its range
  kToolLimit,       // the servo cannot keep the pad's hinge vertical
  kInvalidInput,    // no tool on this limb, non-finite input, or a normal that is not horizontal
};
const char* ToString(PadReach reach);

struct PadSolution {
  PadReach status = PadReach::kInvalidInput;
  Vec3 q_rad = Vec3::Zero();    // hip yaw, hip pitch, knee (the feasible branch, else the closest)
  double tool_rad = 0.0;        // servo angle s
  double pad_rad = 0.0;         // passive pad angle phi
  Vec3 p_BF_m = Vec3::Zero();   // foot-sphere centre
  // The hip yaw the best branch needs, whatever its limit (diagnosis: how far past it).
  double hip_yaw_needed_rad = 0.0;
};

// Limb `limb`'s joint configuration that puts its pad's face centre at p_BC_m (B) flush on a
// face of unit horizontal normal n_B (pointing into the box). `yaw_limit_scale` widens (> 1)
// or narrows the hip-yaw range (1: the robot's), for the "what robot change fixes it" study.
PadSolution SolvePadContact(const RobotModel& model, int limb, const Vec3& p_BC_m, const Vec3& n_B,
                            double yaw_limit_scale = 1.0);

// How the lift (D 5.2.2) holds a pad, beyond SolvePadContact's default:
//   hinge_up     the servo turned by pi: T's x points up, the pad's hinge still vertical, its
//                centre pad_up below the foot (s = -pi/2 - (q2 + q3)). The box's level pitch
//                then needs s to follow the tibia's pitch q2 + q3 continuously from the
//                knee-up pose in front (q2 + q3 ~ 0.7) to the knee-down one over the back
//                (~ -3.6): s in [-2.3, 2.1], inside the servo's +-2.5 rad, where the default
//                (s = pi/2 - (q2 + q3)) would have to pass through pi.
//   knee_sign    +1 / -1: only that knee branch (q3 >= 0 / <= 0); 0 either, the first in range.
//   stretch      a foot point beyond the leg's reach gives the straight leg pointing at it
//                (q3 = 0) instead of kOutOfReach: the pad falls short along the leg, which is how
//                the lift passes from one knee branch to the other (D Fig. 5.5's stretch).
struct PadPose {
  bool hinge_up = false;
  int knee_sign = 0;
  bool stretch = false;
};
PadSolution SolvePadContact(const RobotModel& model, int limb, const Vec3& p_BC_m, const Vec3& n_B,
                            const PadPose& pose, double yaw_limit_scale = 1.0);

// 0 (kOk) to 6 (kInvalidInput): how far a failed reach is from feasible, to report the closest.
int ReachRank(PadReach reach);

// Both pads of the manipulation pair (model.roles.manipulation's order) on a box's two side
// faces, each at its face's centre: the box centred at c_B_m (B), its clamped faces across the
// unit horizontal u_B, width_m apart, each pad on the face on its hip's side, normal into the
// box. reach: the worse pad's status; yaw_needed_rad: the larger of the two.
struct PadPairSolution {
  PadReach reach = PadReach::kInvalidInput;
  double yaw_needed_rad = 0.0;
  std::array<PadSolution, 2> pads{};
};
PadPairSolution SolvePadPair(const RobotModel& model, const Vec3& c_B_m, const Vec3& u_B, double width_m,
                             const PadPose& pose = {}, double yaw_limit_scale = 1.0);

// Where the pick-up places the box (K: X along the faced limb's heading u, Y = z x X).
struct GraspStudy {
  double ground_z_B_m = -0.095;   // the support under the box, B (the caster pose: -base height)
  double top_z_B_m = 0.06;        // the body's top face (the magnet's site), B
  double magnet_radius_m = 0.08;  // the box centre within this of the site, horizontally
  double magnet_x_m = 0.0;        // the site along u from the body centre (robot.yaml extras.magnet)
  // The box's near face at least this far along u from the body centre: clear of the body
  // (radius 0.16 m) and of the faced limb's yaw link turned aside (to 0.245 m), with 1.5 cm.
  double near_face_min_m = 0.26;
  double front_max_m = 0.90;      // box centre along u from the body centre: the search's end
  double step_m = 0.005;
  double yaw_limit_scale = 1.0;
};

// The belly pick-up's study for `model`: the support (the ground) the caster pose's base height
// below B, the box onto the body's top face at the magnet's site (robot.yaml extras.magnet), the
// site's place along the faced limb's heading u; the defaults above where the robot has no magnet.
GraspStudy BellyGraspStudy(const RobotModel& model);

enum class GraspVerdict : std::uint8_t {
  kGraspable,        // a pad pose on both faces in front, and on the back
  kNoFrontGrasp,     // no distance in front where both pads reach the faces
  kNoBackPlacement,  // clamped in front, but the pads cannot hold it centred on the back
  kBlockedByFacedLimb,  // graspable, but wherever the pads reach it the box would stand on the faced foot
  kInvalidInput,
};
const char* ToString(GraspVerdict verdict);

struct GraspCheck {
  GraspVerdict verdict = GraspVerdict::kInvalidInput;
  PadReach front_reason = PadReach::kInvalidInput;   // the first limiting pad reach in front
  PadReach back_reason = PadReach::kInvalidInput;
  double front_d_min_m = 0.0, front_d_max_m = 0.0;   // the feasible centre distances (kGraspable)
  double back_x_m = 0.0;                             // the feasible centre along u on the back nearest the site
  double front_yaw_needed_rad = 0.0;   // smallest over d of the larger |q1| of the pair
  double back_yaw_needed_rad = 0.0;    // the same on the back
  // A literal for summary.json: why the pick-up is refused ("" when graspable).
  const char* reason = "";
};

// Box of full sizes size_m (length along X = u, width across the clamped faces, height),
// clamped at its faces' centres (the CoM assumed at the centre, D 5.2.3) by the robot's
// manipulation pair, the box in front on the support and then on the back.
GraspCheck CheckBellyGrasp(const RobotModel& model, const Vec3& size_m, const GraspStudy& study = {});

// D 5.3 step 1 leaves the approach to the robot: the box as given (pads on its width faces),
// else turned 90 deg about z (the robot faces its long side, the pads on its ends). `turned`
// says which; the reason of a refusal is the one as given.
struct GraspChoice {
  GraspCheck check;     // of the orientation taken (as given when neither is graspable)
  bool turned = false;  // the pads clamp the box's length faces (its ends)
};
GraspChoice ChooseBellyGrasp(const RobotModel& model, const Vec3& size_m, const GraspStudy& study = {});

// The same with the faced limb's foot where it stands. In this build the faced limb stays down,
// parked in front of the body, through the scan and the clamp (it folds out of the way only in
// the lift, task/lift_path.h; D Fig. 5.5 (a)'s tucked front leg before the pick is not built), so
// the box must stand beyond that foot: an orientation is taken only when at some centre d of its
// front window the near face clears the foot,
//   d_max - extent_u / 2 >= faced_foot_far_u_m,
// extent_u the box's extent along u (its length as given, its width turned) and
// faced_foot_far_u_m the foot's far edge along u from the body centre (the foot-sphere centre
// plus its radius). A box graspable in some orientation but clear in none is kBlockedByFacedLimb
// (the orientation reported: as given when it is graspable, else turned). With
// faced_foot_far_u_m = -infinity this is ChooseBellyGrasp above.
GraspChoice ChooseBellyGrasp(const RobotModel& model, const Vec3& size_m, const GraspStudy& study,
                             double faced_foot_far_u_m);

}  // namespace alphred::task
