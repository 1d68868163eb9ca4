#include "sim/mujoco_robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "sim/mujoco_errors.h"

namespace alphred::sim {
namespace {

constexpr const char* kJointSuffix[kJointsPerLimb] = {"hip_yaw", "hip_pitch", "knee"};
constexpr double kRejectDampingNms = 2.0;   // damping command that replaces a non-finite one

int IdOrThrow(const mjModel* m, mjtObj type, const std::string& name) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("robot model has no " + std::string(mju_type2Str(type)) + " '" + name + "'");
  return id;
}

bool AllFinite(const hal::JointCommand& c) {
  bool ok = c.tau_ff_nm.allFinite() && c.q_des_rad.allFinite() && c.qd_des_radps.allFinite() &&
            c.kp_nm_per_rad.allFinite() && c.kd_nms_per_rad.allFinite();
  for (double w : c.wing_des_rad) ok = ok && std::isfinite(w);
  for (double a : c.tool_des_rad) ok = ok && std::isfinite(a);
  return ok && c.motor_torque_limit_nm.allFinite();
}

}  // namespace

MujocoRobot::MujocoRobot(const RobotModel& params, const SimConfig& config)
    : params_(params),
      sensor_config_(config.sensors),
      disturbances_(config.disturbances),
      m_(LoadArena(params.mjcf_path, config.terrain, config.ground, config.packages)),
      d_(mj_makeData(m_.get())),
      actuator_strength_(config.actuator_strength),
      rng_(config.seed) {
  body_id_ = IdOrThrow(m_.get(), mjOBJ_BODY, "body");
  if (config.payload.mass_kg > 0.0) {
    AddPointMassToBody(m_.get(), body_id_, config.payload.mass_kg, config.payload.offset_B_m);
    mj_setConst(m_.get(), d_.get());
  }
  const mjModel* m = m_.get();
  substeps_ = std::max(1, static_cast<int>(std::lround(tick_s_ / m->opt.timestep)));
  tick_s_ = substeps_ * m->opt.timestep;
  for (int i = 0; i < kNumLimbs; ++i) {
    const std::string limb = params.limbs[i].name;
    for (int j = 0; j < kJointsPerLimb; ++j) {
      const std::string name = limb + "_" + kJointSuffix[j];
      const int jid = IdOrThrow(m, mjOBJ_JOINT, name);
      qpos_adr_[3 * i + j] = m->jnt_qposadr[jid];
      dof_adr_[3 * i + j] = m->jnt_dofadr[jid];
      actuator_id_[3 * i + j] = IdOrThrow(m, mjOBJ_ACTUATOR, name);
      m_->actuator_gear[6 * actuator_id_[3 * i + j]] *= actuator_strength_;   // force = gear · ctrl
    }
    if (params.wings() != nullptr && params.wings()->On(i)) {
      const char* wings[2] = {"_wing_a", "_wing_b"};
      for (int w = 0; w < 2; ++w) {
        wing_qpos_adr_[i][w] = m->jnt_qposadr[IdOrThrow(m, mjOBJ_JOINT, limb + wings[w])];
        wing_actuator_[i][w] = IdOrThrow(m, mjOBJ_ACTUATOR, limb + wings[w]);
        wing_geom_[i][w] = IdOrThrow(m, mjOBJ_GEOM, limb + wings[w]);
        // The bar's load closes the foot switch as the sphere's does.
        wing_touch_adr_[i][w] = m->sensor_adr[IdOrThrow(m, mjOBJ_SENSOR, limb + wings[w] + "_contact")];
      }
    }
    foot_site_[i] = IdOrThrow(m, mjOBJ_SITE, limb + "_foot");
    foot_geom_[i] = IdOrThrow(m, mjOBJ_GEOM, limb + "_foot");
    touch_adr_[i] = m->sensor_adr[IdOrThrow(m, mjOBJ_SENSOR, limb + "_contact")];
    if (const ManipulationTools* tools = params.tools(); tools != nullptr && tools->On(i)) {
      tool_actuator_[i] = IdOrThrow(m, mjOBJ_ACTUATOR, limb + "_tool");
      tool_qpos_adr_[i] = m->jnt_qposadr[IdOrThrow(m, mjOBJ_JOINT, limb + "_tool")];
    }
    if (const IrSensors* ir = params.ir_sensors(); ir != nullptr && ir->On(i)) {
      const int site = IdOrThrow(m, mjOBJ_SITE, limb + "_ir");
      // Its own noise stream per sensor: the other sensors' readings stay as they were.
      const double noise_v = config.sensors.ir_noise ? config.sensors.ir_noise_v : 0.0;
      ir_[i].emplace(*ir, site, m->site_bodyid[site], noise_v, 0xC2B2AE3D27D4EB4FULL ^ (config.seed * 4 + i));
    }
  }
  if (params.magnet() != nullptr) magnet_site_ = IdOrThrow(m, mjOBJ_SITE, "magnet");
  body_geom_ = IdOrThrow(m, mjOBJ_GEOM, "body");
  packages_ = config.packages;
  for (const PackageConfig& pkg : packages_) {
    const int b = IdOrThrow(m, mjOBJ_BODY, PackageBodyName(pkg.name));
    package_body_.push_back(b);
    package_qpos_adr_.push_back(m->jnt_qposadr[m->body_jntadr[b]]);
    package_latch_eq_.push_back(IdOrThrow(m, mjOBJ_EQUALITY, LatchName(pkg.name)));
  }
  accel_adr_ = m->sensor_adr[IdOrThrow(m, mjOBJ_SENSOR, "imu_acc")];
  gyro_adr_ = m->sensor_adr[IdOrThrow(m, mjOBJ_SENSOR, "imu_gyro")];

  // Classify geoms once: terrain (world body), robot body and hips, casters.
  geom_is_body_.assign(m->ngeom, 0);
  geom_is_caster_.assign(m->ngeom, 0);
  geom_is_terrain_.assign(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string n = name ? name : "";
    geom_is_terrain_[g] = m->geom_bodyid[g] == 0;
    geom_is_caster_[g] = params.casters() != nullptr && n.rfind(params.casters()->geom_prefix, 0) == 0;
    geom_is_body_[g] = n == "body" || n.find("_yaw_link") != std::string::npos;
  }

  for (int i = 0; i < kNumLimbs; ++i) switches_.emplace_back(sensor_config_, tick_s_, config.seed, static_cast<std::uint32_t>(i));
  if (sensor_config_.imu_noise) {
    for (int k = 0; k < 3; ++k) {
      gyro_bias_[k] = sensor_config_.gyro_bias_init_radps * normal_(rng_);
      accel_bias_[k] = sensor_config_.accel_bias_init_mps2 * normal_(rng_);
    }
  }
  if (config.camera.enabled) {
    camera_ = std::make_unique<SimDepthCamera>(m, config.camera, body_id_, 0x9E3779B97F4A7C15ULL ^ config.seed);
    depth_ = std::make_unique<hal::DepthImage>();
  }
  SetInitialState(config);
  // Warnings of the settling phase are MuJoCo's own business; from here on one means a blow-up.
  bad_state_warnings_ = {d_->warning[mjWARN_BADQPOS].number, d_->warning[mjWARN_BADQVEL].number,
                         d_->warning[mjWARN_BADQACC].number};
  CaptureDepthIfDue();
}

