// The package's mass from the two gripper limbs held still just after lift-off (D 5.2.4: "from
// this static position the mass of the package can be estimated from the geometry of the pose
// and the commanded torque at the hip pitch actuator"; D gives no formula). Derivation in
// docs/manipulation_estimators.md "Mass".
//
// Model: each gripper limb i (body at rest, gravity g_B in the body frame) holds the box at its
// pad point P_i. The box presses on pad i with f_i = w_i m g_B - F n_i: a share w_i of its
// weight and the clamp reaction (n_i the face normal into the box, F the clamping force, the
// same on both pads since the two cancel), w_1 = 1/2 + s, w_2 = 1/2 - s (s = 0: the CoM midway
// between the pads). Statics of the limb (D (4.6) with qd = qdd = 0):
//   tau_i = G_i(q_i) - J_i^T f_i   =>   dtau_i := tau_i - G_i(q_i) = -w_i m J_i^T g_B + F J_i^T n_i
// with J_i = dP_i/dq_i the pad point's body-frame Jacobian and G_i the limb's own gravity
// torques (model/leg_dynamics.h), joint side.
//
// (a) HipPitchMassEstimate: the hip-pitch rows only (D's "torque at the hip pitch actuator"),
//     F known (from the yaw torque by D (5.1), task/clamp_force.h), s = 0: one unknown over two
//     equations, least squares:
//         m = 2 sum_i a_i (F c_i - dtau_i,pitch) / sum_i a_i^2,   a_i = (J_i^T g_B)_pitch,
//                                                                  c_i = (J_i^T n_i)_pitch.
// (b) LeastSquaresMassEstimate: all six joint torques, unknowns theta = (m, m s, F) (or (m, F)
//     with s = 0), linear:   dtau_1 = -(m/2 + m s) J_1^T g_B + F J_1^T n_1,
//                            dtau_2 = -(m/2 - m s) J_2^T g_B + F J_2^T n_2,
//     solved by the normal equations; the residual says how well the static model fits.
// Fixed-size: no allocation, no exceptions.
#pragma once

#include <array>

#include "core/types.h"
#include "model/leg_dynamics.h"

namespace alphred::task {

// One gripper limb in the pause.
struct GripperLimbSample {
  int limb = -1;
  Vec3 q_rad = Vec3::Zero();           // joint angles (hip yaw, hip pitch, knee)
  Vec3 tau_nm = Vec3::Zero();          // joint-side torques (MotorToJointTorques of the motors')
  Mat3 J_BP = Mat3::Zero();            // d p_BP / dq of the pad point, body frame (m/rad)
  Vec3 n_B = Vec3::Zero();             // unit face normal into the box, body frame
};

enum class MassEstimateStatus {
  kOk,
  kDegeneratePose,   // the weight has (almost) no moment about the joints used: m unobservable
  kInvalidInput,     // non-finite numbers or a limb index out of range
};
const char* ToString(MassEstimateStatus status);

struct MassEstimate {
  MassEstimateStatus status = MassEstimateStatus::kInvalidInput;
  double mass_kg = 0.0;
  double clamp_force_n = 0.0;     // F: the input of (a), estimated by (b)
  double weight_split = 0.0;      // s (0 unless estimated by (b))
  double residual_rms_nm = 0.0;   // RMS of the torque rows used, after the fit
};

// (a). g_B: gravity in the body frame (m/s^2, GravityInBody); clamp_force_n: F.
MassEstimate HipPitchMassEstimate(const LegDynamics& dynamics, const std::array<GripperLimbSample, 2>& limbs,
                                  const Vec3& g_B, double clamp_force_n);

// (b). estimate_split: also fit s (the CoM off the pads' midpoint).
MassEstimate LeastSquaresMassEstimate(const LegDynamics& dynamics, const std::array<GripperLimbSample, 2>& limbs,
                                      const Vec3& g_B, bool estimate_split);

}  // namespace alphred::task
