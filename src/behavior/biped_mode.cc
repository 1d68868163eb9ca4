#include "behavior/biped_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "behavior/hip_yaw_clearance.h"
#include "behavior/whole_body_com.h"
#include "core/config_error.h"
#include "core/ramp.h"
#include "core/so3.h"

namespace alphred {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Before a step the CoM goes this far of the way from the centroid of the four feet to that of
// the three that stay: 0.09-0.13 m of margin in the four steps, within the legs' reach.
constexpr double kStepShiftFraction = 0.9;
// A winged foot counts as a bar once its wings are this close to deployed_rad.
constexpr double kWingDownFraction = 0.95;

Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

}  // namespace

const char* ToString(BipedMode::Phase p) {
  using P = BipedMode::Phase;
  switch (p) {
    case P::kWingsDown: return "wings_down";
    case P::kStepShift: return "step_shift";
    case P::kStepUnload: return "step_unload";
    case P::kStepSwing: return "step_swing";
    case P::kStepPlace: return "step_place";
    case P::kStepLoad: return "step_load";
    case P::kCenter: return "center";
    case P::kFreeUnload: return "free_unload";
    case P::kFreeLift: return "free_lift";
    case P::kBalance: return "balance";
    case P::kFreeLower: return "free_lower";
    case P::kFreePlace: return "free_place";
    case P::kFreeLoad: return "free_load";
    case P::kWingsUp: return "wings_up";
    case P::kSettle: return "settle";
    case P::kDone: return "done";
    case P::kFailed: return "failed";
  }
  return "unknown";
}

BipedMode::BipedMode(const RobotModel& model, const BipedConfig& config)
    : model_(model),
      kin_(model.kinematics()),
      dynamics_(model),
      config_(config),
      balance_(model, config.balance),
      picks_(model),
      omni_(model.mode_pose(ModePoseId::kOmni)),
      biped_(model.mode_pose(ModePoseId::kBiped)) {
  stance_pair_ = model.roles.biped_stance;
  int k = 0;
  for (int i = 0; i < kNumLimbs; ++i)
    if (i != stance_pair_[0] && i != stance_pair_[1]) free_pair_[k++] = i;
  const Wings* w = model.wings();
  if (w == nullptr || !w->On(stance_pair_[0]) || !w->On(stance_pair_[1]))
    throw ConfigError(model.robot_dir + "/robot.yaml", "extras.wings",
                      "the biped mode needs wings on limb_pairs.biped_stance (D 5.1)");
  if (!(config.min_height_m < config.max_height_m))
    throw ConfigError("biped mode", "min_height_m", "must be below max_height_m");
  height_ref_m_ = std::clamp(config.height_m, config.min_height_m, config.max_height_m);
}

bool BipedMode::CanEnter(const ControlInput& in, const char** why) const {
  const hal::SensorFrame& s = *in.sensors;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!s.contact[i]) {
      *why = "a foot is not on the ground";
      return false;
    }
  }
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  const Vec3 rpy = RollPitchYaw(R_WB);
  if (std::abs(rpy.x()) > 0.15 || std::abs(rpy.y()) > 0.15) {
    *why = "the body is not level";
    return false;
  }
  SupportPoints pts;
  for (int i = 0; i < kNumLimbs; ++i)
    pts.Add((in.state->p_WB_m + R_WB * kin_.FootPosition(i, s.q_rad.segment<3>(3 * i))).head<2>());
  const Vec3 c = in.state->p_WB_m + R_WB * WholeBodyComB(model_, s.q_rad, s.wing_rad);
  if (SupportMargin(pts, c.head<2>()) < config_.min_entry_margin_m) {
    *why = "the CoM is not inside the four feet's support polygon";
    return false;
  }
  *why = "";
  return true;
}

void BipedMode::Enter(Phase p, double t_s) {
  phase_ = p;
  t_phase_s_ = t_s;
}

