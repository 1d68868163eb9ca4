// The clamping force of one gripper pad from its hip-yaw torque, D (5.1), and its inverse, the
// yaw torque limit that yields a wanted clamping force (D 5.2.2: "set via (5.1)").
//
// Geometry (body frame B, docs/manipulation_estimators.md "Clamp force"): the hip-yaw axis of
// limb i is the line through h_i (LegKinematics::p_BH) along a = R_BL z = z_B; P is the pad's
// contact point and n the unit face normal pointing from the pad into the box (the direction
// the pad presses). With r = P - h_i and its part normal to the axis r_perp = r - (r.a) a:
//   L = |r_perp|                       horizontal distance from the yaw axis to the pad (D 5.2.1)
//   t = a x r_perp / L                 direction P moves per unit positive yaw rate (dP = L t dq1)
//   cos(alpha) = |t . n|               alpha: angle between the lever's force and the normal
//   s = sign(t . n)                    sign of the yaw torque that presses the pad into the box
//
// Two readings of (5.1) (ClampForceModel), both exact for their contact model and equal to
// first order in alpha (1/cos(a) = cos(a) (1 + tan^2 a)):
//   kLeverProjection  F = |tau| cos(alpha) / L    D (5.1) as printed: the lever's force |tau|/L
//                     along t, of which the face takes the normal part (the pad sticks; the
//                     tangential part |tau| sin(alpha) / L is friction on the face);
//   kNormalContact    F = |tau| / (L cos(alpha))  virtual work F n.dP = tau dq1 when the pad
//                     pushes only along n (the tangential part is carried by the limb's other
//                     joints, as in a symmetric two-pad clamp where the pads' tangential
//                     forces cannot cancel and so must vanish).
// The inverses: tau_max = F L / cos(alpha) (D 5.2.2's reading of "set via (5.1)"), or
// tau_max = F L cos(alpha). Near alpha = 90 deg the yaw torque no longer presses on the face
// (the lever points along the normal, D 5.4's "limbs past 90 deg"): ClampStatus says so.
//
// Fixed-size types only: no allocation, no exceptions.
#pragma once

#include <numbers>

#include "core/types.h"
#include "model/leg_kinematics.h"

namespace alphred::task {

enum class ClampForceModel { kLeverProjection, kNormalContact };
const char* ToString(ClampForceModel model);   // "lever_projection", "normal_contact"

enum class ClampStatus {
  kOk,
  kAlphaTooLarge,   // alpha above ClampLimits::max_alpha_rad: the yaw torque barely presses
  kPadOnYawAxis,    // L below ClampLimits::min_lever_m: no lever
  kInvalidInput,    // non-finite input or a normal that is not a unit vector
};
const char* ToString(ClampStatus status);

struct ClampLimits {
  // Above 80 deg, cos(alpha) < 0.17: a 1 deg error in alpha changes F by 10 % or more.
  double max_alpha_rad = 80.0 * std::numbers::pi / 180.0;
  double min_lever_m = 0.01;
};

struct ClampGeometry {
  ClampStatus status = ClampStatus::kInvalidInput;
  double lever_m = 0.0;       // L, m
  double alpha_rad = 0.0;     // in [0, pi/2]
  double cos_alpha = 0.0;     // |t . n|
  double press_sign = 1.0;    // s: sign of the yaw torque that presses into the face
  Vec3 t_B = Vec3::Zero();    // unit direction of the pad's motion per positive yaw rate
};

// L, alpha, t and s for limb `limb`'s pad at p_BP (m, body frame) against a face of unit
// normal n_B (pointing into the box, body frame).
ClampGeometry ComputeClampGeometry(const LegKinematics& kin, int limb, const Vec3& p_BP, const Vec3& n_B,
                                   const ClampLimits& limits = {});

struct ClampResult {
  ClampStatus status = ClampStatus::kInvalidInput;
  double value = 0.0;   // F (N, >= 0) or the torque limit |tau| (N m, >= 0); 0 unless kOk
};

// D (5.1): the clamping force F (N) of a yaw torque tau (N m); |tau| is used (the caller
// presses with sign press_sign).
ClampResult ClampForce(const ClampGeometry& g, double tau_yaw_nm, ClampForceModel model);
// Its inverse (D 5.2.2): the yaw torque magnitude (N m) that gives clamping force F (N >= 0).
ClampResult YawTorqueForClampForce(const ClampGeometry& g, double force_n, ClampForceModel model);

}  // namespace alphred::task