MujocoRobot::~MujocoRobot() = default;

void MujocoRobot::CaptureDepthIfDue() {
  if (!camera_ || !camera_->Due(d_->time)) return;
  // mj_step leaves xpos / xmat at the state before its last integration; the frame is seen
  // from the pose at d->time instead, the ground truth's (read from qpos). mjData is not
  // touched (recomputing its kinematics here would perturb the physics in the last bits).
  camera_->Capture(m_.get(), d_.get(), truth_.p_WB_m, truth_.q_WB.toRotationMatrix(), depth_.get());
}

void MujocoRobot::SetInitialState(const SimConfig& config) {
  const mjModel* m = m_.get();
  mjData* d = d_.get();
  mj_resetData(m, d);
  const ModePose& pose = params_.mode_pose(config.start_lying ? ModePoseId::kOmni : config.start_pose);
  double height = pose.base_height_m;
  LimbArray3 feet = pose.foot_pos_B_m;
  if (config.start_lying) {
    // On the belly casters, feet on the ground where the omni stance puts them in x-y.
    const ModePose& caster = params_.mode_pose(ModePoseId::kCaster);
    height = caster.base_height_m;
    for (auto& p : feet) p.z() = caster.foot_pos_B_m[0].z();
  }
  const int root = m->jnt_qposadr[m->body_jntadr[body_id_]];
  d->qpos[root + 0] = config.start_pos_W_m.x();
  d->qpos[root + 1] = config.start_pos_W_m.y();
  d->qpos[root + 2] = height + config.start_pos_W_m.z();
  d->qpos[root + 3] = 1.0;
  d->qpos[root + 4] = d->qpos[root + 5] = d->qpos[root + 6] = 0.0;
  const LegKinematics& kin = params_.kinematics();
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 q;
    if (kin.InverseKinematics(i, feet[i], &q) != IkStatus::kOk)
      throw std::runtime_error("initial foot position of " + params_.limbs[i].name + " is not reachable");
    for (int j = 0; j < kJointsPerLimb; ++j) d->qpos[qpos_adr_[3 * i + j]] = q[j];
    command_.q_des_rad.segment<3>(3 * i) = q;
  }
  mj_forward(m, d);
  PlaceOnTerrain(feet, height, config.start_lying);
  if (!config.start_lying && config.settle) Settle(pose, kin);
  // Seed the contact-switch history with the initial contact state.
  for (int i = 0; i < kNumLimbs; ++i) {
    switches_[i].Reset(FootTouchN(i) > sensor_config_.contact_threshold_n);
  }
  ReadSensors();
  ReadGroundTruth();
}

