#include "control/locomotion_controller.h"

#include <cmath>

#include "core/so3.h"
#include "model/leg_dynamics.h"

namespace alphred {

LocomotionController::LocomotionController(const RobotParams& params, const LocomotionConfig& config,
                                           std::unique_ptr<StanceStrategy> stance)
    : params_(params),
      config_(config),
      kinematics_(params),
      swing_(params),
      schedule_(config.gait, config.stance_s, config.swing_s, config.gait_start_s),
      planner_(params, config.mode, config.footsteps),
      stance_(std::move(stance)) {
  for (auto& l : limbs_) l = LimbStateMachine(config.limb);
  state_.schedule = &schedule_;
  state_.plan = &plan_;
  for (int i = 0; i < kNumLimbs; ++i) state_.limb[i] = &limbs_[i];
  state_.height_des_m = params.ModePoseByName(config.mode).base_height_m;
}

void LocomotionController::Start(const ControlInput& in) {
  const BodyState& x = *in.state;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  start_foot_z_W_m_ = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 p_W = x.p_WB_m + R_WB * kinematics_.FootPosition(i, in.sensors->q_rad.segment<3>(3 * i));
    limbs_[i].Reset(LimbState::kStance, in.t_s, p_W, config_.swing_s);
    stance_foot_z_W_m_[i] = p_W.z();
    start_foot_z_W_m_ += p_W.z() / kNumLimbs;
  }
  state_.ground_z_W_m = 0.0;
  state_.p_des_W_m = Vec3(x.p_WB_m.x(), x.p_WB_m.y(), state_.height_des_m);
  state_.yaw_des_rad = YawOf(R_WB);
  last_t_s_ = in.t_s;
  started_ = true;
}

// The ground under the body: the mean height of where the four feet last stood (a foot
// counts while stance-owned with its switch closed), relative to the start, low-passed so
// that each touchdown moves the reference smoothly.
void LocomotionController::UpdateGround(const hal::SensorFrame& s, double dt) {
  double mean_z = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (limbs_[i].output().stance_owned && s.contact[i]) stance_foot_z_W_m_[i] = state_.p_WF_m[i].z();
    mean_z += stance_foot_z_W_m_[i] / kNumLimbs;
  }
  const double a = std::min(1.0, dt / config_.ground_filter_s);
  state_.ground_z_W_m += a * (mean_z - start_foot_z_W_m_ - state_.ground_z_W_m);
}

