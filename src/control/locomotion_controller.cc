#include "control/locomotion_controller.h"

#include <cmath>
#include <limits>

#include "control/ground_plane.h"
#include "core/config_error.h"
#include "core/so3.h"
#include "model/leg_dynamics.h"

namespace alphred {
namespace {
constexpr double kPlanYawGain_per_s = 2.0;   // heading error to yaw-rate command when tracking a plan
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kGravity_mps2 = 9.81;
// Largest tracking-error shift of a planned foothold. 6 cm held 7 of 24 pushes of 0.5-0.7 m/s
// on nlp_obstacle (a 0.7 m/s push asks for a capture-point shift of ~0.14 m); 0.3 m holds 19
// (docs/robustness.md). Nominal runs never reach 6 cm: their logs are unchanged.
constexpr double kMaxPlanFootholdFeedback_m = 0.3;
}  // namespace

LocomotionController::LocomotionController(const RobotModel& params, const LocomotionConfig& config,
                                           std::unique_ptr<StanceStrategy> stance)
    : params_(params),
      config_(config),
      kinematics_(params.kinematics()),
      swing_(params),
      planner_(params, config.pose, config.footsteps),
      stance_(std::move(stance)) {
  for (auto& l : limbs_) l = LimbStateMachine(config.limb);
  state_.plan = &plan_;
  for (int i = 0; i < kNumLimbs; ++i) state_.limb[i] = &limbs_[i];
  state_.height_des_m = params.mode_pose(config.pose).base_height_m;
}

void LocomotionController::Configure(const ControllerContext& context) {
  if (context.schedule == nullptr) throw ConfigError("controller", "gait", "locomotion needs a gait schedule");
  Controller::Configure(context);
  schedule_ = context.schedule;
  tracker_ = context.plan;
  state_.schedule = schedule_;
}

void LocomotionController::Reset() {
  active_ = false;
  safe_stand_ = false;
  stance_->Reset();
}

void LocomotionController::Activate(const ControlInput& in) {
  const BodyState& x = *in.state;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  start_foot_z_W_m_ = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 p_W = x.p_WB_m + R_WB * kinematics_.FootPosition(i, in.sensors->q_rad.segment<3>(3 * i));
    limbs_[i].Reset(LimbState::kStance, in.t_s, p_W, schedule_->swing_s());
    stance_foot_W_m_[i] = p_W;
    start_foot_z_W_m_ += p_W.z() / kNumLimbs;
  }
  state_.ground_z_W_m = 0.0;
  state_.ground_slope_W.setZero();
  state_.p_des_W_m = Vec3(x.p_WB_m.x(), x.p_WB_m.y(), state_.height_des_m);
  state_.yaw_des_rad = YawOf(R_WB);
  last_t_s_ = in.t_s;
  active_ = true;
}

// The ground under the body: the least-squares plane z = a + b (x - x_c) + c (y - y_c)
// through where the four feet last stood (a foot counts while stance-owned and in contact),
// relative to the start, low-passed so that each touchdown moves the reference smoothly.
// With the feet nearly on a line (they never are in ALPHRED-2's stances) only the height
// is kept; with the feet off one plane (max_ground_fit_residual_m) the slope is held.
void LocomotionController::UpdateGround(double dt) {
  LocomotionState& st = state_;
  LimbArray3 feet;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (limbs_[i].output().stance_owned && contact_[i]) stance_foot_W_m_[i] = st.p_WF_m[i];
    feet[i] = stance_foot_W_m_[i] - Vec3(0.0, 0.0, start_foot_z_W_m_);
  }
  const GroundPlaneFit fit = FitGroundPlane(feet);
  const bool planar = fit.max_residual_m <= config_.max_ground_fit_residual_m;
  const Vec2 slope = planar ? fit.slope : st.ground_slope_W;
  const double z_body = fit.z_mean_m + slope.dot(st.p_WB_m.head<2>() - fit.centroid_W_m);
  const double a = std::min(1.0, dt / config_.ground_filter_s);
  st.ground_z_W_m += a * (z_body - st.ground_z_W_m);
  if (planar) st.ground_slope_W += a * (fit.slope - st.ground_slope_W);
  // The slope in the heading frame: rising ahead (+x) means nose up, pitch < 0 (Ry lowers
  // +x for pitch > 0); rising to the left (+y) means roll > 0 (Rx lifts +y).
  const double yaw = YawOf(st.R_WB);
  const double sx = std::cos(yaw) * st.ground_slope_W.x() + std::sin(yaw) * st.ground_slope_W.y();
  const double sy = -std::sin(yaw) * st.ground_slope_W.x() + std::cos(yaw) * st.ground_slope_W.y();
  const double lim = config_.max_terrain_tilt_rad;
  st.pitch_des_rad = std::clamp(-std::atan(sx), -lim, lim);
  st.roll_des_rad = std::clamp(std::atan(sy), -lim, lim);
}