void BipedMode::Activate(const ControlInput& in) {
  const hal::SensorFrame& s = *in.sensors;
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  for (int i = 0; i < kNumLimbs; ++i) {
    p_WF_hold_m_[i] = in.state->p_WB_m + R_WB * kin_.FootPosition(i, s.q_rad.segment<3>(3 * i));
    role_[i] = LegRole::kStance;
    load_[i] = 1.0;
    p_WF_target_m_[i] = p_WF_hold_m_[i];
  }
  com_W_m_ = in.state->p_WB_m + R_WB * WholeBodyComB(model_, s.q_rad, s.wing_rad);
  c_ref_W_m_ = com_W_m_;
  yaw_ref_rad_ = YawOf(R_WB);
  double ground = 0.0;
  for (const Vec3& p : p_WF_hold_m_) ground += p.z() / kNumLimbs;
  ground_z_m_ = ground - model_.foot_radius_m;
  height_now_m_ = height_from_m_ = in.state->p_WB_m.z() - ground_z_m_;
  wing_ref_rad_ = 0.0;
  exit_requested_ = false;
  steps_done_ = 0;
  stepping_to_biped_ = true;
  min_margin_m_ = kInf;
  solver_failures_ = 0;
  progress_ = ModeProgress{ModePhase::kEntering, "", kInf};
  Enter(Phase::kWingsDown, in.t_s);
  active_ = true;
}

void BipedMode::ActivateInMode(const ControlInput& in) {
  // Already standing on the two bars, free limbs up: balance from the first cycle.
  Activate(in);
  for (int i : free_pair_) {
    role_[i] = LegRole::kFree;
    load_[i] = 0.0;
  }
  wing_ref_rad_ = model_.wings()->deployed_rad;
  c_ref_W_m_.head<2>() = 0.5 * (p_WF_hold_m_[stance_pair_[0]] + p_WF_hold_m_[stance_pair_[1]]).head<2>();
  // The ground is under the two bars only: Activate's mean over four feet counted the free
  // feet, which are up (the exit then lowered them onto a ground 6 cm too high, "a free limb
  // found no ground", and held the body there).
  ground_z_m_ = 0.5 * (p_WF_hold_m_[stance_pair_[0]].z() + p_WF_hold_m_[stance_pair_[1]].z()) - model_.foot_radius_m;
  height_now_m_ = height_from_m_ = in.state->p_WB_m.z() - ground_z_m_;
  progress_.phase = ModePhase::kActive;
  t_balance_start_s_ = in.t_s;
  Enter(Phase::kBalance, in.t_s);
}

void BipedMode::RequestExit() {
  if (phase_ == Phase::kDone || phase_ == Phase::kFailed) return;
  exit_requested_ = true;
}

void BipedMode::Reset() {
  phase_ = Phase::kDone;
  active_ = false;
  exit_requested_ = false;
  progress_ = ModeProgress{};
}

ControllerStats BipedMode::stats() const {
  ControllerStats s;
  s.solver_failures = solver_failures_;
  s.safe_stand = phase_ == Phase::kFailed;
  return s;
}

void BipedMode::SetBodyHeight(double height_m) {
  if (!std::isfinite(height_m)) return;
  height_ref_m_ = std::clamp(height_m, config_.min_height_m, config_.max_height_m);
}

void BipedMode::Fail(const char* why, double t_s) {
  progress_.phase = ModePhase::kFailed;
  progress_.reason = why;
  // Hold what stands: a foot in the air stays where it is.
  Enter(Phase::kFailed, t_s);
}

Vec3 BipedMode::FootContactCentre(int limb) const {
  Vec3 c = p_WF_hold_m_[limb];
  c.z() -= model_.foot_radius_m;
  return c;
}

Vec3 BipedMode::ContactPointsCentroid(int skip_limb) const {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (i == skip_limb || role_[i] != LegRole::kStance) continue;
    sum += FootContactCentre(i);
    ++n;
  }
  return n > 0 ? Vec3(sum / n) : Vec3(c_ref_W_m_);
}