double MujocoRobot::GroundHeightAt(double x_W_m, double y_W_m) const {
  constexpr double kRayTopM = 1000.0;   // above anything the loader lets terrain reach
  const mjtNum from[3] = {x_W_m, y_W_m, kRayTopM}, down[3] = {0, 0, -1};
  double best = -1.0;
  for (int g = 0; g < m_->ngeom; ++g) {
    if (!geom_is_terrain_[g]) continue;
    const mjtNum dist = mju_rayGeom(d_->geom_xpos + 3 * g, d_->geom_xmat + 9 * g, m_->geom_size + 3 * g, from, down,
                                    m_->geom_type[g]);
    if (dist >= 0 && (best < 0 || dist < best)) best = dist;
  }
  return best < 0 ? 0.0 : kRayTopM - best;
}

void MujocoRobot::PlaceOnTerrain(const LimbArray3& feet_B_m, double base_height_m, bool lying) {
  mjData* d = d_.get();
  const int root = m_->jnt_qposadr[m_->body_jntadr[body_id_]];
  const double x0 = d->qpos[root], y0 = d->qpos[root + 1];   // the start pose has no yaw
  // Where the robot touches the ground: the feet, and lying also the belly (its centre and
  // under each hip, where the casters sit).
  std::vector<Vec3> contacts;
  for (const Vec3& f : feet_B_m) contacts.push_back(f);
  std::vector<Vec3> body = {Vec3::Zero()};
  for (const LimbGeometry& l : params_.limbs) body.push_back(l.hip_pos_B_m);
  if (lying) contacts.insert(contacts.end(), body.begin(), body.end());
  constexpr double kLevelM = 0.005;   // what a settling foot absorbs
  double lo = 1e300, hi = -1e300;
  for (const Vec3& c : contacts) {
    const double h = GroundHeightAt(x0 + c.x(), y0 + c.y());
    lo = std::min(lo, h), hi = std::max(hi, h);
  }
  char msg[256];
  if (hi - lo > kLevelM) {
    std::snprintf(msg, sizeof(msg),
                  "the start pose is not on one level surface: the ground under its %s lies between %.3f and "
                  "%.3f m (a terrain edge under the robot); move the terrain or the robot",
                  lying ? "feet and belly" : "feet", lo, hi);
    throw StartPoseError(msg);
  }
  // Standing, the body must clear what lies under it by half its height above the feet.
  if (!lying) {
    for (const Vec3& c : body) {
      const double h = GroundHeightAt(x0 + c.x(), y0 + c.y());
      if (h > hi + base_height_m / 2) {
        std::snprintf(msg, sizeof(msg),
                      "terrain rises to %.3f m under the body, into it (the feet stand at %.3f m); move the terrain",
                      h, hi);
        throw StartPoseError(msg);
      }
    }
  }
  start_ground_height_m_ = hi;
  if (hi != 0.0) {   // on a platform: stand on it
    // Touching as on the plane (MuJoCo counts a contact from distance 0 down): 1 nm into the
    // surface, or rounding in the sum leaves the start pose hovering with no contact at all.
    constexpr double kTouchM = 1e-9;
    d->qpos[root + 2] += hi - kTouchM;
    mj_forward(m_.get(), d);
  }
}

