#include "model/robot_model.h"

#include <cmath>
#include <filesystem>

#include "core/check.h"
#include "core/config_error.h"
#include "core/yaml_reader.h"

namespace alphred {
namespace {

Vec3 ReadVec3(const YamlMap& map, const std::string& key) {
  const std::vector<double> v = map.DoubleList(key, 3);
  return Vec3(v[0], v[1], v[2]);
}

LinkInertia ReadLink(const YamlMap& map) {
  LinkInertia link;
  link.mass_kg = map.RequiredDouble("mass_kg");
  map.CheckPositive("mass_kg", link.mass_kg);
  link.com_m = ReadVec3(map, "com_m");
  link.inertia_kgm2 = ReadVec3(map, "inertia_kgm2");
  const Vec3& I = link.inertia_kgm2;
  for (int k = 0; k < 3; ++k) {
    map.CheckPositive("inertia_kgm2", I[k]);
    // Principal moments of a real body obey the triangle inequality (MuJoCo rejects others).
    if (I[k] > I[(k + 1) % 3] + I[(k + 2) % 3] + 1e-12)
      map.Fail("inertia_kgm2", "violates the triangle inequality of principal moments");
  }
  return link;
}

JointRange ReadRange(const YamlMap& map, const std::string& key) {
  const std::vector<double> v = map.DoubleList(key, 2);
  if (!(v[0] < v[1])) map.Fail(key, "expected [lo, hi] with lo < hi");
  return JointRange{v[0], v[1]};
}

double Positive(const YamlMap& map, const std::string& key) {
  const double v = map.RequiredDouble(key);
  map.CheckPositive(key, v);
  return v;
}

ModePose ReadMode(const YamlMap& map, const std::string& name) {
  ModePose pose;
  pose.name = name;
  pose.base_height_m = Positive(map, "base_height_m");
  const std::vector<double> stance = map.DoubleList("stance", kNumLimbs);
  for (int i = 0; i < kNumLimbs; ++i) {
    if (stance[i] != 0.0 && stance[i] != 1.0) map.Fail("stance", "expected 0 or 1 per limb");
    pose.stance[i] = stance[i] == 1.0;
  }
  const auto feet = map.DoubleMatrix("foot_pos_B_m", 3);
  if (feet.size() != static_cast<std::size_t>(kNumLimbs))
    map.Fail("foot_pos_B_m", "expected " + std::to_string(kNumLimbs) + " foot positions");
  for (int i = 0; i < kNumLimbs; ++i) pose.foot_pos_B_m[i] = Vec3(feet[i][0], feet[i][1], feet[i][2]);
  map.Finish();
  return pose;
}

// One of `names` (in enum order) at `key`; the error lists them.
template <class E, std::size_t N>
E ReadEnum(const YamlMap& map, const std::string& key, const std::array<E, N>& values) {
  const std::string text = map.RequiredString(key);
  std::string allowed;
  for (E v : values) {
    if (text == ToString(v)) return v;
    allowed += (allowed.empty() ? "" : " | ") + std::string(ToString(v));
  }
  map.Fail(key, "unknown value '" + text + "' (" + allowed + ")");
}

constexpr std::array<LimbRole, kNumLimbRoles> kRoles = {LimbRole::kFrontLeft, LimbRole::kFrontRight,
                                                        LimbRole::kHindLeft, LimbRole::kHindRight};

// A pair of limbs named by role, e.g. [front_left, hind_right].
LimbPair ReadPair(const YamlMap& map, const std::string& key, const LimbRoles& roles) {
  const std::vector<std::string> names = map.StringList(key, 2);
  LimbPair pair{-1, -1};
  for (int k = 0; k < 2; ++k) {
    for (LimbRole r : kRoles)
      if (names[k] == ToString(r)) pair[k] = roles.Limb(r);
    if (pair[k] < 0)
      map.Fail(key, "unknown role '" + names[k] + "' (front_left | front_right | hind_left | hind_right)");
  }
  if (pair[0] == pair[1]) map.Fail(key, "expected two different limbs");
  return pair;
}

MpcWeights ReadMpcWeights(const YamlMap& map) {
  MpcWeights w;
  auto non_negative3 = [&](const std::string& key) {
    const Vec3 v = ReadVec3(map, key);
    for (int k = 0; k < 3; ++k)
      if (!(v[k] >= 0.0)) map.Fail(key, "must not be negative");
    return v;
  };
  w.theta = non_negative3("theta");
  w.position = non_negative3("position");
  w.omega = non_negative3("omega");
  w.velocity = non_negative3("velocity");
  w.force = Positive(map, "force");
  map.Finish();
  return w;
}

}  // namespace

const char* ToString(LimbRole role) {
  switch (role) {
    case LimbRole::kFrontLeft: return "front_left";
    case LimbRole::kFrontRight: return "front_right";
    case LimbRole::kHindLeft: return "hind_left";
    case LimbRole::kHindRight: return "hind_right";
  }
  return "unknown";
}

const char* ToString(Transmission t) {
  switch (t) {
    case Transmission::kBeltKnee: return "belt_knee";
    case Transmission::kDirect: return "direct";
  }
  return "unknown";
}

RobotModel LoadRobotModel(const std::string& robot_dir) {
  namespace fs = std::filesystem;
  const std::string file = (fs::path(robot_dir) / "robot.yaml").string();
  const YamlMap root = YamlMap::LoadFile(file);
  RobotModel p;
  p.robot_dir = robot_dir;
  p.name = root.RequiredString("name");
  const std::string mjcf = root.RequiredString("mjcf");
  p.mjcf_path = fs::absolute(fs::path(robot_dir) / mjcf).lexically_normal().string();
  if (!fs::exists(p.mjcf_path)) root.Fail("mjcf", "file not found: " + p.mjcf_path);
  p.total_mass_kg = Positive(root, "total_mass_kg");
  p.nominal_inertia_kgm2 = ReadVec3(root, "nominal_inertia_kgm2");
  for (int k = 0; k < 3; ++k) root.CheckPositive("nominal_inertia_kgm2", p.nominal_inertia_kgm2[k]);
  p.body_yaw_inertia_kgm2 = Positive(root, "body_yaw_inertia_kgm2");
  p.physics_dt_s = Positive(root, "physics_dt_s");

  const std::vector<YamlMap> limbs = root.MapList("limbs");
  if (limbs.size() != static_cast<std::size_t>(kNumLimbs))
    root.Fail("limbs", "expected " + std::to_string(kNumLimbs) + " limbs");
  for (int i = 0; i < kNumLimbs; ++i) {
    LimbGeometry& g = p.limbs[i];
    g.name = limbs[i].RequiredString("name");
    const LimbRole role = ReadEnum(limbs[i], "role", kRoles);
    g.hip_pos_B_m = ReadVec3(limbs[i], "hip_pos_B_m");
    g.limb_angle_rad = limbs[i].RequiredDouble("limb_angle_rad");
    // The role names the corner in the default heading: the hip must sit there.
    const Vec3& h = g.hip_pos_B_m;
    if (!((IsFront(role) ? h.x() > 0.0 : h.x() < 0.0) && (IsLeft(role) ? h.y() > 0.0 : h.y() < 0.0)))
      limbs[i].Fail("role", std::string(ToString(role)) + " does not match hip_pos_B_m (front: x > 0, left: y > 0)");
    if (p.roles.Limb(role) >= 0) limbs[i].Fail("role", std::string(ToString(role)) + " given to two limbs");
    p.roles.limb_of_role[static_cast<int>(role)] = i;
    p.roles.role_of_limb[i] = role;
    limbs[i].Finish();
  }
  {
    const auto pairs = root.Map("limb_pairs");
    if (!pairs) root.Fail("limb_pairs", "missing required key");
    p.roles.biped_stance = ReadPair(*pairs, "biped_stance", p.roles);
    p.roles.manipulation = ReadPair(*pairs, "manipulation", p.roles);
    pairs->Finish();
  }
  const LegKinematicsKind kind = ReadEnum(root, "leg_kinematics", std::array{LegKinematicsKind::kHipYawPitchKnee});
  p.transmission = ReadEnum(root, "transmission", std::array{Transmission::kBeltKnee, Transmission::kDirect});

  const auto lengths = root.Map("link_lengths_m");
  if (!lengths) root.Fail("link_lengths_m", "missing required key");
  p.link_lengths.yaw_to_pitch_m = lengths->RequiredDouble("yaw_to_pitch");
  lengths->CheckRange("yaw_to_pitch", p.link_lengths.yaw_to_pitch_m, 0.0, 10.0);
  p.link_lengths.femur_m = Positive(*lengths, "femur");
  p.link_lengths.tibia_m = Positive(*lengths, "tibia");
  lengths->Finish();
  p.foot_radius_m = Positive(root, "foot_radius_m");

  const auto links = root.Map("links");
  if (!links) root.Fail("links", "missing required key");
  auto link = [&](const std::string& key) {
    const auto m = links->Map(key);
    if (!m) links->Fail(key, "missing required key");
    return *m;
  };
  {
    const YamlMap m = link("yaw_link");
    p.yaw_link = ReadLink(m);
    m.Finish();
  }
  {
    const YamlMap m = link("femur");
    p.femur = ReadLink(m);
    m.Finish();
  }
  {
    const YamlMap m = link("tibia");
    p.tibia = ReadLink(m);
    m.Finish();
  }
  links->Finish();

  p.joint_armature_kgm2 = root.RequiredDouble("joint_armature_kgm2");
  root.CheckRange("joint_armature_kgm2", p.joint_armature_kgm2, 0.0, 10.0);
  p.joint_damping_nms = root.RequiredDouble("joint_damping_nms");
  root.CheckRange("joint_damping_nms", p.joint_damping_nms, 0.0, 100.0);

  const auto limits = root.Map("joint_limits_rad");
  if (!limits) root.Fail("joint_limits_rad", "missing required key");
  p.joint_limits.hip_yaw = ReadRange(*limits, "hip_yaw");
  p.joint_limits.hip_pitch = ReadRange(*limits, "hip_pitch");
  p.joint_limits.knee = ReadRange(*limits, "knee");
  limits->Finish();

  const auto act = root.Map("actuator");
  if (!act) root.Fail("actuator", "missing required key");
  p.actuator.gear_ratio = Positive(*act, "gear_ratio");
  p.actuator.peak_torque_nm = Positive(*act, "peak_torque_nm");
  p.actuator.continuous_torque_nm = Positive(*act, "continuous_torque_nm");
  if (p.actuator.continuous_torque_nm > p.actuator.peak_torque_nm)
    act->Fail("continuous_torque_nm", "exceeds peak_torque_nm");
  p.actuator.full_torque_speed_radps = Positive(*act, "full_torque_speed_radps");
  p.actuator.no_load_speed_radps = Positive(*act, "no_load_speed_radps");
  if (!(p.actuator.no_load_speed_radps > p.actuator.full_torque_speed_radps))
    act->Fail("no_load_speed_radps", "must exceed full_torque_speed_radps");
  act->Finish();

  p.contact_threshold_n = Positive(root, "contact_threshold_n");

  const auto modes = root.Map("modes");
  if (!modes) root.Fail("modes", "missing required key");
  for (int k = 0; k < kNumModePoses; ++k) {
    const auto m = modes->Map(kModePoseNames[k]);
    if (!m) modes->Fail(kModePoseNames[k], "missing required key");
    p.modes[k] = ReadMode(*m, kModePoseNames[k]);
  }
  modes->Finish();
  {
    const auto m = root.Map("mpc_weights");
    if (!m) root.Fail("mpc_weights", "missing required key");
    p.mpc_weights = ReadMpcWeights(*m);
  }
  // The biped stance pair stands in the biped pose, and only it.
  const ModePose& biped = p.mode_pose(ModePoseId::kBiped);
  for (int i = 0; i < kNumLimbs; ++i) {
    const bool in_pair = i == p.roles.biped_stance[0] || i == p.roles.biped_stance[1];
    if (biped.stance[i] != in_pair)
      throw ConfigError(file, "limb_pairs.biped_stance", "differs from the feet modes.biped.stance puts down");
  }

  if (const auto extras = root.Map("extras")) {
    if (const auto w = extras->Map("wings")) {
      Wings wings;
      wings.link = ReadLink(*w);
      wings.length_m = Positive(*w, "length_m");
      wings.radius_m = Positive(*w, "radius_m");
      wings.inner_m = Positive(*w, "inner_m");
      if (!(wings.inner_m < wings.length_m - wings.radius_m))
        w->Fail("inner_m", "must be below length_m - radius_m (the capsule's far end)");
      wings.range = ReadRange(*w, "range_rad");
      wings.deployed_rad = w->RequiredDouble("deployed_rad");
      if (!wings.range.Contains(wings.deployed_rad)) w->Fail("deployed_rad", "outside range_rad");
      wings.torque_nm = Positive(*w, "torque_nm");
      // The biped stance stands on them (D 5.1); the manipulation pair carries tools (D 5).
      const LimbPair on = ReadPair(*w, "limbs", p.roles);
      const LimbPair& stance = p.roles.biped_stance;
      if (!((on[0] == stance[0] && on[1] == stance[1]) || (on[0] == stance[1] && on[1] == stance[0])))
        w->Fail("limbs", "must be limb_pairs.biped_stance, the feet the biped mode stands on");
      for (int k : on) wings.on_limb[k] = true;
      w->Finish();
      p.wings_ = wings;
    }
    if (const auto c = extras->Map("casters")) {
      Casters casters;
      casters.count = c->RequiredInt("count");
      c->CheckRange("count", casters.count, 1, 16);
      casters.radius_m = Positive(*c, "radius_m");
      casters.geom_prefix = c->RequiredString("geom_prefix");
      if (casters.geom_prefix.empty()) c->Fail("geom_prefix", "must not be empty");
      casters.ring_radius_m = Positive(*c, "ring_radius_m");
      casters.ball_mass_kg = Positive(*c, "ball_mass_kg");
      casters.rolling_resistance = Positive(*c, "rolling_resistance");
      c->CheckRange("rolling_resistance", casters.rolling_resistance, 0.0, 1.0);
      c->Finish();
      p.casters_ = casters;
    }
    if (const auto t = extras->Map("manipulation_tools")) {
      ManipulationTools tools;
      // They are the manipulation pair's (D 5.1); the biped stance pair carries the wings.
      const LimbPair on = ReadPair(*t, "limbs", p.roles);
      const LimbPair& pair = p.roles.manipulation;
      if (!((on[0] == pair[0] && on[1] == pair[1]) || (on[0] == pair[1] && on[1] == pair[0])))
        t->Fail("limbs", "must be limb_pairs.manipulation, the limbs that carry packages");
      const std::vector<double> side = t->DoubleList("pad_side", 2);
      for (int k = 0; k < 2; ++k) {
        if (side[k] != 1.0 && side[k] != -1.0) t->Fail("pad_side", "expected +1 or -1 per limb of `limbs`");
        tools.on_limb[on[k]] = true;
        tools.pad_side[on[k]] = side[k];
      }
      const std::string faced_role = t->RequiredString("faced_limb");
      for (LimbRole r : kRoles)
        if (faced_role == ToString(r)) tools.faced_limb = p.roles.Limb(r);
      if (tools.faced_limb < 0)
        t->Fail("faced_limb", "unknown role '" + faced_role + "' (front_left | front_right | hind_left | hind_right)");
      if (tools.On(tools.faced_limb)) t->Fail("faced_limb", "must not be one of the tool limbs");
      tools.range = ReadRange(*t, "range_rad");
      if (!tools.range.Contains(0.0)) t->Fail("range_rad", "must contain 0 (the tool along the tibia)");
      tools.torque_nm = Positive(*t, "torque_nm");
      tools.mass_kg = Positive(*t, "mass_kg");
      if (!(tools.mass_kg < p.tibia.mass_kg)) t->Fail("mass_kg", "must be below links.tibia.mass_kg (it is part of it)");
      tools.pad_radius_m = Positive(*t, "pad_radius_m");
      tools.pad_thickness_m = Positive(*t, "pad_thickness_m");
      tools.pad_up_m = Positive(*t, "pad_up_m");
      tools.pad_face_m = Positive(*t, "pad_face_m");
      if (!(tools.pad_face_m > tools.pad_thickness_m)) t->Fail("pad_face_m", "must exceed pad_thickness_m");
      tools.pad_range = ReadRange(*t, "pad_range_rad");
      tools.hook_out_m = Positive(*t, "hook_out_m");
      tools.hook_finger_m = Positive(*t, "hook_finger_m");
      tools.hook_radius_m = Positive(*t, "hook_radius_m");
      t->Finish();
      p.tools_ = tools;
    }
    if (const auto ir = extras->Map("ir_sensors")) {
      IrSensors sensors;
      const LimbPair on = ReadPair(*ir, "limbs", p.roles);
      for (int k : on) {
        if (!p.tools_ || !p.tools_->On(k))
          ir->Fail("limbs", "an IR sensor sits on a manipulation tool: list manipulation_tools.limbs first");
        sensors.on_limb[k] = true;
      }
      sensors.recess_m = Positive(*ir, "recess_m");
      sensors.offset_z_m = Positive(*ir, "offset_z_m");
      sensors.min_range_m = Positive(*ir, "min_range_m");
      sensors.max_range_m = Positive(*ir, "max_range_m");
      if (!(sensors.min_range_m < sensors.max_range_m)) ir->Fail("max_range_m", "must exceed min_range_m");
      sensors.period_s = Positive(*ir, "period_s");
      ir->Finish();
      p.ir_sensors_ = sensors;
    }
    if (const auto mg = extras->Map("magnet")) {
      Magnet magnet;
      magnet.pos_B_m = ReadVec3(*mg, "pos_B_m");
      magnet.radius_m = Positive(*mg, "radius_m");
      magnet.latch_tolerance_m = Positive(*mg, "latch_tolerance_m");
      mg->Finish();
      p.magnet_ = magnet;
    }
    extras->Finish();
  }
  root.Finish();

  double limbs_mass = kNumLimbs * (p.yaw_link.mass_kg + p.femur.mass_kg + p.tibia.mass_kg);
  for (int i = 0; i < kNumLimbs; ++i)
    if (p.wings_ && p.wings_->On(i)) limbs_mass += 2.0 * p.wings_->link.mass_kg;
  // The caster balls turn on their own joints: not part of the body's rigid mass.
  const double caster_mass = p.casters_ ? p.casters_->count * p.casters_->ball_mass_kg : 0.0;
  p.body_mass_kg = p.total_mass_kg - limbs_mass - caster_mass;
  if (!(p.body_mass_kg > 0.0))
    throw ConfigError(file, "total_mass_kg", "smaller than the four limbs' and the casters' mass");
  switch (kind) {
    case LegKinematicsKind::kHipYawPitchKnee:
      p.kinematics_ = HipYawLegKinematics(p.link_lengths, p.limbs, p.joint_limits);
      break;
  }
  return p;
}

const ModePose& RobotModel::mode_pose(ModePoseId pose) const {
  const int index = static_cast<int>(pose);
  ALPHRED_CHECK(index >= 0 && index < kNumModePoses, "mode pose out of range");
  return modes[index];
}

Vec3 RobotModel::JointToMotorAngles(const Vec3& q_rad) const {
  return transmission == Transmission::kBeltKnee ? alphred::JointToMotorAngles(q_rad) : q_rad;
}

Vec3 RobotModel::MotorToJointTorques(const Vec3& tau_motor_nm) const {
  return transmission == Transmission::kBeltKnee ? alphred::MotorToJointTorques(tau_motor_nm) : tau_motor_nm;
}

Vec3 RobotModel::JointToMotorTorques(const Vec3& tau_joint_nm) const {
  return transmission == Transmission::kBeltKnee ? alphred::JointToMotorTorques(tau_joint_nm) : tau_joint_nm;
}

Mat3 MotorTransmission() {
  Mat3 T;
  T << 1, 0, 0,
       0, 1, 0,
       0, 1, 1;
  return T;
}

Vec3 JointToMotorAngles(const Vec3& q_rad) { return Vec3(q_rad[0], q_rad[1], q_rad[1] + q_rad[2]); }

Vec3 MotorToJointAngles(const Vec3& theta_rad) {
  return Vec3(theta_rad[0], theta_rad[1], theta_rad[2] - theta_rad[1]);
}

// T^T = [[1,0,0],[0,1,1],[0,0,1]]: the knee motor's torque acts on both pitch joints.
Vec3 MotorToJointTorques(const Vec3& tau_motor_nm) {
  return Vec3(tau_motor_nm[0], tau_motor_nm[1] + tau_motor_nm[2], tau_motor_nm[2]);
}

Vec3 JointToMotorTorques(const Vec3& tau_joint_nm) {
  return Vec3(tau_joint_nm[0], tau_joint_nm[1] - tau_joint_nm[2], tau_joint_nm[2]);
}

double ActuatorTorqueLimit(const ActuatorParams& a, double speed_radps, double torque_sign) {
  const double speed = std::abs(speed_radps);
  if (speed <= a.full_torque_speed_radps) return a.peak_torque_nm;
  const bool braking = torque_sign * speed_radps < 0.0;
  if (braking) return a.peak_torque_nm;
  const double frac = (a.no_load_speed_radps - speed) / (a.no_load_speed_radps - a.full_torque_speed_radps);
  return frac > 0.0 ? a.peak_torque_nm * frac : 0.0;
}

}  // namespace alphred