void BipedMode::BeginStep(int limb, bool to_biped, double t_s) {
  step_limb_ = limb;
  stepping_to_biped_ = to_biped;
  const ModePose& pose = to_biped ? biped_ : omni_;
  p_WF_from_m_[limb] = p_WF_hold_m_[limb];
  // The goal: the pose's foothold about the CoM's place in the target stance, on the same
  // ground as the foot now.
  const Vec3 p_B = pose.foot_pos_B_m[limb];
  const Vec3 centre = 0.5 * (p_WF_hold_m_[stance_pair_[0]] + p_WF_hold_m_[stance_pair_[1]]);
  Vec3 goal = centre + Rz(yaw_ref_rad_) * Vec3(p_B.x(), p_B.y(), 0.0);
  goal.z() = p_WF_hold_m_[limb].z();
  p_WF_to_m_[limb] = goal;
  c_from_W_m_ = c_ref_W_m_;
  const Vec3 tri = ContactPointsCentroid(limb), quad = ContactPointsCentroid(-1);
  c_to_W_m_ = c_ref_W_m_;
  c_to_W_m_.head<2>() = quad.head<2>() + kStepShiftFraction * (tri - quad).head<2>();
  // The body travels with the CoM (p_WB_des = c_ref - R_WD c_B): stop the travel where a
  // stance foot would come within min_hip_radial_m of its hip-yaw axis.
  const Mat3 R_WD = Rz(yaw_ref_rad_);
  Vec3 d_W = c_to_W_m_ - c_from_W_m_;
  d_W.z() = 0.0;
  const Vec3 d_B = R_WD.transpose() * d_W;
  double fraction = 1.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (i == limb || role_[i] != LegRole::kStance) continue;
    const Vec3 p_BF = R_WD.transpose() * (p_WF_hold_m_[i] - reference_.p_WB_m);
    fraction = std::min(fraction, MaxShiftFraction(kin_, i, p_BF, d_B, config_.min_hip_radial_m));
  }
  c_to_W_m_.head<2>() = c_from_W_m_.head<2>() + fraction * d_W.head<2>();
  Enter(Phase::kStepShift, t_s);
}

void BipedMode::AfterSteps(double t_s) {
  c_from_W_m_ = c_ref_W_m_;
  c_to_W_m_ = c_ref_W_m_;
  if (stepping_to_biped_) {
    c_to_W_m_.head<2>() = 0.5 * (p_WF_hold_m_[stance_pair_[0]] + p_WF_hold_m_[stance_pair_[1]]).head<2>();
    Enter(Phase::kCenter, t_s);
  } else {
    Enter(Phase::kWingsUp, t_s);
  }
}