void MujocoRobot::Settle(const ModePose& pose, const LegKinematics& kin) {
  // A robot set down on its feet: stiff motor-level PD on the nominal pose with the weight
  // shared by the stance feet as feed-forward, for kSettleS, then the clock restarts at 0.
  // Without it a standing start begins with unloaded feet, which no real robot does.
  constexpr double kSettleS = 0.3;
  int n_stance = 0;
  for (bool st : pose.stance) n_stance += st ? 1 : 0;
  const Vec3 push_B(0, 0, -params_.total_mass_kg * kGravity / std::max(n_stance, 1));
  command_.mode = hal::CommandMode::kPositionPd;
  command_.kp_nm_per_rad.setConstant(150.0);
  command_.kd_nms_per_rad.setConstant(3.0);
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 q = command_.q_des_rad.segment<3>(3 * i);
    command_.tau_ff_nm.segment<3>(3 * i) = pose.stance[i] ? Vec3(kin.Jacobian(i, q).transpose() * push_B) : Vec3::Zero();
  }
  const int steps = static_cast<int>(std::lround(kSettleS / m_->opt.timestep));
  for (int k = 0; k < steps; ++k) {
    ComputeActuation();
    mj_step(m_.get(), d_.get());
  }
  d_->time = 0.0;
  mj_forward(m_.get(), d_.get());
}

void MujocoRobot::Write(const hal::JointCommand& command) {
  if (AllFinite(command)) {
    command_ = command;
    return;
  }
  ++rejected_;
  // A bad command must not drop the package the magnet holds.
  const bool magnet_on = command_.magnet_on;
  command_ = hal::JointCommand{};
  command_.magnet_on = magnet_on;
  command_.mode = hal::CommandMode::kPositionPd;
  command_.kd_nms_per_rad.setConstant(kRejectDampingNms);
}

