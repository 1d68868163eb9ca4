#include "core/so3.h"
#include "control/stand_controller.h"

#include <cmath>

#include "core/ramp.h"

namespace alphred {

StandController::StandController(const RobotModel& params, ModePoseId pose, const StandConfig& config)
    : params_(params),
      kinematics_(params.kinematics()),
      dynamics_(params),
      config_(config),
      pose_(params.mode_pose(pose)) {}

void StandController::Activate(const ControlInput& in) {
  const hal::SensorFrame& s = *in.sensors;
  const BodyState& x = *in.state;
  for (int i = 0; i < kNumLimbs; ++i) start_foot_B_m_[i] = kinematics_.FootPosition(i, s.q_rad.segment<3>(3 * i));
  t_start_s_ = in.t_s;
  start_height_m_ = x.p_WB_m.z();
  start_xy_W_m_ = x.p_WB_m.head<2>();
  start_yaw_rad_ = YawOf(x.q_WB.toRotationMatrix());
  active_ = true;
}

ControlStatus StandController::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  const hal::SensorFrame& s = *in.sensors;
  const BodyState& x = *in.state;
  const double ramp = CosineRamp((in.t_s - t_start_s_) / config_.rise_time_s);

  int n_stance = 0;
  for (bool st : pose_.stance) n_stance += st ? 1 : 0;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  const Vec3 g_B = GravityInBody(R_WB);
  // The leg pushes on the ground with -f, f = (0, 0, m g / n) the ground's share per foot.
  const Vec3 push_B = R_WB.transpose() * Vec3(0, 0, -params_.total_mass_kg * kGravity / n_stance);

  out.mode = hal::CommandMode::kPositionPd;
  out.qd_des_radps.setZero();
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 target_B = start_foot_B_m_[i] + ramp * (pose_.foot_pos_B_m[i] - start_foot_B_m_[i]);
    Vec3 q_des;
    // Unreachable or limited targets come back clamped and finite: track those.
    kinematics_.InverseKinematics(i, target_B, &q_des);
    const Vec3 q = s.q_rad.segment<3>(3 * i);
    Vec3 tau = dynamics_.Gravity(i, q, g_B, s.wing_rad[i]);
    if (pose_.stance[i]) tau += ramp * kinematics_.Jacobian(i, q).transpose() * push_B;
    out.q_des_rad.segment<3>(3 * i) = q_des;
    out.tau_ff_nm.segment<3>(3 * i) = tau;
    out.kp_nm_per_rad.segment<3>(3 * i).setConstant(config_.kp_nm_per_rad);
    out.kd_nms_per_rad.segment<3>(3 * i).setConstant(config_.kd_nms_per_rad);
    out.wing_des_rad[i] = 0.0;
    reference_.contact[i] = pose_.stance[i];
  }
  reference_.p_WB_m = Vec3(start_xy_W_m_.x(), start_xy_W_m_.y(),
                           start_height_m_ + ramp * (pose_.base_height_m - start_height_m_));
  reference_.rpy_rad = Vec3(0, 0, start_yaw_rad_);
  reference_.v_WB_mps.setZero();
  reference_.w_B_radps.setZero();
  return ControlStatus::kRunning;
}

}  // namespace alphred