void BipedMode::UpdatePhase(const ControlInput& in) {
  const double t = in.t_s;
  const double dt = std::clamp(t - t_last_s_, 0.0, 0.05);
  const double s = t - t_phase_s_;
  const hal::SensorFrame& sensors = *in.sensors;
  const double deployed = model_.wings()->deployed_rad;
  auto wings_down = [&] {
    for (int i : stance_pair_)
      if (sensors.wing_rad[i] < kWingDownFraction * deployed) return false;
    return true;
  };
  auto move_com = [&](double duration) {
    c_ref_W_m_.head<2>() = c_from_W_m_.head<2>() + CosineRamp(s / duration) * (c_to_W_m_ - c_from_W_m_).head<2>();
    return s >= duration;
  };
  // The height follows its reference at a bounded rate (all phases).
  const double dh = std::clamp(height_target_m_ - height_now_m_, -config_.height_rate_mps * dt,
                               config_.height_rate_mps * dt);
  height_now_m_ += dh;

  switch (phase_) {
    case Phase::kWingsDown:
      height_target_m_ = height_now_m_;
      wing_ref_rad_ = deployed * CosineRamp(s / config_.wings_s);
      if (s >= config_.wings_s && wings_down()) BeginStep(stance_pair_[0], true, t);
      else if (s > 3.0 * config_.wings_s) Fail("the wings did not come down", t);
      break;
    case Phase::kStepShift:
      if (move_com(config_.shift_s)) Enter(Phase::kStepUnload, t);
      break;
    case Phase::kStepUnload:
      load_[step_limb_] = 1.0 - CosineRamp(s / config_.load_s);
      if (s >= config_.load_s) {
        load_[step_limb_] = 0.0;
        role_[step_limb_] = LegRole::kSwing;
        Enter(Phase::kStepSwing, t);
      }
      break;
    case Phase::kStepSwing: {
      const double u = std::min(s / config_.swing_s, 1.0);
      const Vec3& a = p_WF_from_m_[step_limb_];
      const Vec3& b = p_WF_to_m_[step_limb_];
      Vec3 p = a + CosineRamp(u) * (b - a);
      p.z() = a.z() + CosineRamp(u) * (b.z() + 0.01 - a.z()) + config_.step_height_m * std::sin(kPi * u);
      p_WF_target_m_[step_limb_] = p;
      if (u >= 1.0) {
        place_z_m_ = p.z();
        Enter(Phase::kStepPlace, t);
      }
      break;
    }
    case Phase::kStepPlace:
      place_z_m_ -= config_.place_speed_mps * dt;
      p_WF_target_m_[step_limb_].z() = place_z_m_;
      if (sensors.contact[step_limb_]) {
        p_WF_hold_m_[step_limb_] = p_WF_now_m_[step_limb_];
        p_WF_target_m_[step_limb_] = p_WF_hold_m_[step_limb_];
        role_[step_limb_] = LegRole::kStance;
        load_[step_limb_] = 0.0;
        Enter(Phase::kStepLoad, t);
      } else if (place_z_m_ < p_WF_to_m_[step_limb_].z() - config_.place_depth_m) {
        Fail("a stepping foot found no ground", t);
      }
      break;
    case Phase::kStepLoad:
      load_[step_limb_] = CosineRamp(s / config_.load_s);
      if (s >= config_.load_s) {
        load_[step_limb_] = 1.0;
        ++steps_done_;
        if (steps_done_ < 2) BeginStep(stance_pair_[1], stepping_to_biped_, t);
        else AfterSteps(t);
      }
      break;
    case Phase::kCenter:
      if (move_com(config_.shift_s)) Enter(Phase::kFreeUnload, t);
      break;
    case Phase::kFreeUnload:
      for (int i : free_pair_) load_[i] = 1.0 - CosineRamp(s / (2.0 * config_.load_s));
      if (s >= 2.0 * config_.load_s) {
        for (int i : free_pair_) {
          load_[i] = 0.0;
          role_[i] = LegRole::kFree;
          p_BF_free_from_m_[i] = p_BF_now_m_[i];
          // This cycle's command already treats the limb as free: hold it where it is
          // (the lift's targets start next cycle).
          p_BF_free_target_m_[i] = p_BF_now_m_[i];
          a_BF_free_mps2_[i].setZero();
        }
        height_target_m_ = height_ref_m_;
        Enter(Phase::kFreeLift, t);
      }
      break;
    case Phase::kFreeLift: {
      const double u = CosineRamp(s / config_.lift_s);
      for (int i : free_pair_) {
        p_BF_free_target_m_[i] = p_BF_free_from_m_[i] + u * (biped_.foot_pos_B_m[i] - p_BF_free_from_m_[i]);
        p_BF_free_target_m_[i].z() += 0.04 * std::sin(kPi * std::min(s / config_.lift_s, 1.0));
      }
      if (s >= config_.lift_s) {
        t_balance_start_s_ = t;
        progress_.phase = ModePhase::kActive;
        Enter(Phase::kBalance, t);
      }
      break;
    }
    case Phase::kBalance: {
      height_target_m_ = height_ref_m_;
      const double fade = config_.move_free_limbs ? CosineRamp((t - t_balance_start_s_) / 2.0) : 0.0;
      const double tau = t - t_balance_start_s_;
      for (int k = 0; k < 2; ++k) {
        const int i = free_pair_[k];
        Vec3 p = biped_.foot_pos_B_m[i], a = Vec3::Zero();
        for (int d = 0; d < 3; ++d) {
          const double w = 2.0 * kPi * config_.free_frequency_hz[d];
          const double ph = w * tau + (k == 0 ? 0.0 : 0.5 * kPi * (d + 1));
          p[d] += fade * config_.free_amplitude_m[d] * std::sin(ph);
          a[d] = -fade * config_.free_amplitude_m[d] * w * w * std::sin(ph);
        }
        p_BF_free_target_m_[i] = p;
        a_BF_free_mps2_[i] = a;
      }
      if (exit_requested_) {
        progress_.phase = ModePhase::kExiting;
        for (int i : free_pair_) {
          p_BF_free_from_m_[i] = p_BF_free_target_m_[i];
          a_BF_free_mps2_[i].setZero();
        }
        height_target_m_ = omni_.base_height_m;
        Enter(Phase::kFreeLower, t);
      }
      break;
    }
    case Phase::kFreeLower: {
      const double u = CosineRamp(s / config_.lift_s);
      for (int i : free_pair_) {
        const Vec3 goal = omni_.foot_pos_B_m[i] + Vec3(0, 0, 0.03);
        p_BF_free_target_m_[i] = p_BF_free_from_m_[i] + u * (goal - p_BF_free_from_m_[i]);
      }
      if (s >= config_.lift_s && std::abs(height_now_m_ - height_target_m_) < 1e-3) {
        for (int i : free_pair_) p_BF_free_from_m_[i] = p_BF_free_target_m_[i];
        Enter(Phase::kFreePlace, t);
      }
      break;
    }
    case Phase::kFreePlace: {
      bool all = true;
      for (int i : free_pair_) {
        if (role_[i] == LegRole::kStance) continue;
        all = false;
        p_BF_free_target_m_[i].z() -= config_.place_speed_mps * dt;
        if (sensors.contact[i]) {
          p_WF_hold_m_[i] = p_WF_now_m_[i];
          role_[i] = LegRole::kStance;
          load_[i] = 0.0;
        } else if (p_BF_free_target_m_[i].z() < omni_.foot_pos_B_m[i].z() - config_.place_depth_m) {
          Fail("a free limb found no ground", t);
          return;
        }
      }
      if (all) Enter(Phase::kFreeLoad, t);
      break;
    }
    case Phase::kFreeLoad:
      for (int i : free_pair_) load_[i] = CosineRamp(s / (2.0 * config_.load_s));
      if (s >= 2.0 * config_.load_s) {
        for (int i : free_pair_) load_[i] = 1.0;
        steps_done_ = 0;
        BeginStep(stance_pair_[0], false, t);
      }
      break;
    case Phase::kWingsUp:
      wing_ref_rad_ = deployed * (1.0 - CosineRamp(s / config_.wings_s));
      if (s >= config_.wings_s) {
        c_from_W_m_ = c_ref_W_m_;
        c_to_W_m_ = ContactPointsCentroid(-1);
        Enter(Phase::kSettle, t);
      }
      break;
    case Phase::kSettle:
      if (move_com(config_.shift_s)) {
        progress_.phase = ModePhase::kDone;
        Enter(Phase::kDone, t);
      }
      break;
    case Phase::kDone:
    case Phase::kFailed:
      break;
  }
}