void MujocoRobot::ComputeActuation() {
  mjData* d = d_.get();
  const bool pd = command_.mode == hal::CommandMode::kPositionPd;
  positive_power_w_ = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 q, qd;
    for (int j = 0; j < kJointsPerLimb; ++j) {
      q[j] = d->qpos[qpos_adr_[3 * i + j]];
      qd[j] = d->qvel[dof_adr_[3 * i + j]];
    }
    const Vec3 theta = params_.JointToMotorAngles(q);
    const Vec3 theta_dot = params_.JointToMotorAngles(qd);
    Vec3 tau_m = params_.JointToMotorTorques(command_.tau_ff_nm.segment<3>(3 * i));
    if (pd) {
      const Vec3 theta_des = params_.JointToMotorAngles(command_.q_des_rad.segment<3>(3 * i));
      const Vec3 theta_dot_des = params_.JointToMotorAngles(command_.qd_des_radps.segment<3>(3 * i));
      tau_m += command_.kp_nm_per_rad.segment<3>(3 * i).cwiseProduct(theta_des - theta) +
               command_.kd_nms_per_rad.segment<3>(3 * i).cwiseProduct(theta_dot_des - theta_dot);
    }
    for (int j = 0; j < kJointsPerLimb; ++j) {
      // The module's torque-speed limit, and under it the command's max-torque setting.
      const double setting = std::max(command_.motor_torque_limit_nm[3 * i + j], 0.0);
      const double limit = std::min(ActuatorTorqueLimit(params_.actuator, theta_dot[j], tau_m[j]), setting);
      tau_m[j] = std::clamp(tau_m[j], -limit, limit);
      d->ctrl[actuator_id_[3 * i + j]] = tau_m[j];
    }
    const Vec3 tau_joint = params_.MotorToJointTorques(tau_m);
    motor_tau_.segment<3>(3 * i) = tau_m;
    applied_tau_.segment<3>(3 * i) = tau_joint;
    // The torque the joints really get; the HAL still reports the commanded one, as a
    // motor whose torque constant is off would (SimConfig::actuator_strength).
    for (int j = 0; j < kJointsPerLimb; ++j) positive_power_w_ += std::max(actuator_strength_ * tau_joint[j] * qd[j], 0.0);
    if (const Wings* wings = params_.wings(); wings != nullptr && wings->On(i)) {
      for (int w = 0; w < 2; ++w) d->ctrl[wing_actuator_[i][w]] = wings->range.Clamp(command_.wing_des_rad[i]);
    }
    if (tool_actuator_[i] >= 0) d->ctrl[tool_actuator_[i]] = params_.tools()->range.Clamp(command_.tool_des_rad[i]);
  }
}

void MujocoRobot::ApplyDisturbances() {
  mjData* d = d_.get();
  const double t = d->time;
  const int root_dof = m_->jnt_dofadr[m_->body_jntadr[body_id_]];
  while (next_disturbance_ < disturbances_.size() && disturbances_[next_disturbance_].t_s <= t + 1e-12) {
    const Disturbance& e = disturbances_[next_disturbance_];
    if (e.type == DisturbanceType::kImpulse) {
      // Free joint: qvel[0..2] is the world-frame linear velocity of the body origin.
      for (int k = 0; k < 3; ++k) d->qvel[root_dof + k] += e.delta_v_W_mps[k];
    } else {
      active_push_ = next_disturbance_;
      push_end_s_ = e.t_s + e.duration_s;
    }
    ++next_disturbance_;
  }
  double* f = d->xfrc_applied + 6 * body_id_;
  if (active_push_ != SIZE_MAX && t < push_end_s_ - 1e-12) {
    for (int k = 0; k < 3; ++k) f[k] = disturbances_[active_push_].force_W_n[k];
  } else {
    active_push_ = SIZE_MAX;
    for (int k = 0; k < 3; ++k) f[k] = 0.0;
  }
}

void MujocoRobot::Step() {
  if (failure_) return;
  ApplyDisturbances();
  const double t_before = d_->time;
  for (int s = 0; s < substeps_; ++s) {
    ComputeActuation();
    mj_step(m_.get(), d_.get());
  }
  ++tick_;
  CheckPhysics();
  UpdateMagnet();
  if (!failure_ && !(d_->time > t_before)) failure_ = "simulated time went backwards (MuJoCo reset its state)";
  ReadSensors();
  ReadGroundTruth();
  CaptureDepthIfDue();
}

