#include "behavior/manip_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>

#include "core/so3.h"
#include "model/leg_dynamics.h"
#include "task/grasp_feasibility.h"
#include "task/table_5_1.h"

namespace alphred {
namespace {

double CosineRamp(double s) { return s <= 0.0 ? 0.0 : (s >= 1.0 ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * s))); }

// D Table 5.1's boxes as sizes, for a dimension the legs cannot reach (D 5.2.3).
std::array<Vec3, task::kTable51.size()> KnownSizes() {
  std::array<Vec3, task::kTable51.size()> out{};
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Vec3(task::kTable51[i].length_m, task::kTable51[i].width_m, task::kTable51[i].height_m);
  return out;
}
const std::array<Vec3, task::kTable51.size()> kKnownSizes = KnownSizes();

}  // namespace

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
  lift_q_ = latched_ = set_down_ = tucked_ = faced_busy_ = false;
  faced_s_ = 0.0;
  grip_n_ = weight_ff_kg_ = mass_kg_ = open_m_ = lift_grip_n_ = 0.0;
  tip_margin_m_ = std::numeric_limits<double>::quiet_NaN();
  cap_nm_ = {0.0, 0.0};
  mass_pitch_ = mass_ls_ = task::MassEstimate{};
  payload_ = task::PackageOnBody{};
  slip_.Disarm();
  t_lift_off_s_ = t_slip_s_ = -1.0;
  const ManipulationTools& tools = *params_.tools();
  const double ray_dx = params_.ir_sensors()->offset_z_m;   // ray origin ahead of the pad's centre (T's z = e)
  const double mid_z = 0.5 * size_K_m.z() + tools.pad_up_m;  // pad centre: the ray at half height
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
  const double x0 = centre_K_m.x() - 0.5 * size_K_m.x() - config_.length_before_m - ray_dx;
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

void ManipScan::Record(const ControlInput& in, std::array<Sweep, 2>& sweeps) {
  const double period = params_.ir_sensors()->period_s;
  const long tick = static_cast<long>(std::floor(in.t_s / period + 1e-9));
  if (tick == last_tick_) return;   // the sensor holds its reading until its next period
  last_tick_ = tick;
  for (int side = 0; side < 2; ++side) {
    Sweep& w = sweeps[side];
    if (w.n >= kMaxSamples) continue;
    const int limb = limbs_[side];
    Vec3 p_B, d_B;
    RayInBody(limb, in.sensors->q_rad.segment<3>(3 * limb), in.sensors->tool_rad[limb], &p_B, &d_B);
    task::RangeSample& s = w.s[w.n++];
    s.p_KS_m = R_MB_ * (p_B - p_BM_m_);
    s.d_K = R_MB_ * d_B;
    s.range_m = in.sensors->ir_range_m[limb];
    s.valid = std::isfinite(s.range_m) && s.range_m >= 0.0;
    ++count_[side];
  }
}

void ManipScan::Finish() {
  const auto span = [](const Sweep& w) { return std::span<const task::RangeSample>(w.s.data(), w.n); };
  width_ = task::EstimateWidth(span(width_sweep_[0]), span(width_sweep_[1]), scan_params_);
  if (width_.status == task::ScanStatus::kOk) {
    // The top: both sides' edges, averaged where both found it.
    const task::EdgeScan l = task::FindFaceEdge(span(rise_sweep_[0]), width_.left_face_y_m, 2, true, scan_params_);
    const task::EdgeScan r = task::FindFaceEdge(span(rise_sweep_[1]), width_.right_face_y_m, 2, true, scan_params_);
    top_ = l.status == task::ScanStatus::kOk ? l : r;
    if (l.status == task::ScanStatus::kOk && r.status == task::ScanStatus::kOk) top_.edge_m = 0.5 * (l.edge_m + r.edge_m);
    // Near and far ends along X, from the left sensor (the right one where the left saw none).
    for (int side = 0; side < 2; ++side) {
      const Sweep& w = length_sweep_[side];
      const double face_y = side == 0 ? width_.left_face_y_m : width_.right_face_y_m;
      const task::EdgeScan n = task::FindFaceEdge(span(w), face_y, 0, false, scan_params_);
      if (n.status != task::ScanStatus::kOk) continue;
      near_ = n;
      far_ = task::FindFaceEdge(span(w).subspan(n.last_hit), face_y, 0, true, scan_params_);
      break;
    }
  }
  result_ = task::CombineScan(width_, top_, near_, far_);
  if (!result_.measured[0] && task::DeduceFromKnownSizes(kKnownSizes, config_.known_size_tol_m, &result_) &&
      near_.status == task::ScanStatus::kOk)
    result_.centre_K_m.x() = near_.edge_m + 0.5 * result_.size_m.x();   // from the near end
  if (!result_.measured[1]) failure_ = "the scan did not see both clamped faces";
}

