#include "testing/synthetic_gait.h"

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/LU>

#include "core/config_error.h"

namespace alphred::mpc {

std::string_view ToString(SyntheticGaitKind kind) {
  switch (kind) {
    case SyntheticGaitKind::kStand: return "stand";
    case SyntheticGaitKind::kTrot: return "trot";
  }
  return "unknown";
}

SyntheticGaitKind ParseSyntheticGaitKind(std::string_view text) {
  for (SyntheticGaitKind k : {SyntheticGaitKind::kStand, SyntheticGaitKind::kTrot}) {
    if (text == ToString(k)) return k;
  }
  throw ConfigError("synthetic_gait", "kind", "unknown gait '" + std::string(text) + "' (stand | trot)");
}

SyntheticGait::SyntheticGait(const RobotModel& robot, const MpcConfig& config,
                             const SyntheticGaitParams& gait, const LegDynamics* dynamics)
    : config_(config), gait_(gait), dynamics_(dynamics) {
  const ModePose& pose = robot.mode_pose(ModePoseId::kDynamic);
  for (int i = 0; i < kNumLimbs; ++i) nominal_xy_B_[i] = pose.foot_pos_B_m[i].head<2>();
  foot_z_m_ = pose.base_height_m + pose.foot_pos_B_m[0].z();   // sphere centre above ground
  // The robot's diagonals (by role) half a cycle apart.
  const auto pairs = robot.roles.TrotPairs();
  for (int k = 0; k < 2; ++k) {
    offset_[pairs[0][k]] = 0.0;
    offset_[pairs[1][k]] = 0.5;
  }
}

double SyntheticGait::Phase(int limb, double t, long* cycle) const {
  const double T = gait_.stance_s + gait_.swing_s;
  const double c = t / T + offset_[limb];
  const double whole = std::floor(c);
  *cycle = static_cast<long>(whole);
  return c - whole;
}

bool SyntheticGait::InStance(int limb, double t) const {
  if (gait_.kind == SyntheticGaitKind::kStand) return true;
  long cycle;
  return Phase(limb, t, &cycle) < gait_.stance_s / (gait_.stance_s + gait_.swing_s);
}

Vec3 SyntheticGait::Foothold(int limb, double t_td, double t, const StateVec& x0,
                             const Vec3& v_cmd_W, const ReferenceCommand& command) const {
  const double dt = t_td - t;
  const double yaw_td = x0[kTheta + 2] + command.velocity.yaw_rate_radps * dt;
  const Vec2 p_C = x0.segment<2>(kPos) + dt * v_cmd_W.head<2>();
  const double k_v = std::sqrt(command.height_m / config_.gravity_mps2);
  const Vec2 r = RotZ(yaw_td).topLeftCorner<2, 2>() * nominal_xy_B_[limb];
  const Vec2 p = p_C + r + 0.5 * gait_.stance_s * v_cmd_W.head<2>() +
                 k_v * (x0.segment<2>(kVel) - v_cmd_W.head<2>());
  return Vec3(p.x(), p.y(), foot_z_m_);
}

void SyntheticGait::SwingFoot(const Vec3& p0, const Vec3& p1, double tau, Vec3* p, Vec3* v,
                              Vec3* a) const {
  const double w = 2.0 * std::numbers::pi;
  const double T = gait_.swing_s;
  const double h = gait_.swing_height_m;
  // Cycloid s(tau) = tau - sin(w tau) / w: zero velocity and acceleration at both ends.
  const double s = tau - std::sin(w * tau) / w;
  const double ds = (1.0 - std::cos(w * tau)) / T;
  const double dds = w * std::sin(w * tau) / (T * T);
  const Vec3 delta = p1 - p0;
  *p = p0 + s * delta;
  *v = ds * delta;
  *a = dds * delta;
  p->z() = foot_z_m_ + 0.5 * h * (1.0 - std::cos(w * tau));
  v->z() = 0.5 * h * w * std::sin(w * tau) / T;
  a->z() = 0.5 * h * w * w * std::cos(w * tau) / (T * T);
}

void SyntheticGait::Fill(double t, const StateVec& x0, const ReferenceCommand& command,
                         MpcInput* input) {
  BuildReference(config_, x0, command, x0.segment<2>(kPos), input);
  const Vec3 v_cmd_W = RotZ(x0[kTheta + 2]) * Vec3(command.velocity.vx_mps, command.velocity.vy_mps, 0.0);
  const double T = gait_.stance_s + gait_.swing_s;
  const double stance_frac = gait_.stance_s / T;
  const bool stand = gait_.kind == SyntheticGaitKind::kStand;

  for (int i = 0; i < kNumLimbs; ++i) {
    long cycle;
    const double phase = Phase(i, t, &cycle);
    const bool stance = stand || phase < stance_frac;
    if (!initialized_[i]) {
      // First call: the foot is (or last stood) under its nominal point.
      stance_foothold_[i] = Foothold(i, t, t, x0, Vec3::Zero(), command);
      stance_foothold_[i].head<2>() =
          x0.segment<2>(kPos) + RotZ(x0[kTheta + 2]).topLeftCorner<2, 2>() * nominal_xy_B_[i];
      stance_cycle_[i] = cycle;
      initialized_[i] = true;
    } else if (stance && !stand && stance_cycle_[i] != cycle) {
      stance_foothold_[i] = Foothold(i, t - phase * T, t, x0, v_cmd_W, command);   // touchdown
      stance_cycle_[i] = cycle;
    }
  }

  for (int k = 0; k < config_.horizon; ++k) {
    const double t_k = t + k * config_.dt_s;
    const Vec3 p_C = k == 0 ? Vec3(x0.segment<3>(kPos)) : Vec3(input->x_ref[k].segment<3>(kPos));
    const Vec3 v_C = k == 0 ? Vec3(x0.segment<3>(kVel)) : Vec3(input->x_ref[k].segment<3>(kVel));
    const double yaw = k == 0 ? x0[kTheta + 2] : input->x_ref[k][kTheta + 2];
    for (int i = 0; i < kNumLimbs; ++i) {
      long cycle;
      const double phase = Phase(i, t_k, &cycle);
      SwingLegPrediction& swing = input->swing[k][i];
      swing = SwingLegPrediction{};
      if (stand || phase < stance_frac) {
        input->contact[k][i] = true;
        input->p_WF[k][i] = (stand || cycle == stance_cycle_[i])
                                ? stance_foothold_[i]
                                : Foothold(i, t_k - phase * T, t, x0, v_cmd_W, command);
        continue;
      }
      input->contact[k][i] = false;
      const double t_lo = t_k - (phase - stance_frac) * T;
      const Vec3 p0 = cycle == stance_cycle_[i]
                          ? stance_foothold_[i]
                          : Foothold(i, t_lo - gait_.stance_s, t, x0, v_cmd_W, command);
      const Vec3 p1 = Foothold(i, t_lo + gait_.swing_s, t, x0, v_cmd_W, command);
      Vec3 p, v, a;
      SwingFoot(p0, p1, (t_k - t_lo) / gait_.swing_s, &p, &v, &a);
      input->p_WF[k][i] = p;
      if (dynamics_ == nullptr) {
        swing = PredictSwingLegPointMass(config_.swing_point_mass_kg, p, a);
        continue;
      }
      // Joint-space prediction on the planned body pose (roll = pitch = 0 in the plan).
      const Mat3 R_WB = RotZ(yaw);
      const Vec3 p_BF = R_WB.transpose() * (p - p_C);
      Vec3 q;
      dynamics_->kinematics().InverseKinematics(i, p_BF, &q);   // nearest pose if unreachable
      const Mat3 J = dynamics_->kinematics().Jacobian(i, q);
      const Vec3 v_B = R_WB.transpose() * (v - v_C);
      const Vec3 qd = J.partialPivLu().solve(v_B);
      swing = PredictSwingLeg(*dynamics_, i, q, qd, R_WB.transpose() * a, R_WB, p,
                              config_.swing_point_mass_kg);
    }
  }
}

}  // namespace alphred::mpc