// The arena's bounds: terrain lies within 100 m of the origin (scenario loader); a body far
// beyond them was thrown there by a blow-up, not by walking.
constexpr double kArenaHalfWidthM = 1000.0;
constexpr double kArenaTopM = 100.0;
constexpr double kArenaBottomM = -10.0;

void MujocoRobot::CheckPhysics() {
  const mjData* d = d_.get();
  const int kinds[3] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};
  const char* what[3] = {"MuJoCo found a bad position and reset the simulation (blow-up)",
                         "MuJoCo found a bad velocity and reset the simulation (blow-up)",
                         "MuJoCo found a bad acceleration and reset the simulation (blow-up)"};
  for (int k = 0; k < 3; ++k) {
    if (d->warning[kinds[k]].number > bad_state_warnings_[k] && !failure_) failure_ = what[k];
    bad_state_warnings_[k] = d->warning[kinds[k]].number;
  }
  if (failure_) return;
  for (int i = 0; i < m_->nq; ++i)
    if (!std::isfinite(d->qpos[i])) return void(failure_ = "the simulated state became non-finite");
  for (int i = 0; i < m_->nv; ++i)
    if (!std::isfinite(d->qvel[i])) return void(failure_ = "the simulated state became non-finite");
  const mjtNum* p = d->qpos + m_->jnt_qposadr[m_->body_jntadr[body_id_]];   // the free joint's x, y, z
  if (std::abs(p[0]) > kArenaHalfWidthM || std::abs(p[1]) > kArenaHalfWidthM || p[2] > kArenaTopM ||
      p[2] < kArenaBottomM)
    failure_ = "the body left the arena (beyond 1000 m across, 100 m up or 10 m down): a blow-up";
}

void MujocoRobot::ReadSensors() {
  const mjData* d = d_.get();
  const hal::SensorConfig& c = sensor_config_;
  sensors_.t_s = d->time;
  // IMU (the accelerometer reads specific force: +g on z at rest).
  for (int k = 0; k < 3; ++k) {
    sensors_.imu.accel_B_mps2[k] = d->sensordata[accel_adr_ + k];
    sensors_.imu.gyro_B_radps[k] = d->sensordata[gyro_adr_ + k];
  }
  if (c.imu_noise) {
    for (int k = 0; k < 3; ++k) {
      gyro_bias_[k] += c.gyro_bias_walk_radps * normal_(rng_);
      accel_bias_[k] += c.accel_bias_walk_mps2 * normal_(rng_);
      sensors_.imu.gyro_B_radps[k] += gyro_bias_[k] + c.gyro_noise_radps * normal_(rng_);
      sensors_.imu.accel_B_mps2[k] += accel_bias_[k] + c.accel_noise_mps2 * normal_(rng_);
    }
  }
  // Encoders.
  for (int j = 0; j < kNumJoints; ++j) {
    double q = d->qpos[qpos_adr_[j]];
    if (c.encoder_quantization) q = std::round(q / c.encoder_resolution_rad) * c.encoder_resolution_rad;
    sensors_.q_rad[j] = q;
    sensors_.qd_radps[j] = d->qvel[dof_adr_[j]];
  }
  sensors_.tau_nm = applied_tau_;
  // Foot switches with activation force and delay; IR ranges.
  for (int i = 0; i < kNumLimbs; ++i) {
    sensors_.contact[i] = switches_[i].Step(FootTouchN(i) > c.contact_threshold_n);
    // Without the extra on the limb its reading stays at the HAL's "not fitted" value.
    sensors_.ir_range_m[i] = ir_[i] ? ir_[i]->Update(m_.get(), d, d->time) : -1.0;
    sensors_.tool_rad[i] = tool_qpos_adr_[i] >= 0 ? d->qpos[tool_qpos_adr_[i]] : 0.0;
    sensors_.wing_rad[i] = wing_qpos_adr_[i][0] >= 0 ? d->qpos[wing_qpos_adr_[i][0]] : 0.0;
  }
  sensors_.magnet_latched = latched_ >= 0;
}

