// The scan's frame, kinematics, start and cycle: Update dispatches to one function a phase
// (manip_scan_sweep.cc the IR scan, manip_scan_clamp.cc the auto-clamp, manip_scan_lift.cc
// the lift, manip_scan_set_down.cc letting go and the abort) and writes the command.
#include "behavior/manip_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/so3.h"

namespace alphred {

const char* ToString(ManipScan::Phase phase) {
  switch (phase) {
    case ManipScan::Phase::kIdle: return "idle";
    case ManipScan::Phase::kReach: return "reach";
    case ManipScan::Phase::kWidth: return "width";
    case ManipScan::Phase::kRise: return "rise";
    case ManipScan::Phase::kDescend: return "descend";
    case ManipScan::Phase::kLength: return "length";
    case ManipScan::Phase::kClampApproach: return "clamp_approach";
    case ManipScan::Phase::kClose: return "close";
    case ManipScan::Phase::kHold: return "hold";
    case ManipScan::Phase::kRelease: return "release";
    case ManipScan::Phase::kRegrip: return "regrip";
    case ManipScan::Phase::kLiftOff: return "lift_off";
    case ManipScan::Phase::kWeigh: return "weigh";
    case ManipScan::Phase::kCarry: return "carry";
    case ManipScan::Phase::kTuck: return "tuck";
    case ManipScan::Phase::kUntuck: return "untuck";
    case ManipScan::Phase::kLatch: return "latch";
    case ManipScan::Phase::kOpen: return "open";
    case ManipScan::Phase::kClear: return "clear";
    case ManipScan::Phase::kSetDown: return "set_down";
    case ManipScan::Phase::kDropTuck: return "drop_tuck";
    case ManipScan::Phase::kDropApproach: return "drop_approach";
    case ManipScan::Phase::kDropGrip: return "drop_grip";
    case ManipScan::Phase::kUnlatch: return "unlatch";
    case ManipScan::Phase::kRetreat: return "retreat";
    case ManipScan::Phase::kReturn: return "return";
    case ManipScan::Phase::kDone: return "done";
    case ManipScan::Phase::kFailed: return "failed";
  }
  return "?";
}

ManipScan::ManipScan(const RobotModel& params, const ManipScanConfig& config)
    : params_(params), config_(config), dynamics_(params), clamp_(config.clamp) {
  const ManipulationTools* tools = params.tools();
  const IrSensors* ir = params.ir_sensors();
  if (tools == nullptr || ir == nullptr || tools->faced_limb < 0)
    throw std::invalid_argument(params.name + ": the scan needs the manipulation tools and their IR sensors");
  for (const int limb : params.roles.manipulation)
    if (limb < 0 || !tools->On(limb) || !ir->On(limb))
      throw std::invalid_argument(params.name + ": a manipulation limb has no tool or no IR sensor");
  // Left (+Y of K) is the manipulation limb whose hip lies on the faced heading's left.
  const double a = params.limbs[tools->faced_limb].limb_angle_rad;
  const Vec3 y_K(-std::sin(a), std::cos(a), 0.0);
  const int m0 = params.roles.manipulation[0], m1 = params.roles.manipulation[1];
  const bool m0_left = params.limbs[m0].hip_pos_B_m.dot(y_K) >= params.limbs[m1].hip_pos_B_m.dot(y_K);
  limbs_ = m0_left ? std::array<int, 2>{m0, m1} : std::array<int, 2>{m1, m0};
  scan_params_.min_range_m = ir->min_range_m;
  scan_params_.max_range_m = ir->max_range_m;
}

void ManipScan::Begin(Phase p, double t_s) {
  phase_ = p;
  t0_s_ = t_s;
}

void ManipScan::BeginJointHome(const ControlInput& in) {
  for (int side = 0; side < 2; ++side) {
    q_from_[side] = in.sensors->q_rad.segment<3>(3 * limbs_[side]);
    tool_from_[side] = in.sensors->tool_rad[limbs_[side]];
    q_to_[side] = q_home_[side];
    tool_to_[side] = 0.0;
  }
}

void ManipScan::Frame(const ControlInput& in, Mat3* R_KB, Vec3* p_BK_m) const {
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  const double yaw = YawOf(R_WB);
  const Mat3 R_LB = Eigen::AngleAxisd(-yaw, Vec3::UnitZ()).toRotationMatrix() * R_WB;   // level, B's heading
  const double a = params_.limbs[params_.tools()->faced_limb].limb_angle_rad;
  Vec3 x_L = R_LB * Vec3(std::cos(a), std::sin(a), 0.0);
  x_L.z() = 0.0;
  x_L.normalize();
  const Vec3 y_L = Vec3::UnitZ().cross(x_L);
  Mat3 R_KL;
  R_KL.row(0) = x_L.transpose();
  R_KL.row(1) = y_L.transpose();
  R_KL.row(2) = Vec3::UnitZ().transpose();
  *R_KB = R_KL * R_LB;
  // The support: the ground under the feet that stay down (every limb but the pair).
  double z_L = 0.0;
  int n = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (i == limbs_[0] || i == limbs_[1]) continue;
    z_L += (R_LB * params_.kinematics().FootPosition(i, in.sensors->q_rad.segment<3>(3 * i))).z();
    ++n;
  }
  z_L = z_L / std::max(1, n) - params_.foot_radius_m;
  *p_BK_m = R_LB.transpose() * Vec3(0.0, 0.0, z_L);
}