void BipedMode::BuildContacts(const Mat3& R_WB, const JointVector& q, const std::array<double, kNumLimbs>& wing_rad) {
  contacts_.Clear();
  support_.Clear();
  const Wings& w = *model_.wings();
  const double r = model_.foot_radius_m;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (role_[i] != LegRole::kStance) continue;
    const Vec3 c = p_WF_hold_m_[i] - Vec3(0, 0, r);
    const bool bar = w.On(i) && wing_rad[i] >= kWingDownFraction * w.deployed_rad;
    const bool counts = load_[i] >= 1.0;
    if (bar) {
      // The bar lies along the hip-pitch axis (the tibia's y), horizontal for a level body.
      const Vec3 axis_B = Eigen::AngleAxisd(model_.limbs[i].limb_angle_rad + q[3 * i], Vec3::UnitZ()) * Vec3::UnitY();
      Vec3 axis_W = R_WB * axis_B;
      axis_W.z() = 0.0;
      axis_W.normalize();
      for (double sgn : {-1.0, 1.0}) {
        const Vec3 p = c + sgn * w.ContactHalfSpan() * axis_W;
        if (load_[i] > 0.0) contacts_.Add(i, p);
        if (counts) support_.Add(p.head<2>());
      }
    } else {
      if (load_[i] > 0.0) contacts_.Add(i, c);
      if (counts) support_.Add(c.head<2>());
    }
  }
}