bool LocomotionController::Standing(int leg, double t_s) const {
  return t_s < schedule_->start_s() || t_s + 1e-9 >= state_.stand_from_s[leg];
}

void LocomotionController::ReportSupport(double t_s) {
  if (context_.support == nullptr) return;
  SupportState& m = context_.support->Loan();
  for (int i = 0; i < kNumLimbs; ++i) m.stance_owned[i] = limbs_[i].output().stance_owned;
  m.ground.z_W_m = state_.ground_z_W_m;
  m.ground.slope_W = state_.ground_slope_W;
  m.ground.anchor_xy_W_m = state_.p_WB_m.head<2>();
  context_.support->Publish(t_s);
}

ControlStatus LocomotionController::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  // The plan of this cycle (planner: zmp_qp | nlp; the behaviour layer advanced it).
  const bool planned = tracker_ != nullptr && tracker_->active();
  state_.tracker = planned ? tracker_ : nullptr;
  for (int i = 0; i < kNumLimbs; ++i)
    state_.stand_from_s[i] = planned ? tracker_->StandFrom_s(i) : LocomotionState::kInf;
  for (int i = 0; i < kNumLimbs; ++i) contact_[i] = in.contacts->contact[i];
  if (safe_stand_ || stance_->wants_safe_stand()) {
    SafeStand(in, out);
    ReportSupport(in.t_s);
    return ControlStatus::kSafeStand;
  }
  const hal::SensorFrame& s = *in.sensors;
  const BodyState& x = *in.state;
  LocomotionState& st = state_;
  st.t_s = in.t_s;
  st.p_WB_m = x.p_WB_m;
  st.R_WB = x.q_WB.toRotationMatrix();
  st.v_WB_mps = x.v_WB_mps;
  st.w_B_radps = x.w_B_radps;
  st.command = in.command.velocity;
  const double yaw = YawOf(st.R_WB);

  const double dt = std::max(0.0, in.t_s - last_t_s_);
  last_t_s_ = in.t_s;
  Vec3 v_cmd_W;
  if (planned) {
    // The plan's CoM (D 3.4) in x-y; height and attitude from the ground plane as on the
    // straight line. Each plan keeps one heading (a turn command turns the next plan's frame,
    // PlanningLoop::PlanNext).
    const PlanReference r = tracker_->Sample(in.t_s);
    v_cmd_W << r.v_W_mps.head<2>(), 0.0;
    st.p_des_W_m << r.p_W_m.head<2>(), st.ground_z_W_m + st.height_des_m;
    // The plan's frame has one heading (D 3.4.3.2): the yaw reference is that heading, and
    // a yaw-rate command steers the heading error away (nothing else would: the MPC's yaw
    // reference starts at the measured yaw, D (4.64)), so footholds planned in the plan's
    // frame stay where the legs reach.
    st.yaw_des_rad = tracker_->current().yaw_W_rad;
    const double yaw_error = std::remainder(st.yaw_des_rad - yaw, kTwoPi);
    const Vec3 v_B = RotationFromRollPitchYaw(0, 0, yaw).transpose() * v_cmd_W;
    st.command = VelocityCommand{v_B.x(), v_B.y(), std::clamp(kPlanYawGain_per_s * yaw_error, -0.5, 0.5)};
  } else {
    // Straight-line reference (D 2.3), re-anchored when it drifts away (D 4.3.6.1).
    v_cmd_W = RotationFromRollPitchYaw(0, 0, st.yaw_des_rad) * Vec3(in.command.velocity.vx_mps, in.command.velocity.vy_mps, 0);
    st.p_des_W_m += dt * v_cmd_W;
    st.p_des_W_m.z() = st.ground_z_W_m + st.height_des_m;
    st.yaw_des_rad += dt * in.command.velocity.yaw_rate_radps;
    if ((st.p_des_W_m - x.p_WB_m).head<2>().norm() > config_.reanchor_distance_m)
      st.p_des_W_m.head<2>() = x.p_WB_m.head<2>();
  }

  // Footsteps (D (3.3)).
  FootstepInput fin;
  fin.t_s = in.t_s;
  fin.p_WB_m = x.p_WB_m;
  fin.yaw_rad = yaw;
  fin.v_WB_mps = x.v_WB_mps;
  fin.v_des_B_mps = Vec2(st.command.vx_mps, st.command.vy_mps);
  fin.yaw_rate_des_radps = st.command.yaw_rate_radps;
  fin.ground_z_W_m = 0.0;
  planner_.Plan(*schedule_, fin, &plan_);
  for (int i = 0; i < kNumLimbs; ++i) {
    if (planned) {
      tracker_->Footholds(in.t_s, i, &plan_.legs[i]);   // the plan's (z: the map's terrain)
      // The plan starts from the previous plan's state, not the robot's (D 3.4.3.2): the
      // coming foothold moves with the robot's tracking error, position and the
      // capture-point term of D (3.3), the feedback that keeps a trot's error from growing
      // (its support line leaves the stance forces little lateral authority), as the
      // footstep planner's footholds follow the body. Bounded, so the foothold stays near
      // the vision's choice.
      if (plan_.legs[i].num_steps > 0) {
        Vec2 d = (x.p_WB_m - st.p_des_W_m).head<2>() +
                 std::sqrt(st.height_des_m / kGravity_mps2) * (x.v_WB_mps - v_cmd_W).head<2>();
        if (d.norm() > kMaxPlanFootholdFeedback_m) d *= kMaxPlanFootholdFeedback_m / d.norm();
        plan_.legs[i].steps[0].p_W_m.head<2>() += d;
      }
      continue;
    }
    // Footholds on the ground plane (the planner puts them on z = 0).
    for (int k = 0; k < plan_.legs[i].num_steps; ++k)
      plan_.legs[i].steps[k].p_W_m.z() += st.GroundAt(plan_.legs[i].steps[k].p_W_m.head<2>());
  }

  // Limb state machines (D 4.1).
  const double desired_speed = std::hypot(st.command.vx_mps, st.command.vy_mps);
  // Support guard (beyond D): a stance leg whose swing is due keeps standing while fewer
  // than min_support other legs hold the ground (a pair that bounced on touchdown, say),
  // for at most max_liftoff_delay of the swing; otherwise the robot would drop. A leg
  // holds the ground when it is stance-owned and its measured contact (fused or switch) says
  // so: a foot that has bounced off is still ST / ETD until the 5 ms loss debounce passes.
  // The pronk lifts every foot at once by design (its flight): no guard on its liftoffs.
  const int min_liftoff_support = schedule_->gait() == GaitType::kPronk ? 0 : config_.min_support_legs;
  int supporting = 0;
  for (int i = 0; i < kNumLimbs; ++i) supporting += limbs_[i].output().stance_owned && contact_[i] ? 1 : 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    st.q[i] = s.q_rad.segment<3>(3 * i);
    st.qd[i] = s.qd_radps.segment<3>(3 * i);
    st.phase[i] = schedule_->Phase(i, in.t_s);
    const bool plan_stand = in.t_s + 1e-9 >= st.stand_from_s[i];
    if (plan_stand) {   // the plan's safe stop: this leg has no step left
      st.phase[i].in_stance = true;
      st.phase[i].time_to_liftoff_s = LocomotionState::kInf;
    }
    const Vec3 p_BF = kinematics_.FootPosition(i, st.q[i]);
    st.p_WF_m[i] = x.p_WB_m + st.R_WB * p_BF;
    LimbInput li;
    li.t_s = in.t_s;
    // Every foot stands until the gait starts, and after its last planned step.
    const bool before_gait = Standing(i, in.t_s);
    bool hold = false;
    if (!st.phase[i].in_stance && limbs_[i].output().stance_owned) {
      const bool others_support = supporting - 1 >= min_liftoff_support;
      const bool late = st.phase[i].elapsed_s > config_.max_liftoff_delay * st.phase[i].duration_s;
      hold = !others_support && !late;
      if (!hold && contact_[i]) --supporting;   // this leg leaves the ground now
    }
    li.desired_contact = before_gait || st.phase[i].in_stance || hold;
    li.time_to_touchdown_s = before_gait ? 0.0 : st.phase[i].time_to_touchdown_s;
    li.contact = contact_[i];
    li.p_WF_m = st.p_WF_m[i];
    // Over the ground: the slip test of D 4.1.1 (see limb_state_machine.h).
    const Vec3 v_BF = kinematics_.Jacobian(i, st.q[i]) * st.qd[i];
    li.v_WF_mps = x.v_WB_mps + st.R_WB * (x.w_B_radps.cross(p_BF) + v_BF);
    li.desired_speed_mps = desired_speed;
    // The support guard applies to slips too: a sliding foot stays while it is needed.
    li.slip_liftoff_allowed = !(limbs_[i].output().stance_owned && contact_[i]) ||
                              supporting - 1 >= config_.min_support_legs;
    li.foothold_W_m = plan_.legs[i].num_steps > 0 ? plan_.legs[i].steps[0].p_W_m : st.p_WF_m[i];
    li.foothold_W_m.z() -= config_.swing_touchdown_depth_m;
    limbs_[i].Update(li);
  }

  UpdateGround(dt);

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

  // Torque for every leg, unless the strategy runs its stance legs by joint position; then
  // the HAL's motor PD holds those and the other legs get zero gains (pure torque).
  bool position = false;
  for (int i = 0; i < kNumLimbs; ++i) {
    StanceJointTarget jt;
    const bool held = limbs_[i].output().stance_owned && stance_->JointTargets(i, &jt);
    position = position || held;
    out.tau_ff_nm.segment<3>(3 * i) = tau[i];
    out.q_des_rad.segment<3>(3 * i) = held ? jt.q_rad : st.q[i];
    out.qd_des_radps.segment<3>(3 * i) = held ? jt.qd_radps : Vec3::Zero();
    out.kp_nm_per_rad.segment<3>(3 * i) = held ? jt.kp_nm_per_rad : Vec3::Zero();
    out.kd_nms_per_rad.segment<3>(3 * i) = held ? jt.kd_nms_per_rad : Vec3::Zero();
    out.wing_des_rad[i] = 0.0;
  }
  out.mode = position ? hal::CommandMode::kPositionPd : hal::CommandMode::kTorque;

  reference_.p_WB_m = st.p_des_W_m;
  reference_.rpy_rad = Vec3(st.roll_des_rad, st.pitch_des_rad, st.yaw_des_rad);
  reference_.v_WB_mps = v_cmd_W;
  reference_.w_B_radps = Vec3(0, 0, st.command.yaw_rate_radps);
  ReportSupport(in.t_s);
  return ControlStatus::kRunning;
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