void ManipScan::RayInBody(int limb, const Vec3& q_rad, double tool_rad, Vec3* p_BS_m, Vec3* d_B) const {
  const ManipulationTools& tools = *params_.tools();
  const IrSensors& ir = *params_.ir_sensors();
  const double psi = params_.limbs[limb].limb_angle_rad + q_rad[0];
  const Vec3 e(std::cos(psi), std::sin(psi), 0.0), e_perp(-std::sin(psi), std::cos(psi), 0.0);
  // T at servo angle s: x = cos(s + th) e - sin(s + th) z, z_T = sin(s + th) e + cos(s + th) z,
  // th = q2 + q3 the tibia's pitch (x along the tibia at s = 0), y = e_perp.
  const double th = q_rad[1] + q_rad[2] + tool_rad;
  const Vec3 x_T = std::cos(th) * e - std::sin(th) * Vec3::UnitZ();
  const Vec3 z_T = std::sin(th) * e + std::cos(th) * Vec3::UnitZ();
  const Vec3 o_T = ir.OriginT(tools.pad_side[limb], tools.pad_face_m);
  *p_BS_m = params_.kinematics().FootPosition(limb, q_rad) + o_T.x() * x_T + o_T.y() * e_perp + o_T.z() * z_T;
  *d_B = tools.pad_side[limb] * e_perp;
}

bool ManipScan::PadJoints(int side, const Vec3& c_K_m, Vec3* q, double* tool) const {
  const Vec3 c_B = R_KB_.transpose() * c_K_m + p_BK_m_;
  Vec3 n_B = R_KB_.transpose() * Vec3(0.0, side == 0 ? -1.0 : 1.0, 0.0);   // into the box
  n_B.z() = 0.0;
  n_B.normalize();
  const task::PadSolution p = task::SolvePadContact(params_, limbs_[side], c_B, n_B, pose_);
  if (p.status != task::PadReach::kOk) return false;
  *q = p.q_rad;
  *tool = p.tool_rad;
  return true;
}

Vec3 ManipScan::PadFaceInK(int side, const ControlInput& in) const {
  const ManipulationTools& tools = *params_.tools();
  const int limb = limbs_[side];
  const Vec3 q = in.sensors->q_rad.segment<3>(3 * limb);
  const double psi = params_.limbs[limb].limb_angle_rad + q[0];
  const Vec3 e_perp(-std::sin(psi), std::cos(psi), 0.0);
  const double up = pose_.hinge_up ? -1.0 : 1.0;
  const Vec3 p_B = params_.kinematics().FootPosition(limb, q) + tools.pad_side[limb] * tools.pad_face_m * e_perp +
                   up * tools.pad_up_m * Vec3::UnitZ();
  return R_KB_ * (p_B - p_BK_m_);
}