ControlStatus BipedMode::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  const hal::SensorFrame& s = *in.sensors;
  const BodyState& x = *in.state;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  const Vec3 c_B = WholeBodyComB(model_, s.q_rad, s.wing_rad);
  com_W_m_ = x.p_WB_m + R_WB * c_B;
  for (int i = 0; i < kNumLimbs; ++i) {
    p_BF_now_m_[i] = kin_.FootPosition(i, s.q_rad.segment<3>(3 * i));
    p_WF_now_m_[i] = x.p_WB_m + R_WB * p_BF_now_m_[i];
  }

  UpdatePhase(in);
  t_last_s_ = in.t_s;
  if (phase_ == Phase::kBalance) picks_.Take(in, ground_z_m_, config_.max_height_m);

  // The reference: CoM over the support, at the body height; level, at the latched yaw.
  const Mat3 R_WD = Rz(yaw_ref_rad_);
  c_ref_W_m_.z() = ground_z_m_ + height_now_m_ + (R_WD * c_B).z();
  const Vec3 p_WB_des = c_ref_W_m_ - R_WD * c_B;

  BuildContacts(R_WB, s.q_rad, s.wing_rad);
  BalanceState bs;
  bs.c_W_m = com_W_m_;
  bs.v_W_mps = x.v_WB_mps;
  bs.R_WB = R_WB;
  bs.w_B_radps = x.w_B_radps;
  BalanceTarget bt;
  bt.c_ref_W_m = c_ref_W_m_;
  bt.R_WD = R_WD;
  const BalanceResult& res = balance_.Solve(bs, bt, contacts_, load_, p_WF_hold_m_);
  if (!res.ok && contacts_.count > 0) ++solver_failures_;

  const double margin = SupportMargin(support_, com_W_m_.head<2>());
  progress_.support_margin_m = margin;
  if (phase_ != Phase::kDone) min_margin_m_ = std::min(min_margin_m_, margin);

  const Vec3 g_B = GravityInBody(R_WB);
  out.mode = hal::CommandMode::kPositionPd;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 q = s.q_rad.segment<3>(3 * i);
    const Vec3 qd = s.qd_radps.segment<3>(3 * i);
    const double wing = s.wing_rad[i];
    Vec3 target_B, tau, a_B = Vec3::Zero();
    double kp = config_.kp_free, kd = config_.kd_free;
    switch (role_[i]) {
      case LegRole::kStance:
        target_B = R_WD.transpose() * (p_WF_hold_m_[i] - p_WB_des);
        tau = dynamics_.Gravity(i, q, g_B, wing) + balance_.StanceTorque(i, q, R_WB);
        kp = config_.kp_stance;
        kd = config_.kd_stance;
        break;
      case LegRole::kSwing:
        // A foot in the air goes to its world target through the body's estimated pose: the
        // body tilts by a few hundredths of a radian on three feet (the joint PD against the
        // balance's attitude PD), and mapped through the level reference instead the foot came
        // down 0.8 cm above its target 0.44 m out, leaving too little of place_depth_m to
        // close the switch ("a stepping foot found no ground").
        target_B = R_WB.transpose() * (p_WF_target_m_[i] - x.p_WB_m);
        dynamics_.FeedForwardTorque(i, q, qd, a_B, g_B, &tau, wing);
        break;
      case LegRole::kFree:
      default:
        target_B = p_BF_free_target_m_[i];
        a_B = a_BF_free_mps2_[i];
        dynamics_.FeedForwardTorque(i, q, qd, a_B, g_B, &tau, wing);   // D (4.10)
        break;
    }
    Vec3 q_des;
    kin_.InverseKinematics(i, target_B, &q_des);   // clamped and finite when out of reach
    out.q_des_rad.segment<3>(3 * i) = q_des;
    out.qd_des_radps.segment<3>(3 * i).setZero();
    out.tau_ff_nm.segment<3>(3 * i) = tau;
    out.kp_nm_per_rad.segment<3>(3 * i).setConstant(kp);
    out.kd_nms_per_rad.segment<3>(3 * i).setConstant(kd);
    out.wing_des_rad[i] = model_.wings()->On(i) ? wing_ref_rad_ : 0.0;
    reference_.contact[i] = role_[i] == LegRole::kStance;
  }
  // Never a non-finite command: fall back to damping about the measured pose.
  bool finite = out.q_des_rad.allFinite() && out.tau_ff_nm.allFinite();
  for (double w : out.wing_des_rad) finite = finite && std::isfinite(w);
  if (!finite) {
    out.q_des_rad = s.q_rad;
    out.tau_ff_nm.setZero();
    out.kp_nm_per_rad.setZero();
    out.kd_nms_per_rad.setConstant(config_.kd_stance);
    for (double& w : out.wing_des_rad) w = 0.0;
    if (phase_ != Phase::kFailed) Fail("a non-finite command", in.t_s);
  }

  if (context_.support != nullptr) {
    SupportState& sup = context_.support->Loan();
    for (int i = 0; i < kNumLimbs; ++i) sup.stance_owned[i] = role_[i] == LegRole::kStance;
    sup.ground = GroundPlaneEstimate{};
    sup.ground.z_W_m = ground_z_m_;
    sup.ground.anchor_xy_W_m = x.p_WB_m.head<2>();
    context_.support->Publish(in.t_s);
  }
  reference_.p_WB_m = p_WB_des;
  reference_.rpy_rad = Vec3(0, 0, yaw_ref_rad_);
  reference_.v_WB_mps.setZero();
  reference_.w_B_radps.setZero();
  return phase_ == Phase::kFailed ? ControlStatus::kSafeStand : ControlStatus::kRunning;
}

void BipedMode::Expect(double /*t_s*/, ContactExpectation* out) const {
  for (int i = 0; i < kNumLimbs; ++i) {
    FootExpectation& f = out->feet[i];
    f.scheduled_stance = role_[i] == LegRole::kStance;
    f.elapsed_s = kInf;
    f.remaining_s = kInf;
    f.ground_from_plan = false;
    f.ground_z_W_m = ground_z_m_;
  }
}

}  // namespace alphred
