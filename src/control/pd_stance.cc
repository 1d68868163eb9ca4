#include "control/pd_stance.h"

#include <algorithm>
#include <cmath>

#include "core/so3.h"
#include "core/yaml_values.h"

namespace alphred {

namespace {
double SignOf(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
}  // namespace

void ReadPdStanceGains(const YamlMap& m, PdStanceConfig* gains) {
  PdStanceConfig& g = *gains;
  g.kp_height_npm = yaml::NonNegative(m, "kp_height", g.kp_height_npm);
  g.kd_height_nspm = yaml::NonNegative(m, "kd_height", g.kd_height_nspm);
  g.kp_attitude_nprad = yaml::NonNegativeN<2>(m, "kp_attitude", g.kp_attitude_nprad);
  g.kd_attitude_nsprad = yaml::NonNegativeN<2>(m, "kd_attitude", g.kd_attitude_nsprad);
  g.kp_xy = yaml::NonNegativeN<2>(m, "kp_xy", g.kp_xy);
  g.kd_xy_nspm = yaml::NonNegativeN<2>(m, "kd_xy", g.kd_xy_nspm);
  g.kd_yaw_rate_nmsprad = yaml::NonNegative(m, "kd_yaw_rate", g.kd_yaw_rate_nmsprad);
  g.max_yaw_moment_nm = yaml::NonNegative(m, "max_yaw_moment", g.max_yaw_moment_nm);
  g.yaw_friction_use = yaml::NonNegative(m, "yaw_friction_use", g.yaw_friction_use);
  g.kp_height_position_ps = yaml::NonNegative(m, "kp_height_position", g.kp_height_position_ps);
  g.kd_height_position = yaml::NonNegative(m, "kd_height_position", g.kd_height_position);
  g.kp_attitude_position_mpsprad = yaml::NonNegativeN<2>(m, "kp_attitude_position", g.kp_attitude_position_mpsprad);
  g.kd_attitude_position_mprad = yaml::NonNegativeN<2>(m, "kd_attitude_position", g.kd_attitude_position_mprad);
  const std::array<double, 3> jkp = m.Doubles<3>("joint_kp", {g.joint_kp_nm_per_rad.x(), g.joint_kp_nm_per_rad.y(), g.joint_kp_nm_per_rad.z()});
  const std::array<double, 3> jkd = m.Doubles<3>("joint_kd", {g.joint_kd_nms_per_rad.x(), g.joint_kd_nms_per_rad.y(), g.joint_kd_nms_per_rad.z()});
  for (int k = 0; k < 3; ++k) {
    if (!(jkp[k] >= 0.0)) m.Fail("joint_kp", "must not be negative, got " + yaml::Num(jkp[k]));
    if (!(jkd[k] >= 0.0)) m.Fail("joint_kd", "must not be negative, got " + yaml::Num(jkd[k]));
    m.CheckRange("joint_kp", jkp[k], 0.0, yaml::kMaxWeight);
    m.CheckRange("joint_kd", jkd[k], 0.0, yaml::kMaxWeight);
  }
  g.joint_kp_nm_per_rad = Vec3(jkp[0], jkp[1], jkp[2]);
  g.joint_kd_nms_per_rad = Vec3(jkd[0], jkd[1], jkd[2]);
}

PdStance::PdStance(const RobotModel& params, const PdStanceConfig& config)
    : config_(config), dynamics_(params), total_mass_kg_(params.total_mass_kg) {
  const ModePose& pose = params.mode_pose(config.pose);
  pose_height_m_ = pose.base_height_m;
  const LegKinematics& kin = dynamics_.kinematics();
  for (int i = 0; i < kNumLimbs; ++i) {
    p0z_nominal_m_[i] = pose.foot_pos_B_m[i].z();
    const Vec3& r = kin.p_BH(i);
    sigma_[i] = Vec2(SignOf(r.y()), -SignOf(r.x()));
  }
}

void PdStance::PositionTargets(int i, const Vec3& q, const Vec3& p, const Vec3& pd,
                               const Mat3& J, const Vec2& att_velocity, double height_shift_m, double dt,
                               PdLegOutput* leg) const {
  // D (4.11) as a velocity: dz_i = k_ph (p0z - p_z) - k_dh pd_z + sigma_i . (K_pr psi + K_dr w).
  const double p0z = p0z_nominal_m_[i] + height_shift_m;
  const double dz_mps = config_.kp_height_position_ps * (p0z - p.z()) - config_.kd_height_position * pd.z() +
                        sigma_[i].dot(att_velocity);
  leg->z_ref_B_m = std::clamp(leg->z_ref_B_m + dz_mps * dt, p.z() - config_.max_z_lead_m, p.z() + config_.max_z_lead_m);
  const Vec3 target(leg->x_ref_B_m.x(), leg->x_ref_B_m.y(), leg->z_ref_B_m);
  Vec3 q_des = q;
  dynamics_.kinematics().InverseKinematics(i, target, &q_des);   // nearest reachable if not
  leg->joints.q_rad = q_des;
  const Vec3 v_target(leg->v_ref_B_mps.x(), leg->v_ref_B_mps.y(), dz_mps);
  const Eigen::FullPivLU<Mat3> lu(J);
  leg->joints.qd_radps = lu.isInvertible() ? Vec3(lu.solve(v_target)) : Vec3::Zero();
  leg->joints.kp_nm_per_rad = config_.joint_kp_nm_per_rad;
  leg->joints.kd_nms_per_rad = config_.joint_kd_nms_per_rad;
  leg->tau_nm = J.transpose() * leg->f_ff_B_n;   // the weight share; the module PD does the rest
}

bool PdStance::JointTargets(int limb, StanceJointTarget* target) const {
  if (!config_.position_output || !legs_[limb].active) return false;
  *target = legs_[limb].joints;
  return true;
}

void PdStance::Compute(const LocomotionState& s, std::array<Vec3, kNumLimbs>* tau_nm) {
  const double dt = started_ ? std::max(0.0, s.t_s - last_t_s_) : 0.0;
  last_t_s_ = s.t_s;
  started_ = true;

  const LegKinematics& kin = dynamics_.kinematics();
  int n_stance = 0;
  for (int i = 0; i < kNumLimbs; ++i) n_stance += s.limb[i]->output().stance_owned ? 1 : 0;
  const Vec3 g_B = GravityInBody(s.R_WB);
  const Vec3 f_ff = n_stance > 0 ? Vec3(total_mass_kg_ * g_B / n_stance) : Vec3::Zero();

  // Roll / pitch error against a level frame with the body's own yaw (s = diag(1, 1, 0)).
  const Mat3 R_WD = RotationFromRollPitchYaw(s.roll_des_rad, s.pitch_des_rad, YawOf(s.R_WB));
  const Vec3 psi = AttitudeError(R_WD, s.R_WB);
  const Vec2 att = config_.kp_attitude_nprad.cwiseProduct(psi.head<2>()) +
                   config_.kd_attitude_nsprad.cwiseProduct(s.w_B_radps.head<2>());
  // Position mode: the same attitude law as a z velocity.
  const Vec2 att_velocity = config_.kp_attitude_position_mpsprad.cwiseProduct(psi.head<2>()) +
                            config_.kd_attitude_position_mprad.cwiseProduct(s.w_B_radps.head<2>());
  const Vec3 v_d(s.command.vx_mps, s.command.vy_mps, 0.0);
  const Vec3 w_d(0.0, 0.0, s.command.yaw_rate_radps);
  const double height_shift_m = pose_height_m_ - s.height_des_m;   // higher body: feet lower in B
  const double yaw_moment_nm = std::clamp(config_.kd_yaw_rate_nmsprad * (s.command.yaw_rate_radps - s.w_B_radps.z()),
                                          -config_.max_yaw_moment_nm, config_.max_yaw_moment_nm);
  std::array<Vec3, kNumLimbs> p_BF{};   // stance feet, body frame
  double sum_r2 = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!s.limb[i]->output().stance_owned) continue;
    p_BF[i] = kin.FootPosition(i, s.q[i]);
    sum_r2 += p_BF[i].head<2>().squaredNorm();
  }

