// The parts of a robot description (robot_model.h), as plain immutable values: limbs with
// their roles, link geometry and inertias, joint and actuator limits, mode poses, the MPC
// tuning, and the optional extras (wings, casters, manipulation tools, IR sensors, magnet). SI units; names carry frames
// (docs/notation.md).
#pragma once

#include <array>
#include <string>

#include "core/types.h"

namespace alphred {

// Inertial parameters of one rigid link in its own frame (x along the link, joint at the
// origin): mass, centre of mass, and the principal moments about the CoM along the link
// frame's axes (the MJCF <inertial> has no rotation).
struct LinkInertia {
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();
  Vec3 inertia_kgm2 = Vec3::Zero();   // diagonal (Ixx, Iyy, Izz) about the CoM
};

// Which corner of the body a limb serves in the default heading (B's x forward, y left).
// Generic code asks for a role, never for "limb 1" (STYLE 17).
enum class LimbRole { kFrontLeft, kFrontRight, kHindLeft, kHindRight };
inline constexpr int kNumLimbRoles = 4;
// "front_left", "front_right", "hind_left", "hind_right" (the robot.yaml spelling).
const char* ToString(LimbRole role);
inline bool IsFront(LimbRole r) { return r == LimbRole::kFrontLeft || r == LimbRole::kFrontRight; }
inline bool IsLeft(LimbRole r) { return r == LimbRole::kFrontLeft || r == LimbRole::kHindLeft; }

using LimbPair = std::array<int, 2>;   // two limb indices

// The limbs by role, and the pairs the modes use (robot.yaml `limbs[].role`, `limb_pairs`).
struct LimbRoles {
  std::array<int, kNumLimbRoles> limb_of_role{-1, -1, -1, -1};   // indexed by LimbRole
  std::array<LimbRole, kNumLimbs> role_of_limb{};
  LimbPair biped_stance{-1, -1};    // the two feet a biped stance stands on (D 5.1)
  LimbPair manipulation{-1, -1};    // the two limbs that carry a package (D 5)