void ManipScan::Start(const ControlInput& in, const Vec3& centre_K_m, const Vec3& size_K_m) {
  Frame(in, &R_KB_, &p_BK_m_);
  R_MB_ = R_KB_;
  p_BM_m_ = p_BK_m_;
  centre_K_m_ = centre_K_m;
  size_K_m_ = size_K_m;
  failure_ = "";
  for (auto* sweeps : {&width_sweep_, &rise_sweep_, &length_sweep_})
    for (Sweep& w : *sweeps) w.n = 0;
  count_ = {0, 0};
  result_ = task::BoxScan{};
  width_ = task::WidthScan{};
  top_ = near_ = far_ = task::EdgeScan{};
  last_tick_ = -1;
  clamp_force_n_ = {0.0, 0.0};
  clamp_geometry_ = {};
  clamp_ = task::AutoClamp(config_.clamp);
  t_prev_s_ = in.t_s;
  pose_ = task::PadPose{};
  leg_ = 0;
  plan_ = task::LiftPlan{};
  lift_q_ = latched_ = set_down_ = tucked_ = faced_busy_ = dropping_ = false;
  faced_s_ = 0.0;
  grip_n_ = weight_ff_kg_ = mass_kg_ = open_m_ = lift_grip_n_ = 0.0;
  tip_margin_m_ = std::numeric_limits<double>::quiet_NaN();
  cap_nm_ = {0.0, 0.0};
  mass_pitch_ = mass_ls_ = task::MassEstimate{};
  payload_ = task::PackageOnBody{};
  slip_.Disarm();
  t_lift_off_s_ = t_slip_s_ = -1.0;
  const double ray_dx = params_.ir_sensors()->offset_z_m;   // ray origin ahead of the pad's centre (T's z = e)
  const double mid_z = MidZ();                                 // pad centre: the ray at half height
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    c_K_m_[side] = Vec3(centre_K_m.x() - ray_dx, centre_K_m.y() + sign * (0.5 * size_K_m.y() + config_.standoff_m), mid_z);
    c_start_K_m_[side] = c_K_m_[side];
    q_home_[side] = q_from_[side] = in.sensors->q_rad.segment<3>(3 * limbs_[side]);
    tool_from_[side] = in.sensors->tool_rad[limbs_[side]];
    if (!PadJoints(side, c_K_m_[side], &q_to_[side], &tool_to_[side])) {
      failure_ = "the scan's start (the pads 5 cm off the a-priori faces) is out of the manipulation legs' reach";
      Begin(Phase::kFailed, in.t_s);
      return;
    }
  }
  // The length sweep ends past the far face, or where either pad stops reaching.
  const double x0 = LengthStartX();
  const double x1 = centre_K_m.x() + 0.5 * size_K_m.x() + config_.length_after_m - ray_dx;
  length_end_x_m_ = x0;
  for (double x = x0; x <= x1 + 1e-9; x += 0.005) {
    bool ok = true;
    for (int side = 0; side < 2 && ok; ++side) {
      Vec3 q;
      double s;
      ok = PadJoints(side, Vec3(x, c_K_m_[side].y(), mid_z), &q, &s);
    }
    if (!ok) break;
    length_end_x_m_ = x;
  }
  Begin(Phase::kReach, in.t_s);
}