  for (int i = 0; i < kNumLimbs; ++i) {
    PdLegOutput& leg = legs_[i];
    if (!s.limb[i]->output().stance_owned) {
      leg.active = false;
      continue;
    }
    const Vec3& q = s.q[i];
    const Vec3& p = p_BF[i];
    const Mat3 J = kin.Jacobian(i, q);
    const Vec3 pd = J * s.qd[i];
    if (!leg.active) {
      leg.x_ref_B_m = p;   // latch where the foot landed
      leg.z_ref_B_m = p.z();
    } else {
      // Inverse of the desired body motion: translate at -v_d, rotate at -yaw_rate about
      // the body origin (exact rotation over dt).
      const double a = -s.command.yaw_rate_radps * dt;
      const double c = std::cos(a), sn = std::sin(a);
      const Vec3 x = leg.x_ref_B_m;
      leg.x_ref_B_m.x() = c * x.x() - sn * x.y() - v_d.x() * dt;
      leg.x_ref_B_m.y() = sn * x.x() + c * x.y() - v_d.y() * dt;
    }
    leg.active = true;
    leg.x_ref_B_m.z() = p.z();
    leg.v_ref_B_mps = -(v_d + w_d.cross(leg.x_ref_B_m));
    leg.v_ref_B_mps.z() = pd.z();

    const Vec3 m_diag = dynamics_.SwingScaling(i, q).diagonal();
    const Vec2 f_xy = config_.kp_xy.cwiseProduct(m_diag.head<2>()).cwiseProduct((leg.x_ref_B_m - p).head<2>()) +
                      config_.kd_xy_nspm.cwiseProduct((leg.v_ref_B_mps - pd).head<2>());
    Vec2 f_yaw = sum_r2 > 1e-6 ? Vec2(-yaw_moment_nm / sum_r2 * Vec2(-p.y(), p.x())) : Vec2::Zero();
    const double p0z = p0z_nominal_m_[i] + height_shift_m;
    leg.dz_height_n = config_.kp_height_npm * (p0z - p.z()) - config_.kd_height_nspm * pd.z();
    leg.dz_attitude_n = sigma_[i].dot(att);
    leg.f_ff_B_n = f_ff;
    const double f_z_n = leg.dz_height_n + leg.dz_attitude_n + f_ff.z();
    // The yaw share gives way first when the foot's tangential force would leave the
    // fraction `yaw_friction_use` of its friction cone (-f_z is how hard the leg pushes down).
    const double allowed_n = config_.yaw_friction_use * std::max(0.0, -f_z_n);   // f_z < 0: the leg pushes its foot down
    const double f_yaw_n = f_yaw.norm();
    if (f_yaw_n > allowed_n) f_yaw *= allowed_n / f_yaw_n;
    leg.f_B_n = Vec3(f_xy.x() + f_yaw.x(), f_xy.y() + f_yaw.y(), leg.dz_height_n + leg.dz_attitude_n) + f_ff;
    leg.tau_nm = J.transpose() * leg.f_B_n;
    if (config_.position_output) PositionTargets(i, q, p, pd, J, att_velocity, height_shift_m, dt, &leg);
    (*tau_nm)[i] = leg.tau_nm;
  }
}

}  // namespace alphred
