// The robot description: everything in robots/<name>/robot.yaml (written by
// robots/generate.py), loaded once (LoadRobotModel) and shared by const reference; every
// module asks it for the robot's facts, by limb role where a limb matters (docs/robot.md
// "The description the code reads"). SI units throughout; names carry frames
// (docs/notation.md):
//   B    body frame: x forward, z up, origin on the plane of the hip-yaw axes;
//   L_i  limb frame of limb i (0..3 in code, limb1..limb4 in files): B rotated by
//        limb_angle_rad about z, origin at hip_pos_B_m (on the hip-yaw axis).
// Also the knee's belt transmission (D 2) and the BEAR torque-speed limit (D 2.2).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "core/types.h"
#include "model/leg_kinematics.h"
#include "model/robot_parts.h"

namespace alphred {

// The robot's nominal stances (robot.yaml `modes:`), named in code by this enum: the mode
// reaches every module as a value, never as a name (strings only in robot.yaml and output).
enum class ModePoseId : std::uint8_t { kOmni, kDynamic, kTripod, kBiped, kCaster };
inline constexpr int kNumModePoses = 5;
// The poses' keys in robot.yaml, in ModePoseId order (the order of RobotModel::modes).
inline constexpr std::array<const char*, kNumModePoses> kModePoseNames = {
    "omni", "dynamic", "tripod", "biped", "caster"};
inline constexpr std::array<ModePoseId, kNumModePoses> kModePoseIds = {
    ModePoseId::kOmni, ModePoseId::kDynamic, ModePoseId::kTripod, ModePoseId::kBiped, ModePoseId::kCaster};
inline const char* ToString(ModePoseId pose) { return kModePoseNames[static_cast<int>(pose)]; }

// Read-only by convention: LoadRobotModel is its one builder, and kinematics() is built from
// the fields it loaded (a copy edited afterwards would disagree with its own kinematics).
struct RobotModel {
  std::string name;
  std::string robot_dir;          // folder holding robot.yaml, as given to LoadRobotModel
  std::string mjcf_path;          // absolute path of the MJCF model
  double total_mass_kg = 0.0;     // whole robot (D Table 4.1: 17.55 kg for alphred2)
  double body_mass_kg = 0.0;      // derived: total minus four limbs (links and their wings) and the caster balls
  Vec3 nominal_inertia_kgm2 = Vec3::Zero();  // D (4.63): whole robot, dynamic pose, about CoM
  double body_yaw_inertia_kgm2 = 0.0;        // body alone, about its z axis (D 4.3.5)
  double physics_dt_s = 0.0;

  std::array<LimbGeometry, kNumLimbs> limbs{};
  LimbRoles roles;                      // limbs by role, and the modes' limb pairs
  LinkLengths link_lengths;
  double foot_radius_m = 0.0;
  LinkInertia yaw_link, femur, tibia;   // tibia includes the foot (D 4.3.6.3)
  double joint_armature_kgm2 = 0.0;     // reflected rotor inertia, added to diag(H)
  double joint_damping_nms = 0.0;
  JointLimits joint_limits;
  Transmission transmission = Transmission::kBeltKnee;
  ActuatorParams actuator;
  double contact_threshold_n = 0.0;     // foot switch activation force (D 4.3.5)
  std::array<ModePose, kNumModePoses> modes{};   // in ModePoseId order
  MpcWeights mpc_weights;               // the robot's MPC tuning (D Table 4.1 for ALPHRED-2)

  // The nominal stance `pose`; ALPHRED_CHECK on the range. No string, no allocation.
  const ModePose& mode_pose(ModePoseId pose) const;

  // The legs' kinematics, of the kind robot.yaml's `leg_kinematics` names.
  const LegKinematics& kinematics() const {
    return std::visit([](const auto& k) -> const LegKinematics& { return k; }, kinematics_);
  }
  LegKinematicsKind kinematics_kind() const { return static_cast<LegKinematicsKind>(kinematics_.index()); }

  // The optional extras: nullptr when the robot has none.
  const Wings* wings() const { return wings_ ? &*wings_ : nullptr; }
  const Casters* casters() const { return casters_ ? &*casters_ : nullptr; }
  const IrSensors* ir_sensors() const { return ir_sensors_ ? &*ir_sensors_ : nullptr; }
  const ManipulationTools* tools() const { return tools_ ? &*tools_ : nullptr; }
  const Magnet* magnet() const { return magnet_ ? &*magnet_ : nullptr; }

  // The knee transmission of D 2 (Transmission): motor angles theta = T q, joint torques
  // tau_joint = T^T tau_motor (the belt-knee formulas below, or the identity).
  Vec3 JointToMotorAngles(const Vec3& q_rad) const;
  Vec3 MotorToJointTorques(const Vec3& tau_motor_nm) const;
  Vec3 JointToMotorTorques(const Vec3& tau_joint_nm) const;

 private:
  friend RobotModel LoadRobotModel(const std::string& robot_dir);
  // Alternatives in LegKinematicsKind order. Built by the loader from the fields above.
  std::variant<HipYawLegKinematics> kinematics_{
      HipYawLegKinematics(LinkLengths{}, std::array<LimbGeometry, kNumLimbs>{}, JointLimits{})};
  std::optional<Wings> wings_;
  std::optional<Casters> casters_;
  std::optional<IrSensors> ir_sensors_;
  std::optional<ManipulationTools> tools_;
  std::optional<Magnet> magnet_;
};

// Reads robot_dir/robot.yaml strictly: a missing or unknown key, a wrong type or an
// out-of-range value throws ConfigError naming the file and the dotted key.
RobotModel LoadRobotModel(const std::string& robot_dir);

// Knee belt transmission (Transmission::kBeltKnee, D 2): motor angles theta = T q with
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