ManipScan::Phase ManipScan::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active()) return phase_;
  const double elapsed = in.t_s - t0_s_;
  PairMotion motion;
  switch (phase_) {
    case Phase::kReach: motion = StepReach(in, elapsed); break;
    case Phase::kWidth: motion = StepWidth(in, elapsed); break;
    case Phase::kRise: motion = StepRise(in, elapsed); break;
    case Phase::kDescend: motion = StepDescend(in, elapsed); break;
    case Phase::kLength: motion = StepLength(in, elapsed); break;
    case Phase::kClampApproach: motion = StepClampApproach(in, elapsed); break;
    case Phase::kClose: motion = StepClose(in, elapsed); break;
    case Phase::kHold: motion = StepHold(in, elapsed); break;
    case Phase::kRegrip: case Phase::kLiftOff: case Phase::kWeigh: case Phase::kCarry: case Phase::kTuck:
    case Phase::kUntuck: case Phase::kLatch: case Phase::kOpen: case Phase::kSetDown:
    case Phase::kDropGrip: case Phase::kUnlatch:
      motion = StepHeldBox(in, elapsed);
      break;
    case Phase::kDropTuck: case Phase::kDropApproach: motion = StepDropJoint(in, elapsed); break;
    case Phase::kClear: motion = StepClear(in, elapsed); break;
    case Phase::kRelease: motion = StepRelease(in, elapsed); break;
    case Phase::kRetreat: motion = StepRetreat(in, elapsed); break;
    case Phase::kReturn: motion = StepReturn(in, elapsed); break;
    case Phase::kIdle: case Phase::kDone: case Phase::kFailed:
      return phase_;
  }
  if (failure_[0] != '\0' && phase_ != Phase::kRetreat && phase_ != Phase::kReturn && phase_ != Phase::kFailed &&
      phase_ != Phase::kRelease && phase_ != Phase::kSetDown && phase_ != Phase::kOpen && phase_ != Phase::kClear &&
      phase_ != Phase::kTuck && phase_ != Phase::kUntuck)
    BeginReturn(in);
  const bool lifting = lift_q_ && (phase_ == Phase::kRegrip || phase_ == Phase::kLiftOff || phase_ == Phase::kWeigh ||
                                   phase_ == Phase::kCarry || phase_ == Phase::kLatch || phase_ == Phase::kOpen ||
                                   phase_ == Phase::kSetDown || phase_ == Phase::kTuck || phase_ == Phase::kUntuck ||
                                   phase_ == Phase::kDropGrip || phase_ == Phase::kUnlatch);
  lift_q_ = false;
  t_prev_s_ = in.t_s;
  const Vec3 g_B = GravityInBody(in.state->q_WB.toRotationMatrix());
  WritePairCommand(in, motion, lifting, g_B, out);
  if (faced_busy_) WriteFacedLimbCommand(in, g_B, out);
  return phase_;
}

