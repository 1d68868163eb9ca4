// Robot parameters: everything in robots/<name>/robot.yaml (written by robots/generate.py), as
// typed, immutable values. SI units throughout; names carry frames (docs/notation.md):
//   B    body frame: x forward, z up, origin on the plane of the hip-yaw axes;
//   L_i  limb frame of limb i (0..3 in code, limb1..limb4 in files): B rotated by
//        limb_angle_rad about z, origin at hip_pos_B_m (on the hip-yaw axis).
// Also the knee's belt transmission (D 2) and the BEAR torque-speed limit (D 2.2).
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
  JointRange hip_yaw, hip_pitch, knee, wing;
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
  double wing_torque_nm = 0.0;
};

// Nominal stance of one locomotion mode of D 2.1.
struct ModePose {
  std::string name;                        // omni | dynamic | tripod | biped | caster
  double base_height_m = 0.0;              // body origin above flat ground
  std::array<bool, kNumLimbs> stance{};    // true: the foot is on the ground
  LimbArray3 foot_pos_B_m{};               // foot-sphere centres p_BF in B
};

inline constexpr int kNumModePoses = 5;
// Order of RobotModel::modes and of ModePoseByIndex().
inline constexpr std::array<const char*, kNumModePoses> kModePoseNames = {
    "omni", "dynamic", "tripod", "biped", "caster"};

struct RobotModel {
  std::string name;
  std::string robot_dir;          // folder holding robot.yaml, as given to LoadRobotModel
  std::string mjcf_path;          // absolute path of the MJCF model
  double total_mass_kg = 0.0;     // whole robot (D Table 4.1: 17.55 kg for alphred2)
  double body_mass_kg = 0.0;      // derived: total minus four limbs (links and two wings each)
  Vec3 nominal_inertia_kgm2 = Vec3::Zero();  // D (4.63): whole robot, dynamic pose, about CoM
  double body_yaw_inertia_kgm2 = 0.0;        // body alone, about its z axis (D 4.3.5)
  double physics_dt_s = 0.0;

  std::array<LimbGeometry, kNumLimbs> limbs{};
  LinkLengths link_lengths;
  double foot_radius_m = 0.0;
  LinkInertia yaw_link, femur, tibia;   // tibia includes the foot (D 4.3.6.3)
  LinkInertia wing;                     // each of the two wings; frame at the foot centre
  double wing_length_m = 0.0;
  double joint_armature_kgm2 = 0.0;     // reflected rotor inertia, added to diag(H)
  double joint_damping_nms = 0.0;
  JointLimits joint_limits;
  ActuatorParams actuator;
  double contact_threshold_n = 0.0;     // foot switch activation force (D 4.3.5)
  std::array<ModePose, kNumModePoses> modes{};   // in kModePoseNames order

  // The pose of the mode named `mode` (one of kModePoseNames); throws ConfigError otherwise.
  const ModePose& ModePoseByName(const std::string& mode) const;
  // The pose at `index` 0..4 in kModePoseNames order; ALPHRED_CHECK on the range.
  const ModePose& ModePoseByIndex(int index) const;
};

// Reads robot_dir/robot.yaml strictly: a missing or unknown key, a wrong type or an
// out-of-range value throws ConfigError naming the file and the dotted key.
RobotModel LoadRobotModel(const std::string& robot_dir);

// Knee belt transmission (D 2): motor angles theta = T q with
//   T = [[1,0,0],[0,1,0],[0,1,1]]   (hip yaw, hip pitch, knee motor = q2 + q3),
// so by power balance tau_joint = T^T tau_motor. Velocities map like angles.
Mat3 MotorTransmission();
Vec3 JointToMotorAngles(const Vec3& q_rad);          // theta = T q
Vec3 MotorToJointAngles(const Vec3& theta_rad);      // q = T^{-1} theta
Vec3 MotorToJointTorques(const Vec3& tau_motor_nm);  // tau_joint = T^T tau_motor
Vec3 JointToMotorTorques(const Vec3& tau_joint_nm);  // tau_motor = T^{-T} tau_joint

// Torque magnitude limit of one BEAR module at output speed `speed_radps` for a torque of
// sign `torque_sign` (only its sign is used):
//   |speed| <= w_full:                       peak;
//   motoring (torque_sign * speed > 0):      peak * (w_nl - |speed|) / (w_nl - w_full), >= 0;
//   braking (torque_sign * speed < 0):       peak (the back-EMF helps).
// torque_sign == 0 is treated as motoring, the conservative choice.
double ActuatorTorqueLimit(const ActuatorParams& actuator, double speed_radps, double torque_sign);

}  // namespace alphred