  int Limb(LimbRole role) const { return limb_of_role[static_cast<int>(role)]; }
  LimbRole Role(int limb) const { return role_of_limb[limb]; }
  // The diagonals that trot together: {front-left, hind-right}, {front-right, hind-left}.
  std::array<LimbPair, 2> TrotPairs() const {
    return {LimbPair{Limb(LimbRole::kFrontLeft), Limb(LimbRole::kHindRight)},
            LimbPair{Limb(LimbRole::kFrontRight), Limb(LimbRole::kHindLeft)}};
  }
};

struct LimbGeometry {
  std::string name;                     // "limb1".."limb4", the MJCF name prefix
  Vec3 hip_pos_B_m = Vec3::Zero();      // hip-yaw axis origin in B
  double limb_angle_rad = 0.0;          // R_BL = Rz(limb_angle_rad)
};

// Link lengths l0 (hip-yaw axis to hip-pitch axis), l1 (femur, hip pitch to knee) and
// l2 (tibia, knee to foot-sphere centre), metres.
struct LinkLengths {
  double yaw_to_pitch_m = 0.0;
  double femur_m = 0.0;
  double tibia_m = 0.0;
};

// Closed joint ranges [lo, hi], radians (D Table 2.1, D Fig. 2.2).
struct JointRange {
  double lo_rad = 0.0;
  double hi_rad = 0.0;
  double Clamp(double q) const { return q < lo_rad ? lo_rad : (q > hi_rad ? hi_rad : q); }
  bool Contains(double q) const { return q >= lo_rad && q <= hi_rad; }
};

struct JointLimits {
  JointRange hip_yaw, hip_pitch, knee;
  // Range of joint j of a limb (0 hip yaw, 1 hip pitch, 2 knee).
  const JointRange& Limb(int j) const { return j == 0 ? hip_yaw : (j == 1 ? hip_pitch : knee); }
};

// One BEAR module at its 10:1 output (D 2.2). Torques at the module output, N m; speeds
// at the output, rad/s. Chosen, representative values (D's spec table is not in the text).
struct ActuatorParams {
  double gear_ratio = 10.0;
  double peak_torque_nm = 0.0;
  double continuous_torque_nm = 0.0;
  double full_torque_speed_radps = 0.0;   // peak torque is available up to this speed
  double no_load_speed_radps = 0.0;       // motoring torque reaches 0 here
};

// Nominal stance of one locomotion mode of D 2.1.
struct ModePose {
  std::string name;                        // omni | dynamic | tripod | biped | caster
  double base_height_m = 0.0;              // body origin above flat ground
  std::array<bool, kNumLimbs> stance{};    // true: the foot is on the ground
  LimbArray3 foot_pos_B_m = ZeroLimbArray3();               // foot-sphere centres p_BF in B
};

// The convex MPC's state weight diagonal L and force weight alpha of D (4.57), in the state
// order [Theta, p, omega, v, g] (the gravity state is constant and carries no weight). The
// robot's tuning (D Table 4.1 for ALPHRED-2) is robot.yaml's `mpc_weights`; a scenario may
// override each entry. Dimensionless multipliers of squared errors in the state's own units.
struct MpcWeights {
  Vec3 theta = Vec3::Zero();      // roll, pitch, yaw (rad^-2)
  Vec3 position = Vec3::Zero();   // x, y, z (m^-2); a large z tracks the height hard
  Vec3 omega = Vec3::Zero();      // world angular rate (rad/s)^-2
  Vec3 velocity = Vec3::Zero();   // world linear velocity (m/s)^-2
  // alpha: P = alpha I, N^-2. Tiny: it only regularizes the force distribution (the QP's
  // Hessian in u must be positive definite); raise it to spread forces more evenly across
  // feet at the price of tracking.
  double force = 0.0;
};

// Knee transmission: how the three modules of a limb drive its joints. kBeltKnee is
// ALPHRED-2's (D 2): the knee module sits on the yaw link and turns the tibia's absolute
// pitch q2 + q3 through a belt (robot_model.h's JointToMotorAngles etc.); kDirect: one
// module on each joint.
enum class Transmission { kBeltKnee, kDirect };
const char* ToString(Transmission t);   // "belt_knee", "direct"

// ---------------------------------------------------------------- optional extras
// Code asks the model for them (RobotModel::wings() etc.): nullptr when the robot has none.

// Two wings per foot on the foot's extra degree of freedom of the biped stance pair (D 2,
// D 5.1; the manipulation pair carries tools instead, D 5): wing a turned by +w about the
// tibia's z, wing b by -w, 0 stowed along the tibia. Each wing is a capsule of radius_m whose
// axis runs from inner_m to length_m - radius_m along -x of its frame (at the foot centre).
// Deployed (w = deployed_rad) the two lie along the hip-pitch axis, so the foot acts as a bar
// of 2 length_m end to end (D 5.1: 24.5 cm) whose line contact ends are ContactHalfSpan()
// either side of the foot centre, radius_m below it: with radius_m the foot's radius, the
// bar's lower edge is the sole's height at any rotation about the bar.
struct Wings {
  LinkInertia link;            // each wing; frame at the foot centre
  std::array<bool, kNumLimbs> on_limb{};   // robot.yaml `limbs` (roles)
  double length_m = 0.0;       // foot centre to a wing's tip
  double radius_m = 0.0;       // of the capsule
  double inner_m = 0.0;        // foot centre to where the capsule starts
  JointRange range;            // of w, radians
  double deployed_rad = 0.0;   // w with the wings down (a bar across the leg's plane)
  double torque_nm = 0.0;      // position servo's force limit