void LocomotionController::Update(const ControlInput& in, hal::JointCommand& out) {
  RememberSwitches(*in.sensors);
  if (!started_) Start(in);
  if (safe_stand_ || stance_->wants_safe_stand()) {
    SafeStand(in, out);
    return;
  }
  const hal::SensorFrame& s = *in.sensors;
  const BodyState& x = *in.state;
  LocomotionState& st = state_;
  st.t_s = in.t_s;
  st.p_WB_m = x.p_WB_m;
  st.R_WB = x.q_WB.toRotationMatrix();
  st.v_WB_mps = x.v_WB_mps;
  st.w_B_radps = x.w_B_radps;
  st.command = in.command;
  const double yaw = YawOf(st.R_WB);

  // Straight-line reference (D 2.3), re-anchored when it drifts away (D 4.3.6.1).
  const double dt = std::max(0.0, in.t_s - last_t_s_);
  last_t_s_ = in.t_s;
  const Vec3 v_cmd_W = RotationFromRollPitchYaw(0, 0, st.yaw_des_rad) * Vec3(in.command.vx_mps, in.command.vy_mps, 0);
  st.p_des_W_m += dt * v_cmd_W;
  st.p_des_W_m.z() = st.ground_z_W_m + st.height_des_m;
  st.yaw_des_rad += dt * in.command.yaw_rate_radps;
  if ((st.p_des_W_m - x.p_WB_m).head<2>().norm() > config_.reanchor_distance_m)
    st.p_des_W_m.head<2>() = x.p_WB_m.head<2>();

  // Footsteps (D (3.3)).
  FootstepInput fin;
  fin.t_s = in.t_s;
  fin.p_WB_m = x.p_WB_m;
  fin.yaw_rad = yaw;
  fin.v_WB_mps = x.v_WB_mps;
  fin.v_des_B_mps = Vec2(in.command.vx_mps, in.command.vy_mps);
  fin.yaw_rate_des_radps = in.command.yaw_rate_radps;
  fin.ground_z_W_m = 0.0;
  planner_.Plan(schedule_, fin, &plan_);

  // Limb state machines (D 4.1).
  const double desired_speed = std::hypot(in.command.vx_mps, in.command.vy_mps);
  // Support guard (beyond D): a stance leg whose swing is due keeps standing while fewer
  // than min_support other legs hold the ground (a pair that bounced on touchdown, say),
  // for at most max_liftoff_delay of the swing; otherwise the robot would drop. A leg
  // holds the ground when it is stance-owned and its switch reads contact: a foot that
  // has bounced off is still ST / ETD until the 5 ms loss debounce passes.
  int supporting = 0;
  for (int i = 0; i < kNumLimbs; ++i) supporting += limbs_[i].output().stance_owned && s.contact[i] ? 1 : 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    st.q[i] = s.q_rad.segment<3>(3 * i);
    st.qd[i] = s.qd_radps.segment<3>(3 * i);
    st.phase[i] = schedule_.Phase(i, in.t_s);
    const Vec3 p_BF = kinematics_.FootPosition(i, st.q[i]);
    st.p_WF_m[i] = x.p_WB_m + st.R_WB * p_BF;
    LimbInput li;
    li.t_s = in.t_s;
    // Every foot stands until the gait starts.
    const bool before_gait = in.t_s < config_.gait_start_s;
    bool hold = false;
    if (!st.phase[i].in_stance && limbs_[i].output().stance_owned) {
      const bool others_support = supporting - 1 >= config_.min_support_legs;
      const bool late = st.phase[i].elapsed_s > config_.max_liftoff_delay * st.phase[i].duration_s;
      hold = !others_support && !late;
      if (!hold && s.contact[i]) --supporting;   // this leg leaves the ground now
    }
    li.desired_contact = before_gait || st.phase[i].in_stance || hold;
    li.time_to_touchdown_s = before_gait ? 0.0 : st.phase[i].time_to_touchdown_s;
    li.contact = s.contact[i];
    li.p_WF_m = st.p_WF_m[i];
    // Over the ground: the slip test of D 4.1.1 (see limb_state_machine.h).
    const Vec3 v_BF = kinematics_.Jacobian(i, st.q[i]) * st.qd[i];
    li.v_WF_mps = x.v_WB_mps + st.R_WB * (x.w_B_radps.cross(p_BF) + v_BF);
    li.desired_speed_mps = desired_speed;
    li.foothold_W_m = plan_.legs[i].num_steps > 0 ? plan_.legs[i].steps[0].p_W_m : st.p_WF_m[i];
    li.foothold_W_m.z() -= config_.swing_touchdown_depth_m;
    limbs_[i].Update(li);
  }

  UpdateGround(s, dt);

  // Stance legs from the strategy, the others by the swing law D (4.5).
  std::array<Vec3, kNumLimbs> tau{};
  stance_->Compute(st, &tau);
  const Vec3 g_B = GravityInBody(st.R_WB);
  for (int i = 0; i < kNumLimbs; ++i) {
    const LimbOutput& lo = limbs_[i].output();
    reference_.contact[i] = lo.stance_owned;
    reference_.limb_state[i] = static_cast<int>(lo.state);
    if (lo.stance_owned) continue;
    const FootTargetB target = FootTargetInBody(lo.target_W, x.p_WB_m, st.R_WB, x.v_WB_mps, x.w_B_radps);
    const SwingGains& gains = lo.low_impedance ? config_.touchdown_gains : config_.swing_gains;
    tau[i] = swing_.Compute(i, st.q[i], st.qd[i], target, gains, g_B, s.wing_rad[i]).tau_nm;
  }

  out.mode = hal::CommandMode::kTorque;
  for (int i = 0; i < kNumLimbs; ++i) {
    out.tau_ff_nm.segment<3>(3 * i) = tau[i];
    out.q_des_rad.segment<3>(3 * i) = st.q[i];
    out.qd_des_radps.segment<3>(3 * i).setZero();
    out.wing_des_rad[i] = 0.0;
  }
  out.kp_nm_per_rad.setZero();
  out.kd_nms_per_rad.setZero();

  reference_.p_WB_m = st.p_des_W_m;
  reference_.rpy_rad = Vec3(0, 0, st.yaw_des_rad);
  reference_.v_WB_mps = v_cmd_W;
  reference_.w_B_radps = Vec3(0, 0, in.command.yaw_rate_radps);
}

void LocomotionController::SafeStand(const ControlInput& in, hal::JointCommand& out) {
  if (!safe_stand_) {
    safe_stand_ = true;
    safe_q_ = in.sensors->q_rad;
  }
  // Hold the joints where they were, softly: the robot settles instead of flailing.
  out.mode = hal::CommandMode::kPositionPd;
  out.q_des_rad = safe_q_;
  out.qd_des_radps.setZero();
  out.tau_ff_nm.setZero();
  out.kp_nm_per_rad.setConstant(config_.damping_kp_nm_per_rad);
  out.kd_nms_per_rad.setConstant(config_.damping_kd_nms_per_rad);
  reference_.v_WB_mps.setZero();
  reference_.w_B_radps.setZero();
}

}  // namespace alphred