bool MujocoRobot::RestsOnBack(int k) const {
  const mjData* d = d_.get();
  const Magnet& magnet = *params_.magnet();
  const mjtNum* b = d->qpos + m_->jnt_qposadr[m_->body_jntadr[body_id_]];
  const mjtNum* p = d->qpos + package_qpos_adr_[k];
  const Quat q_WB(b[3], b[4], b[5], b[6]), q_WP(p[3], p[4], p[5], p[6]);
  const Mat3 R_WB = q_WB.normalized().toRotationMatrix();
  const Mat3 R_BP = R_WB.transpose() * q_WP.normalized().toRotationMatrix();
  // Upright on the back: the package's z within kUprightTiltRad of the body's.
  if (R_BP(2, 2) < std::cos(kUprightTiltRad)) return false;
  const Vec3 r_B = R_WB.transpose() * (Vec3(p[0], p[1], p[2]) - Vec3(b[0], b[1], b[2])) - magnet.pos_B_m;
  const double bottom_m = r_B.z() - packages_[k].size_m[2] / 2;
  return std::abs(bottom_m) <= magnet.latch_tolerance_m && std::hypot(r_B.x(), r_B.y()) <= magnet.radius_m;
}

void MujocoRobot::UpdateMagnet() {
  if (magnet_site_ < 0 || packages_.empty()) return;
  mjModel* m = m_.get();
  const mjData* d = d_.get();
  if (!command_.magnet_on) {
    if (latched_ >= 0) m->eq_active[package_latch_eq_[latched_]] = 0;
    latched_ = -1;
    return;
  }
  if (latched_ >= 0) return;
  for (int k = 0; k < static_cast<int>(packages_.size()); ++k) {
    if (!RestsOnBack(k)) continue;
    // Weld it flush on the magnet's face where it lies, turned only about the body's z (the
    // magnet pulls a package resting within the tolerance down onto the face). eq_data: anchor
    // 3, relpose (body2 in body1) position 3 and quaternion 4, torquescale.
    const mjtNum* b = d->qpos + m->jnt_qposadr[m->body_jntadr[body_id_]];
    const mjtNum* p = d->qpos + package_qpos_adr_[k];
    const Mat3 R_WB = Quat(b[3], b[4], b[5], b[6]).normalized().toRotationMatrix();
    const Mat3 R_BP = R_WB.transpose() * Quat(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
    const Vec3 r_B = R_WB.transpose() * (Vec3(p[0], p[1], p[2]) - Vec3(b[0], b[1], b[2]));
    const double yaw = std::atan2(R_BP(1, 0), R_BP(0, 0));
    mjtNum* data = m->eq_data + mjNEQDATA * package_latch_eq_[k];
    data[0] = data[1] = data[2] = 0.0;
    data[3] = r_B.x();
    data[4] = r_B.y();
    data[5] = params_.magnet()->pos_B_m.z() + packages_[k].size_m[2] / 2;
    data[6] = std::cos(yaw / 2);
    data[7] = data[8] = 0.0;
    data[9] = std::sin(yaw / 2);
    m->eq_active[package_latch_eq_[k]] = 1;
    latched_ = k;
    return;
  }
}

std::vector<PackageState> MujocoRobot::PackageStates() const {
  std::vector<PackageState> out;
  const mjData* d = d_.get();
  for (int k = 0; k < static_cast<int>(packages_.size()); ++k) {
    const mjtNum* p = d->qpos + package_qpos_adr_[k];
    PackageState st;
    st.name = packages_[k].name;
    st.pos_W_m = Vec3(p[0], p[1], p[2]);
    st.q_WP = Quat(p[3], p[4], p[5], p[6]).normalized();
    st.upright = st.q_WP.toRotationMatrix()(2, 2) >= std::cos(kUprightTiltRad);
    st.on_back = latched_ == k || (magnet_site_ >= 0 && RestsOnBack(k));
    if (!st.on_back) {
      // Or lying on the body's top without the magnet: a contact with the body geom from above.
      for (int c = 0; c < d->ncon; ++c) {
        const mjContact& con = d->contact[c];
        const int other = con.geom1 == body_geom_ ? con.geom2 : (con.geom2 == body_geom_ ? con.geom1 : -1);
        if (other < 0) continue;
        int b = m_->geom_bodyid[other];
        while (b != 0 && b != package_body_[k]) b = m_->body_parentid[b];
        if (b == package_body_[k] && st.pos_W_m.z() > truth_.p_WB_m.z()) st.on_back = true;
      }
    }
    out.push_back(st);
  }
  return out;
}

double MujocoRobot::FootTouchN(int limb) const {
  const mjData* d = d_.get();
  double f = d->sensordata[touch_adr_[limb]];
  for (int w = 0; w < 2; ++w)
    if (wing_touch_adr_[limb][w] >= 0) f += d->sensordata[wing_touch_adr_[limb][w]];
  return f;
}

void MujocoRobot::ReadGroundTruth() {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  truth_.t_s = d->time;
  const int root = m->jnt_qposadr[m->body_jntadr[body_id_]];
  const int root_dof = m->jnt_dofadr[m->body_jntadr[body_id_]];
  truth_.p_WB_m = Vec3(d->qpos[root], d->qpos[root + 1], d->qpos[root + 2]);
  truth_.q_WB = Quat(d->qpos[root + 3], d->qpos[root + 4], d->qpos[root + 5], d->qpos[root + 6]).normalized();
  truth_.v_WB_mps = Vec3(d->qvel[root_dof], d->qvel[root_dof + 1], d->qvel[root_dof + 2]);
  truth_.w_B_radps = Vec3(d->qvel[root_dof + 3], d->qvel[root_dof + 4], d->qvel[root_dof + 5]);
  for (int i = 0; i < kNumLimbs; ++i) {
    truth_.p_WF_m[i] = Vec3(d->site_xpos + 3 * foot_site_[i]);
    truth_.f_WF_n[i].setZero();
  }
  truth_.body_contact = false;
  truth_.caster_contact = false;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int g1 = con.geom1, g2 = con.geom2;
    const bool terrain1 = geom_is_terrain_[g1], terrain2 = geom_is_terrain_[g2];
    if (!terrain1 && !terrain2) continue;
    const int robot_geom = terrain1 ? g2 : g1;
    if (geom_is_body_[robot_geom]) truth_.body_contact = true;
    if (geom_is_caster_[robot_geom]) truth_.caster_contact = true;
    for (int i = 0; i < kNumLimbs; ++i) {
      // The foot sphere and what hangs on the foot (wings, the manipulation tools): the bodies
      // below the tibia's.
      const int tibia = m->geom_bodyid[foot_geom_[i]];
      int b = m->geom_bodyid[robot_geom];
      const bool on_foot = b != tibia && [&] {
        while (b != 0 && b != tibia) b = m->body_parentid[b];
        return b == tibia;
      }();
      if (robot_geom != foot_geom_[i] && !on_foot) continue;
      mjtNum f_c[6];
      mj_contactForce(m, d, c, f_c);
      // The normal (frame row 0) points from geom1 to geom2; the force acts on geom2.
      Vec3 f_W = Vec3::Zero();
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) f_W[k] += con.frame[3 * r + k] * f_c[r];
      truth_.f_WF_n[i] += (robot_geom == g2) ? f_W : Vec3(-f_W);
    }
  }
}

}  // namespace alphred::sim