  bool On(int limb) const { return on_limb[limb]; }
  // Half the distance between the bar's two extreme ground contacts, metres.
  double ContactHalfSpan() const { return length_m - radius_m; }
};

// Passive ball casters under the belly (D 2.1): MJCF bodies and geoms named
// `<geom_prefix>1..count`, balls on ball joints, on a ring about the body's z axis under the
// belly, rolling with resistance F = rolling_resistance * N (MuJoCo rolling friction
// rolling_resistance * radius_m, robots/generate.py).
struct Casters {
  int count = 0;
  double radius_m = 0.0;
  std::string geom_prefix;
  double ring_radius_m = 0.0;         // ball centres' distance from the body's z axis
  double ball_mass_kg = 0.0;          // each ball (part of total_mass_kg)
  double rolling_resistance = 0.0;    // c_rr, dimensionless
};

// The manipulation end-effectors (D 5.1, Fig. 5.2) on the feet of LimbRoles::manipulation:
// the foot's extra actuated degree of freedom, a servo hinge at the foot centre about the
// tibia's y axis (the hip-pitch axis: it sets a clamped box's pitch), carrying the tool frame
// T (the tibia's axes at angle 0, origin at the foot centre). On it a circular pad on a passive
// hinge about T's x (perpendicular to the servo's axis, so the pad lies flush on a box face the
// leg meets at a hip-yaw angle alpha, D (5.1)), a smooth hook opposite, and the IR sensor
// (IrSensors). The pad sits on side pad_side (+1: +y of T) of its limb, the side that faces the
// pair's other limb when both hip yaws turn the limbs towards faced_limb (D 5.3). The tool's and
// pad's mass is part of `RobotModel::tibia` (D's "foot included" 0.495 kg) with their joint CoM
// on the servo's axis: the limb's mass properties are the tibia link's at tool angle 0, and
// its CoM does not move with the tool angle. MJCF: bodies `<limb>_tool` and `<limb>_pad`,
// joints and actuator of those names, geoms `<limb>_pad`, `<limb>_hook_arm`, `<limb>_hook`.
struct ManipulationTools {
  std::array<bool, kNumLimbs> on_limb{};
  std::array<double, kNumLimbs> pad_side{};   // +1 or -1 on a tool limb, 0 elsewhere
  int faced_limb = -1;                        // the limb that faces the box
  JointRange range;                           // servo angle, rad; 0: T along the tibia's axes
  double torque_nm = 0.0;                     // the servo's force limit
  double mass_kg = 0.0;                       // tool and pad together
  double pad_radius_m = 0.0;
  double pad_thickness_m = 0.0;
  double pad_up_m = 0.0;                      // pad centre up the tibia from the foot centre (-x of T)
  double pad_face_m = 0.0;                    // foot centre to the pad's contact face, along pad_side y
  JointRange pad_range;                       // passive pad yaw about T's x, rad
  double hook_out_m = 0.0;                    // the hook's arm reaches this far along -pad_side y
  double hook_finger_m = 0.0;                 // its finger this far up the tibia (-x of T)
  double hook_radius_m = 0.0;

  bool On(int limb) const { return on_limb[limb]; }
  // Centre of the pad's contact face in T, metres (pad at rest, passive angle 0).
  Vec3 PadFaceCentreT(int limb) const { return Vec3(-pad_up_m, pad_side[limb] * pad_face_m, 0.0); }
};

// The Sharp GP2Y0A21YK infrared range sensor on each manipulation end-effector (D 5.1),
// MJCF site `<limb>_ir` on the tool body: its ray runs along the site's z, T's pad_side y
// (the pad's outward normal), from recess_m behind the pad's face and offset_z_m along T's z so
// it passes beside the pad, the foot and the tibia. The datasheet's range window and its
// measurement period (38.3 ms, ~26 Hz); the sensor model is src/sim/ir_range_sensor.h.
struct IrSensors {
  std::array<bool, kNumLimbs> on_limb{};
  double recess_m = 0.0;       // ray origin behind the pad's face, along the ray
  double offset_z_m = 0.0;     // ray origin along T's z
  double min_range_m = 0.0;    // 0.10 m
  double max_range_m = 0.0;    // 0.80 m
  double period_s = 0.0;       // one new reading per period, held in between

  bool On(int limb) const { return on_limb[limb]; }
  // Ray origin in T of a limb with pad side `pad_side`, metres; the ray points along pad_side y.
  Vec3 OriginT(double pad_side, double pad_face_m) const {
    return Vec3(0.0, -pad_side * (recess_m - pad_face_m), offset_z_m);
  }
};

// The magnet latch on the back (D 6.1: magnets in the package and on the robot's top), MJCF
// site `magnet` on the body's top face: a package whose bottom lies within latch_tolerance_m of
// the face and whose centre lies within radius_m of the site (horizontally, in B) is held when
// the command asks (hal::JointCommand::magnet_on); released when it stops asking.
struct Magnet {
  Vec3 pos_B_m = Vec3::Zero();
  double radius_m = 0.0;
  double latch_tolerance_m = 0.0;
};

}  // namespace alphred
