// The lift onto the back of D 5.2.2-5.3 (manip_scan.h, task/lift_path.h): regrip, lift_off,
// weigh, carry, tuck, latch; while the box is held, the slip watch and the pads' joints along
// the path.
#include <algorithm>
#include <cmath>

#include "behavior/manip_scan.h"
#include "core/ramp.h"

namespace alphred {

// After the hold: the lift-off first; the path onto the back is planned once the grip for the
// weighed mass has squeezed the faces to where the pads will hold them (task/lift_path.h).
void ManipScan::BeginLift(const ControlInput& in) {
  const double t = in.t_s;
  // The faces as the pads hold them now (flexed): D 5.2.2's centimetre inside is from here.
  for (int side = 0; side < 2; ++side) {
    face_ref_y_m_[side] = PadFaceInK(side, in).y();
    cap_nm_[side] = clamp_.clamp_cap_nm();
  }
  scene_ = Scene();
  plan_ = task::LiftPlan{};
  plan_.w[0] = {clamp_x_m_, scene_.clamp_z_m};
  plan_.w[1] = {clamp_x_m_, scene_.clamp_z_m + config_.lift_path.lift_off_m};
  bool off_ok = true;
  for (int side = 0; side < 2; ++side) {
    Vec3 q;
    double tool;
    task::ClampGeometry g;
    off_ok = off_ok && task::LiftPadJoints(params_, scene_, side, plan_.w[1].x_m, plan_.w[1].z_m, face_ref_y_m_[side],
                                           config_.lift_path.knee_sign, &q, &tool, &g);
  }
  if (!off_ok) {
    failure_ = "the lift-off is out of the pads' reach";
    Begin(Phase::kRelease, t);
    return;
  }
  at_ = plan_.w[0];
  leg_ = 0;
  grip_from_n_ = 0.5 * (clamp_force_n_[0] + clamp_force_n_[1]);
  lift_grip_n_ = config_.grip_of_flex * grip_from_n_;
  grip_to_n_ = lift_grip_n_;
  after_regrip_ = Phase::kLiftOff;
  Begin(Phase::kRegrip, t);
}

ManipScan::PairMotion ManipScan::StepHeldBox(const ControlInput& in, double elapsed) {
  PairMotion motion;
  // After the latch the faced limb comes down with the pair already home (kClear).
  const bool home = phase_ == Phase::kUntuck && !set_down_;
  if (home) motion = {true, 1.0};
  bool held = true;   // false: the box left the pads this cycle
  switch (phase_) {
    case Phase::kRegrip: StepRegrip(in, elapsed); break;
    case Phase::kLiftOff: StepLiftOff(in, elapsed); break;
    case Phase::kWeigh: StepWeigh(in, elapsed); break;
    case Phase::kCarry: StepCarry(in, elapsed); break;
    case Phase::kTuck: StepTuck(in, elapsed); break;
    case Phase::kUntuck: held = StepUntuck(in, elapsed); break;
    case Phase::kLatch: StepLatch(in, elapsed); break;
    case Phase::kOpen: StepOpen(in, elapsed); break;
    case Phase::kSetDown: held = StepSetDown(in, elapsed); break;
    case Phase::kDropGrip: case Phase::kUnlatch: StepDropGrip(in, elapsed); break;   // manip_drop.cc
    default: break;   // Update calls this for the phases above only
  }
  if (!held) return motion;
  WatchSlip(in);
  if (home || phase_ == Phase::kDone || phase_ == Phase::kFailed) return motion;
  PadJointsOnThePath();
  return motion;
}

// The pads' torque limits ramp to the next grip (the lift-off's, then the weighed box's).
void ManipScan::StepRegrip(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  grip_n_ = grip_from_n_ + CosineRamp(elapsed / config_.regrip_s) * (grip_to_n_ - grip_from_n_);
  // The pads close as the faces yield to the new force: the reference follows them.
  for (int side = 0; side < 2; ++side) face_ref_y_m_[side] = PadFaceInK(side, in).y() -
                                                      (task::FaceY(scene_, plan_, side, at_.shift, at_.z_m) - scene_.face_y_m[side]);
  scene_.face_y_m = face_ref_y_m_;
  if (elapsed >= config_.regrip_s + 0.2) {
    bool planned = true;
    if (after_regrip_ == Phase::kCarry) {
      scene_ = Scene();
      const task::LiftPlan plan = task::PlanLift(params_, scene_, config_.lift_path);
      planned = plan.ok;
      if (plan.ok) {
        plan_ = plan;
      } else {
        BeginSetDown(in, plan.reason);
      }
    }
    if (planned) {
      from_ = at_;
      leg_ = after_regrip_ == Phase::kLiftOff ? 1 : 2;
      leg_time_s_ = after_regrip_ == Phase::kLiftOff ? config_.lift_off_time_s : LegTime(plan_.w[leg_]);
      if (after_regrip_ == Phase::kLiftOff) t_lift_off_s_ = t;
      slip_.Arm(t);
      Begin(after_regrip_, t);
    }
  }
}

bool ManipScan::FollowPath(double elapsed) {
  const task::LiftWaypoint& to = plan_.w[leg_];
  const double r = CosineRamp(elapsed / leg_time_s_);
  at_.x_m = from_.x_m + r * (to.x_m - from_.x_m);
  at_.z_m = from_.z_m + r * (to.z_m - from_.z_m);
  at_.shift = from_.shift + r * (to.shift - from_.shift);
  return elapsed >= leg_time_s_ + 0.1;
}

bool ManipScan::FoldFacedLimb(double elapsed) {
  faced_s_ = CosineRamp(elapsed / config_.tuck_time_s);
  return elapsed >= config_.tuck_time_s + 0.3;
}

// Straight up; then the weighing's pause.
void ManipScan::StepLiftOff(const ControlInput& in, double elapsed) {
  if (!FollowPath(elapsed)) return;
  n_weigh_ = 0;
  sum_q_ = sum_tau_ = {Vec3::Zero(), Vec3::Zero()};
  sum_g_B_.setZero();
  Begin(Phase::kWeigh, in.t_s);
}

// The pause whose joint torques give the mass (D 5.2.4); then the grip for it.
void ManipScan::StepWeigh(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  if (elapsed >= config_.weigh_settle_s) {
    for (int side = 0; side < 2; ++side) {
      sum_q_[side] += in.sensors->q_rad.segment<3>(3 * limbs_[side]);
      sum_tau_[side] += in.sensors->tau_nm.segment<3>(3 * limbs_[side]);
    }
    sum_g_B_ += GravityInBody(in.state->q_WB.toRotationMatrix());
    ++n_weigh_;
  }
  if (elapsed >= config_.weigh_settle_s + config_.weigh_s) {
    EstimateMass();
    if (!(mass_kg_ > 0.0)) {
      BeginSetDown(in, "the mass could not be estimated in the pause after lift-off: set down");
    } else {
      // D 5.2.2: the grip for the weight, weight / (2 mu) with a margin.
      const double need = config_.grip_margin * mass_kg_ * 9.81 / (2.0 * config_.assumed_friction);
      grip_from_n_ = grip_n_;
      grip_to_n_ = std::clamp(need, 0.5 * lift_grip_n_, lift_grip_n_);
      weight_ff_kg_ = mass_kg_;
      slip_.Disarm();
      after_regrip_ = Phase::kCarry;
      Begin(Phase::kRegrip, t);
    }
  }
}

// Along the plan, leg by leg; the fold of the faced limb after the box is away from the support.
void ManipScan::StepCarry(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  if (!FollowPath(elapsed)) return;
  if (leg_ == 2 && !tucked_ && !FoldKeepsTheBodyDown(in)) {
    BeginSetDown(in, "the weighed box held out in front would tip the body over its front casters once the faced limb "
                     "folded (task/tip_margin.h): set down and released");
  } else if (leg_ == 2 && !tucked_) {
    // The box lifted away: the faced limb folds out of its way (task/lift_path.h).
    BeginFacedMove(in, config_.lift_path.tuck_q_rad);
    tucked_ = true;
    // The slip watch covers the lift-off and the first leg (D 5.2.2's slips came at the
    // lift-off); further on the yaw commands stand at their limit, where the pads' error
    // is the command's clamp, not a closure.
    slip_.Disarm();
    Begin(Phase::kTuck, t);
  } else if (leg_ + 1 < task::LiftPlan::kWaypoints) {
    from_ = at_;
    ++leg_;
    leg_time_s_ = LegTime(plan_.w[leg_]);
    Begin(Phase::kCarry, t);
  } else {
    Begin(Phase::kLatch, t);
  }
}

void ManipScan::StepTuck(const ControlInput& in, double elapsed) {
  if (!FoldFacedLimb(elapsed)) return;
  from_ = at_;
  leg_ = 3;
  leg_time_s_ = LegTime(plan_.w[leg_]);
  Begin(Phase::kCarry, in.t_s);
}

// The magnet on (D 6.1): the box's payload once latched, the pads open latch_wait_s later.
void ManipScan::StepLatch(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  if (in.sensors->magnet_latched && !latched_) {
    latched_ = true;
    t0_s_ = t;   // wait latch_wait_s from the latch
    // The payload (task/payload.h): the box's centre from the pads holding it, its
    // scanned size along K, the mass from the pause.
    const Vec3 a = PadFaceInK(0, in), b = PadFaceInK(1, in);
    const Vec3 c_K(0.5 * (a.x() + b.x()) + scene_.centre_dx_m, 0.5 * (a.y() + b.y()), 0.5 * (a.z() + b.z()));
    payload_.mass_kg = mass_kg_;
    payload_.size_m = size_K_m_;
    payload_.R_BK = R_KB_.transpose();
    payload_.p_BK_m = R_KB_.transpose() * c_K + p_BK_m_;
  }
  if (latched_ && t - t0_s_ >= config_.latch_wait_s) {
    weight_ff_kg_ = 0.0;
    slip_.Disarm();
    Begin(Phase::kOpen, t);
  } else if (!latched_ && elapsed >= 2.0) {
    failure_ = "the box on the back did not latch";
    slip_.Disarm();
    Begin(Phase::kOpen, t);
  }
}

// The slip watch (D 5.2.2): each pad's yaw error carried to the pad.
void ManipScan::WatchSlip(const ControlInput& in) {
  const double t = in.t_s;
  if (slip_.state() != task::SlipState::kDisarmed && slip_.state() != task::SlipState::kSlipped) {
    std::array<double, 2> e{};
    for (int side = 0; side < 2; ++side)
      e[side] = grip_geometry_[side].lever_m * (yaw_cmd_rad_[side] - in.sensors->q_rad[3 * limbs_[side]]) *
                grip_geometry_[side].press_sign;
    // The pair's closure, on both: a slip closes both pads; the clamped box shifting
    // sideways (the two levers' forces differ) closes one as much as it opens the other
    // (the reading auto-clamp takes of D 5.2.1, task/auto_clamp.h).
    const double mean = 0.5 * (e[0] + e[1]);
    e = {mean, mean};
    if (slip_.Update(t, e) == task::SlipState::kSlipped && !set_down_) {
      t_slip_s_ = slip_.slip_time_s();
      BeginSetDown(in, "grip slip detected (the pads closed toward the commanded centimetre inside the faces): set down and released");
    }
  }
}

// The pads' joints for the box's pose now; each pad's torque limit from its own lever for the
// grip force, D (5.1) inverted (D 5.2.2).
void ManipScan::PadJointsOnThePath() {
  lift_q_ = true;
  for (int side = 0; side < 2; ++side) {
    const double out_sign = side == 0 ? 1.0 : -1.0;
    const double y_face = task::FaceY(scene_, plan_, side, at_.shift, at_.z_m) + out_sign * open_m_;
    task::ClampGeometry g;
    Vec3 q;
    double tool;
    if (!task::LiftPadJoints(params_, scene_, side, at_.x_m, at_.z_m, y_face, config_.lift_path.knee_sign, &q, &tool, &g)) {
      // Checked by the plan every 5 mm; between samples or with the faces squeezed further.
      q = q_lift_[side];
      tool = tool_lift_[side];
      g = grip_geometry_[side];
    } else {
      // The centimetre inside the face (D 5.2.2) as a hip-yaw offset, inside the yaw range.
      const double inside = phase_ == Phase::kOpen ? 0.0 : config_.inside_m;
      const JointRange& yr = params_.joint_limits.hip_yaw;
      q[0] = std::clamp(q[0] + g.press_sign * inside / g.lever_m, yr.lo_rad + 0.002, yr.hi_rad - 0.002);
    }
    q_lift_[side] = q;
    tool_lift_[side] = tool;
    grip_geometry_[side] = g;
    press_sign_[side] = g.press_sign;
    const task::ClampResult tau = task::YawTorqueForClampForce(g, grip_n_, task::ClampForceModel::kLeverProjection);
    if (phase_ != Phase::kOpen) cap_nm_[side] = tau.status == task::ClampStatus::kOk ? std::min(tau.value, config_.clamp.cap_max_nm) : cap_nm_[side];
  }
}

task::LiftScene ManipScan::Scene() const {
  task::LiftScene scene;
  scene.R_KB = R_KB_;
  scene.p_BK_m = p_BK_m_;
  scene.limbs = limbs_;
  scene.face_y_m = face_ref_y_m_;
  scene.size_K_m = size_K_m_;
  scene.clamp_x_m = clamp_x_m_;
  scene.clamp_z_m = 0.5 * size_K_m_.z();
  scene.centre_dx_m = centre_K_m_.x() - clamp_x_m_;
  if (const Magnet* magnet = params_.magnet()) {
    scene.magnet_K_m = R_KB_ * (magnet->pos_B_m - p_BK_m_);
    scene.magnet_radius_m = magnet->radius_m;
  }
  return scene;
}

double ManipScan::LegTime(const task::LiftWaypoint& to) const {
  return std::max(0.5, std::hypot(to.x_m - at_.x_m, to.z_m - at_.z_m) / config_.path_speed_mps);
}

void ManipScan::BeginFacedMove(const ControlInput& in, const Vec3& to_q_rad) {
  const int faced = params_.tools()->faced_limb;
  faced_from_q_ = in.sensors->q_rad.segment<3>(3 * faced);
  if (!faced_busy_) faced_park_q_ = faced_from_q_;
  faced_to_q_ = to_q_rad;
  faced_s_ = 0.0;
  faced_busy_ = true;
}

void ManipScan::EstimateMass() {
  const ManipulationTools& tools = *params_.tools();
  std::array<task::GripperLimbSample, 2> limbs{};
  for (int side = 0; side < 2; ++side) {
    const int limb = limbs_[side];
    task::GripperLimbSample& g = limbs[side];
    g.limb = limb;
    g.q_rad = sum_q_[side] / std::max(1, n_weigh_);
    g.tau_nm = sum_tau_[side] / std::max(1, n_weigh_);
    // The face centre's Jacobian: the foot's, plus the pad's offset turning with the hip yaw.
    const double psi = params_.limbs[limb].limb_angle_rad + g.q_rad[0];
    const Vec3 e(std::cos(psi), std::sin(psi), 0.0);
    g.J_BP = params_.kinematics().Jacobian(limb, g.q_rad);
    g.J_BP.col(0) += -tools.pad_side[limb] * tools.pad_face_m * e;
    Vec3 n_B = R_KB_.transpose() * Vec3(0.0, side == 0 ? -1.0 : 1.0, 0.0);
    n_B.z() = 0.0;
    g.n_B = n_B.normalized();
  }
  const Vec3 g_B = sum_g_B_ / std::max(1, n_weigh_);
  mass_pitch_ = task::HipPitchMassEstimate(dynamics_, limbs, g_B, grip_n_);
  mass_ls_ = task::LeastSquaresMassEstimate(dynamics_, limbs, g_B, false);
  mass_kg_ = mass_ls_.status == task::MassEstimateStatus::kOk     ? mass_ls_.mass_kg
             : mass_pitch_.status == task::MassEstimateStatus::kOk ? mass_pitch_.mass_kg
                                                                   : -1.0;
}

bool ManipScan::FoldKeepsTheBodyDown(const ControlInput& in) {
  // The joints as they stand, the faced limb as the tuck will fold it; the box at the pads'
  // centre (as at the latch) with the weighed mass.
  std::array<Vec3, kNumLimbs> q;
  for (int i = 0; i < kNumLimbs; ++i) q[i] = in.sensors->q_rad.segment<3>(3 * i);
  q[params_.tools()->faced_limb] = config_.lift_path.tuck_q_rad;
  const Vec3 a = PadFaceInK(0, in), b = PadFaceInK(1, in);
  const Vec3 c_K(0.5 * (a.x() + b.x()) + scene_.centre_dx_m, 0.5 * (a.y() + b.y()), 0.5 * (a.z() + b.z()));
  tip_margin_m_ = task::CasterTipMarginM(params_, q, R_KB_.transpose() * c_K + p_BK_m_, mass_kg_);
  return tip_margin_m_ >= config_.tip_margin_min_m;
}

}  // namespace alphred