void ManipScan::WritePairCommand(const ControlInput& in, const PairMotion& motion, bool lifting, const Vec3& g_B,
                                 hal::JointCommand& out) {
  // The clamping module's torque cap (D 5.2.1); the BEAR's own limit otherwise.
  const bool capped = phase_ == Phase::kClose || phase_ == Phase::kHold || phase_ == Phase::kRelease || lifting;
  for (int side = 0; side < 2; ++side) {
    const int limb = limbs_[side];
    Vec3 q_des;
    double tool_des;
    if (motion.joint_space) {
      q_des = q_from_[side] + motion.s * (q_to_[side] - q_from_[side]);
      tool_des = tool_from_[side] + motion.s * (tool_to_[side] - tool_from_[side]);
    } else if (lifting) {
      q_des = q_lift_[side];
      tool_des = tool_lift_[side];
    } else if (!PadJoints(side, c_K_m_[side], &q_des, &tool_des)) {
      // Checked at Start for every target of the sweeps; a pose change since then can end here.
      failure_ = "a scan target left the manipulation legs' reach";
      q_des = in.sensors->q_rad.segment<3>(3 * limb);
      tool_des = in.sensors->tool_rad[limb];
    }
    const Vec3 q = in.sensors->q_rad.segment<3>(3 * limb);
    out.q_des_rad.segment<3>(3 * limb) = q_des;
    out.qd_des_radps.segment<3>(3 * limb).setZero();
    out.tau_ff_nm.segment<3>(3 * limb) = dynamics_.Gravity(limb, q, g_B, in.sensors->wing_rad[limb]);
    out.kp_nm_per_rad.segment<3>(3 * limb).setConstant(config_.kp_nm_per_rad);
    out.kd_nms_per_rad.segment<3>(3 * limb).setConstant(config_.kd_nms_per_rad);
    out.tool_des_rad[limb] = tool_des;
    // Per pad: the module caps the whole yaw torque, feed-forward included, so the face gets the
    // cap less s tau_ff (the body's tilt on the casters loads the two yaws alike while they press
    // in opposite senses: 4.41 against 4.64 N on the empty box at 3 N m). The limit cap + s tau_ff
    // gives each face the cap (docs/manipulation.md "The empty box"); the yaw motor is the joint.
    const double press_sign = lifting ? press_sign_[side] : clamp_geometry_[side].press_sign;
    const double face_cap_nm = lifting ? cap_nm_[side] : clamp_.cap_nm();
    out.motor_torque_limit_nm[3 * limb] = lifting || capped
                                              ? std::max(0.0, face_cap_nm + press_sign * out.tau_ff_nm[3 * limb])
                                              : hal::kNoTorqueSettingNm;
    if (capped) {
      out.kp_nm_per_rad[3 * limb] = config_.clamp_kp_nm_per_rad;
      out.kd_nms_per_rad[3 * limb] = config_.clamp_kd_nms_per_rad;
    }
    if (lifting) {
      // The hip yaw stiffer still: a pad whose command stands at the yaw's limit (box 4 needs
      // 90-92 deg of the 92) presses by its position error alone, kp (q_limit - q).
      out.kp_nm_per_rad[3 * limb] = config_.lift_yaw_kp_nm_per_rad;
      // Hip pitch and knee carry the box: stiffer, its weight's share fed forward once weighed
      // (the statics of task/mass_estimator.h: tau = J^T f, f = -m g_B / 2 at each pad).
      out.kp_nm_per_rad[3 * limb + 1] = out.kp_nm_per_rad[3 * limb + 2] = config_.carry_kp_nm_per_rad;
      if (weight_ff_kg_ > 0.0) {
        const ManipulationTools& tools = *params_.tools();
        const double psi = params_.limbs[limb].limb_angle_rad + q[0];
        Mat3 J = params_.kinematics().Jacobian(limb, q);
        J.col(0) += -tools.pad_side[limb] * tools.pad_face_m * Vec3(std::cos(psi), std::sin(psi), 0.0);
        out.tau_ff_nm.segment<3>(3 * limb) += J.transpose() * (-0.5 * weight_ff_kg_ * g_B);
      }
    }
    yaw_cmd_rad_[side] = q_des[0];
  }
  out.magnet_on = latched_ || phase_ == Phase::kLatch;
}

// The faced limb folded out of the box's way and back (task/lift_path.h), in joint space.
void ManipScan::WriteFacedLimbCommand(const ControlInput& in, const Vec3& g_B, hal::JointCommand& out) const {
  const int limb = params_.tools()->faced_limb;
  const Vec3 q = in.sensors->q_rad.segment<3>(3 * limb);
  out.q_des_rad.segment<3>(3 * limb) = faced_from_q_ + faced_s_ * (faced_to_q_ - faced_from_q_);
  out.qd_des_radps.segment<3>(3 * limb).setZero();
  out.tau_ff_nm.segment<3>(3 * limb) = dynamics_.Gravity(limb, q, g_B, in.sensors->wing_rad[limb]);
  out.kp_nm_per_rad.segment<3>(3 * limb).setConstant(config_.kp_nm_per_rad);
  out.kd_nms_per_rad.segment<3>(3 * limb).setConstant(config_.kd_nms_per_rad);
  for (int j = 0; j < 3; ++j) out.motor_torque_limit_nm[3 * limb + j] = hal::kNoTorqueSettingNm;
}

}  // namespace alphred