// Back out to the scan's start in K (the way in was clear), then joint space home.
// The two manipulation feet's mean X in M from the measured joints (the box slides, they go
// with it; the faces' flex moves them across, along Y).
double ManipScan::FeetMeanX(const ControlInput& in) const {
  double x = 0.0;
  for (int side = 0; side < 2; ++side) {
    const int limb = limbs_[side];
    const Vec3 p_B = params_.kinematics().FootPosition(limb, in.sensors->q_rad.segment<3>(3 * limb));
    x += 0.5 * (R_MB_ * (p_B - p_BM_m_)).x();
  }
  return x;
}

void ManipScan::BeginReturn(const ControlInput& in) {
  c_from_K_m_ = c_K_m_;
  Begin(Phase::kRetreat, in.t_s);
}

// The targets from here on in M, where the scan measured the box: continuous, the current
// targets carried over from K. The pads' centres at the faces' centres (D 5.2.3's CoM).
void ManipScan::BeginClamp(const ControlInput& in) {
  for (Vec3& c : c_K_m_) c = R_MB_ * (R_KB_.transpose() * c + p_BK_m_ - p_BM_m_);
  for (Vec3& c : c_start_K_m_) c = R_MB_ * (R_KB_.transpose() * c + p_BK_m_ - p_BM_m_);
  R_KB_ = R_MB_;
  p_BK_m_ = p_BM_m_;
  c_from_K_m_ = c_K_m_;
  face_y_m_ = {width_.left_face_y_m, width_.right_face_y_m};
  centre_K_m_.x() = result_.measured[0] || result_.deduced[0] ? result_.centre_K_m.x() : centre_K_m_.x();
  size_K_m_ = result_.size_m;
  // The lift holds the pads with the servo turned by pi (task::PadPose: the box stays level
  // from the knee-up pose in front to the knee-down one on the back).
  if (config_.lift) pose_ = task::PadPose{true, config_.lift_path.knee_sign, false};
  // The pads at the faces' centres, or as near as they reach (up to a quarter of the box's
  // extent along X toward the body: the box still pivots little about the pads).
  const double x_centre = centre_K_m_.x();
  bool reach = false;
  for (double x = x_centre; x >= x_centre - 0.25 * size_K_m_.x() && !reach; x -= 0.005) {
    reach = true;
    for (int side = 0; side < 2 && reach; ++side) {
      const double out_sign = side == 0 ? 1.0 : -1.0;
      for (const double y : {face_y_m_[side] + out_sign * config_.standoff_m, face_y_m_[side] - out_sign * config_.inside_m}) {
        Vec3 q;
        double tool;
        reach = reach && PadJoints(side, Vec3(x, y, 0.5 * size_K_m_.z()), &q, &tool);
      }
    }
    if (reach) clamp_x_m_ = x;
  }
  if (!reach) {
    failure_ = "the scanned faces are out of the pads' reach for the clamp";
    BeginReturn(in);
    return;
  }
  for (int side = 0; side < 2; ++side) {
    const double out_sign = side == 0 ? 1.0 : -1.0;
    q_from_[side] = in.sensors->q_rad.segment<3>(3 * limbs_[side]);
    tool_from_[side] = in.sensors->tool_rad[limbs_[side]];
    PadJoints(side, Vec3(clamp_x_m_, face_y_m_[side] + out_sign * config_.standoff_m, 0.5 * size_K_m_.z()), &q_to_[side],
              &tool_to_[side]);
  }
  Begin(Phase::kClampApproach, in.t_s);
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

void ManipScan::Weigh(const ControlInput& in) {
  (void)in;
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

void ManipScan::BeginSetDown(const ControlInput& in, const char* why) {
  failure_ = why;
  set_down_ = true;
  slip_.Disarm();
  from_ = at_;
  if (phase_ == Phase::kTuck) {
    // The box is still away from the body: the faced limb first back down where it stood.
    BeginFacedMove(in, faced_park_q_);
    Begin(Phase::kUntuck, in.t_s);
    return;
  }
  // Back along the path, waypoint by waypoint, to the support.
  leg_ = std::max(0, leg_ - 1);
  leg_time_s_ = LegTime(plan_.w[leg_]);
  Begin(Phase::kSetDown, in.t_s);
}

void ManipScan::Abort(const ControlInput& in, const char* why) {
  if (!active() || failure_[0] != '\0') return;   // idle, or already on its way out
  switch (phase_) {
    case Phase::kReach: case Phase::kWidth: case Phase::kRise: case Phase::kDescend: case Phase::kLength:
    case Phase::kClampApproach:
      failure_ = why;
      BeginReturn(in);
      break;
    case Phase::kClose: case Phase::kHold:
      failure_ = why;
      c_from_K_m_ = c_K_m_;
      Begin(Phase::kRelease, in.t_s);
      break;
    case Phase::kRegrip: case Phase::kLiftOff: case Phase::kWeigh: case Phase::kCarry: case Phase::kTuck:
      BeginSetDown(in, why);
      break;
    default:   // latching over the back, or already releasing or returning: it ends by itself
      break;
  }
}

ManipScan::Phase ManipScan::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active()) return phase_;
  const double t = in.t_s, elapsed = t - t0_s_;
  const double ray_dx = params_.ir_sensors()->offset_z_m;
  const double mid_z = 0.5 * size_K_m_.z() + params_.tools()->pad_up_m;
  const double top_z = size_K_m_.z() + config_.rise_above_m + params_.tools()->pad_up_m;
  const double x_start = centre_K_m_.x() - 0.5 * size_K_m_.x() - config_.length_before_m - ray_dx;
  // Joint space (reach, return) between q_from and q_to, or Cartesian pad targets c_K_m_.
  bool joint_space = false;
  double s = 0.0;
  switch (phase_) {
    case Phase::kReach:
      joint_space = true;
      s = CosineRamp(elapsed / config_.reach_time_s);
      if (elapsed >= config_.reach_time_s + 0.3) {   // 0.3 s to settle
        Frame(in, &R_MB_, &p_BM_m_);
        Begin(Phase::kWidth, t);
      }
      break;
    case Phase::kWidth:
      Record(in, width_sweep_);
      if (elapsed >= config_.width_hold_s) Begin(Phase::kRise, t);
      break;
    case Phase::kRise: {
      Record(in, rise_sweep_);
      const double z = std::min(top_z, mid_z + config_.rise_speed_mps * elapsed);
      for (Vec3& c : c_K_m_) c.z() = z;
      if (z >= top_z) {
        c_from_K_m_ = c_K_m_;
        Begin(Phase::kDescend, t);
      }
      break;
    }
    case Phase::kDescend: {
      const double r = CosineRamp(elapsed / config_.move_time_s);
      for (int side = 0; side < 2; ++side) {
        const Vec3 to(x_start, c_from_K_m_[side].y(), mid_z);
        c_K_m_[side] = c_from_K_m_[side] + r * (to - c_from_K_m_[side]);
      }
      if (elapsed >= config_.move_time_s + 0.3) Begin(Phase::kLength, t);
      break;
    }
    case Phase::kLength: {
      Record(in, length_sweep_);
      const double x = std::min(length_end_x_m_, x_start + config_.length_speed_mps * elapsed);
      for (Vec3& c : c_K_m_) c.x() = x;
      if (x >= length_end_x_m_) {
        Finish();
        if (failure_[0] != '\0') BeginReturn(in);
        else BeginClamp(in);
      }
      break;
    }
    case Phase::kClampApproach: {
      // The lift's pose turns the servo by pi: joint space there (the pads clear of the faces).
      const double r = CosineRamp(elapsed / (config_.lift ? config_.reach_time_s : config_.move_time_s));
      joint_space = config_.lift && elapsed < config_.reach_time_s;
      s = r;
      for (int side = 0; side < 2; ++side) {
        const double out_sign = side == 0 ? 1.0 : -1.0;
        const Vec3 to(clamp_x_m_, face_y_m_[side] + out_sign * config_.standoff_m, 0.5 * size_K_m_.z());
        c_K_m_[side] = config_.lift ? to : c_from_K_m_[side] + r * (to - c_from_K_m_[side]);
      }
      if (elapsed >= (config_.lift ? config_.reach_time_s : config_.move_time_s) + 0.3) {
        c_from_K_m_ = c_K_m_;
        clamp_.Start(t);
        clamp_judging_ = false;
        clamp_slide_max_m_ = 0.0;
        Begin(Phase::kClose, t);
      }
      break;
    }
    case Phase::kClose: {
      const double r = CosineRamp(elapsed / config_.close_time_s);
      std::array<double, 2> e{};
      for (int side = 0; side < 2; ++side) {
        const double out_sign = side == 0 ? 1.0 : -1.0;
        c_K_m_[side].y() = c_from_K_m_[side].y() + r * (face_y_m_[side] - out_sign * config_.inside_m - c_from_K_m_[side].y());
        // The pad on the face: D (5.1)'s lever and angle; its yaw error carried to the pad.
        const Vec3 p_BP = R_KB_.transpose() * Vec3(c_K_m_[side].x(), face_y_m_[side], c_K_m_[side].z()) + p_BK_m_;
        Vec3 n_B = R_KB_.transpose() * Vec3(0.0, -out_sign, 0.0);
        clamp_geometry_[side] = task::ComputeClampGeometry(params_.kinematics(), limbs_[side], p_BP, n_B);
        const double q1 = in.sensors->q_rad[3 * limbs_[side]];
        e[side] = clamp_geometry_[side].lever_m * (yaw_cmd_rad_[side] - q1) * clamp_geometry_[side].press_sign;
      }
      // Judged once the targets stand inside the faces: while they move the yaw lags them.
      const bool judging = elapsed >= config_.close_time_s;
      if (judging && !clamp_judging_) clamp_x0_m_ = FeetMeanX(in);
      clamp_judging_ = judging;
      if (judging) {
        const double slide = std::abs(FeetMeanX(in) - clamp_x0_m_);
        clamp_slide_max_m_ = std::max(clamp_slide_max_m_, slide);
        if (slide > config_.clamp_slide_m) {
          failure_ = "auto-clamp: the box slid along the heading between the pads before its faces flexed";
          c_from_K_m_ = c_K_m_;
          Begin(Phase::kRelease, t);
          break;
        }
      }
      const task::AutoClampState c = judging ? clamp_.Update(t, t - t_prev_s_, e) : clamp_.state();
      if (c == task::AutoClampState::kClamped) {
        for (int side = 0; side < 2; ++side)
          clamp_force_n_[side] = task::ClampForce(clamp_geometry_[side], clamp_.clamp_cap_nm(), task::ClampForceModel::kLeverProjection).value;
        Begin(Phase::kHold, t);
      } else if (c == task::AutoClampState::kFailed) {
        failure_ = clamp_.failure();
        c_from_K_m_ = c_K_m_;
        Begin(Phase::kRelease, t);
      }
      break;
    }
    case Phase::kHold:
      if (elapsed >= config_.hold_s) {
        c_from_K_m_ = c_K_m_;
        if (!config_.lift) {
          Begin(Phase::kRelease, t);
          break;
        }
        // The faces as the pads hold them now (flexed): D 5.2.2's centimetre inside is from here.
        for (int side = 0; side < 2; ++side) {
          face_ref_y_m_[side] = PadFaceInK(side, in).y();
          cap_nm_[side] = clamp_.clamp_cap_nm();
        }
        // The lift-off first; the path onto the back is planned once the grip for the weighed
        // mass has squeezed the faces to where the pads will hold them (task/lift_path.h).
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
          break;
        }
        at_ = plan_.w[0];
        leg_ = 0;
        grip_from_n_ = 0.5 * (clamp_force_n_[0] + clamp_force_n_[1]);
        lift_grip_n_ = config_.grip_of_flex * grip_from_n_;
        grip_to_n_ = lift_grip_n_;
        after_regrip_ = Phase::kLiftOff;
        Begin(Phase::kRegrip, t);
      }
      break;
    case Phase::kRegrip:
    case Phase::kLiftOff:
    case Phase::kWeigh:
    case Phase::kCarry:
    case Phase::kTuck:
    case Phase::kUntuck:
    case Phase::kLatch:
    case Phase::kOpen:
    case Phase::kSetDown: {
      bool arrived = false;
      // After the latch the faced limb comes down with the pair already home (kClear).
      const bool home = phase_ == Phase::kUntuck && !set_down_;
      if (home) {
        joint_space = true;
        s = 1.0;
      }
      if (phase_ == Phase::kRegrip) {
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
      } else if (phase_ == Phase::kLiftOff || phase_ == Phase::kCarry || phase_ == Phase::kSetDown) {
        const task::LiftWaypoint& to = plan_.w[leg_];
        const double r = CosineRamp(elapsed / leg_time_s_);
        at_.x_m = from_.x_m + r * (to.x_m - from_.x_m);
        at_.z_m = from_.z_m + r * (to.z_m - from_.z_m);
        at_.shift = from_.shift + r * (to.shift - from_.shift);
        arrived = elapsed >= leg_time_s_ + 0.1;
      } else if (phase_ == Phase::kTuck || phase_ == Phase::kUntuck) {
        faced_s_ = CosineRamp(elapsed / config_.tuck_time_s);
        arrived = elapsed >= config_.tuck_time_s + 0.3;
      }
      if (phase_ == Phase::kLiftOff && arrived) {
        n_weigh_ = 0;
        sum_q_ = sum_tau_ = {Vec3::Zero(), Vec3::Zero()};
        sum_g_B_.setZero();
        Begin(Phase::kWeigh, t);
      } else if (phase_ == Phase::kWeigh) {
        if (elapsed >= config_.weigh_settle_s) {
          for (int side = 0; side < 2; ++side) {
            sum_q_[side] += in.sensors->q_rad.segment<3>(3 * limbs_[side]);
            sum_tau_[side] += in.sensors->tau_nm.segment<3>(3 * limbs_[side]);
          }
          sum_g_B_ += GravityInBody(in.state->q_WB.toRotationMatrix());
          ++n_weigh_;
        }
        if (elapsed >= config_.weigh_settle_s + config_.weigh_s) {
          Weigh(in);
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
      } else if (phase_ == Phase::kCarry && arrived) {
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
      } else if (phase_ == Phase::kTuck && arrived) {
        from_ = at_;
        leg_ = 3;
        leg_time_s_ = LegTime(plan_.w[leg_]);
        Begin(Phase::kCarry, t);
      } else if (phase_ == Phase::kUntuck && arrived) {
        faced_busy_ = tucked_ = false;
        if (set_down_) {
          from_ = at_;
          leg_ = 1;
          leg_time_s_ = LegTime(plan_.w[leg_]);
          Begin(Phase::kSetDown, t);
        } else {
          Begin(failure_[0] != '\0' ? Phase::kFailed : Phase::kDone, t);
          break;
        }
      } else if (phase_ == Phase::kLatch) {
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
      } else if (phase_ == Phase::kOpen) {
        open_m_ = CosineRamp(elapsed / config_.close_time_s) * (config_.standoff_m + config_.inside_m);
        if (elapsed >= config_.close_time_s + 0.2) {
          // Joint space home with the pads open, then the faced limb back down.
          for (int side = 0; side < 2; ++side) {
            q_from_[side] = in.sensors->q_rad.segment<3>(3 * limbs_[side]);
            tool_from_[side] = in.sensors->tool_rad[limbs_[side]];
            q_to_[side] = q_home_[side];
            tool_to_[side] = 0.0;
          }
          Begin(Phase::kClear, t);
        }
      } else if (phase_ == Phase::kSetDown && arrived) {
        if (leg_ == 0) {
          // On the support: the pads open off the faces in the lift's own pose (as after the
          // latch), the pair goes home in joint space and the faced limb, already down, stays.
          // (The scan's Cartesian release from here asked a pose out of the legs' reach once the
          // grip had held the box past the lift-off.)
          set_down_ = false;
          weight_ff_kg_ = 0.0;   // the box rests on the support
          Begin(Phase::kOpen, t);
          break;
        }
        if (leg_ == 2 && tucked_) {
          BeginFacedMove(in, faced_park_q_);
          Begin(Phase::kUntuck, t);
        } else {
          from_ = at_;
          --leg_;
          leg_time_s_ = LegTime(plan_.w[leg_]);
          Begin(Phase::kSetDown, t);
        }
      }
      // The slip watch (D 5.2.2): each pad's yaw error carried to the pad.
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
      if (home || phase_ == Phase::kDone || phase_ == Phase::kFailed) break;
      // The pads' joints for the box's pose now; each pad's torque limit from its own lever
      // for the grip force, D (5.1) inverted (D 5.2.2).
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
      break;
    }
    case Phase::kClear:
      joint_space = true;
      s = CosineRamp(elapsed / config_.reach_time_s);
      if (elapsed >= config_.reach_time_s + 0.2) {
        BeginFacedMove(in, faced_park_q_);
        Begin(Phase::kUntuck, t);
      }
      break;
    case Phase::kRelease: {
      const double r = CosineRamp(elapsed / config_.close_time_s);
      for (int side = 0; side < 2; ++side) {
        const double out_sign = side == 0 ? 1.0 : -1.0;
        c_K_m_[side].y() = c_from_K_m_[side].y() + r * (face_y_m_[side] + out_sign * config_.standoff_m - c_from_K_m_[side].y());
      }
      if (elapsed >= config_.close_time_s + 0.2) {
        c_from_K_m_ = c_K_m_;
        Begin(Phase::kRetreat, t);
      }
      break;
    }
    case Phase::kRetreat: {
      const double r = CosineRamp(elapsed / config_.move_time_s);
      for (int side = 0; side < 2; ++side)
        c_K_m_[side] = c_from_K_m_[side] + r * (c_start_K_m_[side] - c_from_K_m_[side]);
      if (elapsed >= config_.move_time_s + 0.2) {
        for (int side = 0; side < 2; ++side) {
          q_from_[side] = in.sensors->q_rad.segment<3>(3 * limbs_[side]);
          tool_from_[side] = in.sensors->tool_rad[limbs_[side]];
          q_to_[side] = q_home_[side];
          tool_to_[side] = 0.0;
        }
        Begin(Phase::kReturn, t);
      }
      break;
    }
    case Phase::kReturn:
      joint_space = true;
      s = CosineRamp(elapsed / config_.reach_time_s);
      if (elapsed >= config_.reach_time_s) Begin(failure_[0] != '\0' ? Phase::kFailed : Phase::kDone, t);
      break;
    case Phase::kIdle: case Phase::kDone: case Phase::kFailed:
      return phase_;
  }
  if (failure_[0] != '\0' && phase_ != Phase::kRetreat && phase_ != Phase::kReturn && phase_ != Phase::kFailed &&
      phase_ != Phase::kRelease && phase_ != Phase::kSetDown && phase_ != Phase::kOpen && phase_ != Phase::kClear &&
      phase_ != Phase::kTuck && phase_ != Phase::kUntuck)
    BeginReturn(in);
  const bool lifting = lift_q_ && (phase_ == Phase::kRegrip || phase_ == Phase::kLiftOff || phase_ == Phase::kWeigh ||
                                   phase_ == Phase::kCarry || phase_ == Phase::kLatch || phase_ == Phase::kOpen ||
                                   phase_ == Phase::kSetDown || phase_ == Phase::kTuck || phase_ == Phase::kUntuck);
  lift_q_ = false;
  t_prev_s_ = t;
  // The clamping module's torque cap (D 5.2.1); the BEAR's own limit otherwise.
  const bool capped = phase_ == Phase::kClose || phase_ == Phase::kHold || phase_ == Phase::kRelease || lifting;
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  const Vec3 g_B = GravityInBody(R_WB);
  for (int side = 0; side < 2; ++side) {
    const int limb = limbs_[side];
    Vec3 q_des;
    double tool_des;
    if (joint_space) {
      q_des = q_from_[side] + s * (q_to_[side] - q_from_[side]);
      tool_des = tool_from_[side] + s * (tool_to_[side] - tool_from_[side]);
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
    out.magnet_on = latched_ || phase_ == Phase::kLatch;
    yaw_cmd_rad_[side] = q_des[0];
  }
  if (faced_busy_) {
    // The faced limb folded out of the box's way and back (task/lift_path.h), in joint space.
    const int limb = params_.tools()->faced_limb;
    const Vec3 q = in.sensors->q_rad.segment<3>(3 * limb);
    out.q_des_rad.segment<3>(3 * limb) = faced_from_q_ + faced_s_ * (faced_to_q_ - faced_from_q_);
    out.qd_des_radps.segment<3>(3 * limb).setZero();
    out.tau_ff_nm.segment<3>(3 * limb) = dynamics_.Gravity(limb, q, g_B, in.sensors->wing_rad[limb]);
    out.kp_nm_per_rad.segment<3>(3 * limb).setConstant(config_.kp_nm_per_rad);
    out.kd_nms_per_rad.segment<3>(3 * limb).setConstant(config_.kd_nms_per_rad);
    for (int j = 0; j < 3; ++j) out.motor_torque_limit_nm[3 * limb + j] = hal::kNoTorqueSettingNm;
  }
  return phase_;
}

}  // namespace alphred
