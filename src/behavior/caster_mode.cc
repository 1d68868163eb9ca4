#include "behavior/caster_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/LU>

#include "behavior/support_polygon.h"
#include "core/ramp.h"
#include "core/so3.h"

namespace alphred {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

double Clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

// v moved toward target by at most step.
double Toward(double v, double target, double step) { return v + Clamp(target - v, -step, step); }

}  // namespace

const char* ToString(CasterMode::Stage stage) {
  switch (stage) {
    case CasterMode::Stage::kSit: return "sit";
    case CasterMode::Stage::kSitSettle: return "sit_settle";
    case CasterMode::Stage::kTuck: return "tuck";
    case CasterMode::Stage::kRoll: return "roll";
    case CasterMode::Stage::kBrake: return "brake";
    case CasterMode::Stage::kUntuck: return "untuck";
    case CasterMode::Stage::kRise: return "rise";
    case CasterMode::Stage::kRiseSettle: return "rise_settle";
    case CasterMode::Stage::kDone: return "done";
    case CasterMode::Stage::kFailed: return "failed";
    case CasterMode::Stage::kSafeSit: return "safe_sit";
  }
  return "?";
}

CasterMode::CasterMode(const RobotModel& params, const CasterModeConfig& config)
    : params_(params), kinematics_(params.kinematics()), dynamics_(params), config_(config), desk_(params) {
  if (params.casters() == nullptr) throw std::invalid_argument(params.name + " has no casters (extras.casters)");
  const ModePose& caster = params.mode_pose(ModePoseId::kCaster);
  const ModePose& omni = params.mode_pose(ModePoseId::kOmni);
  caster_height_m_ = caster.base_height_m;
  omni_height_m_ = omni.base_height_m;
  ground_z_B_m_ = -(caster_height_m_ - params.foot_radius_m);
  const LinkLengths& l = params.link_lengths;
  for (int i = 0; i < kNumLimbs; ++i) {
    omni_B_m_[i] = omni.foot_pos_B_m[i];
    // Tibia vertical: the knee l2 straight above the foot, the femur from the pitch axis (l0
    // out from the yaw axis, at the hip's height) to it.
    const Vec3& hip = params.limbs[i].hip_pos_B_m;
    const double knee_z = ground_z_B_m_ + l.tibia_m - hip.z();
    if (std::abs(knee_z) >= l.femur_m)
      throw std::invalid_argument("caster stroke: the knee cannot stand above the foot of " + params.limbs[i].name);
    const double radial = l.yaw_to_pitch_m + std::sqrt(l.femur_m * l.femur_m - knee_z * knee_z);
    // Beside the hip, on its side of the body: the stroke along x is tangent to the foot's
    // circle about the hip-yaw axis there, so hip yaw alone keeps the tibia upright.
    const double side = hip.y() >= 0.0 ? 1.0 : -1.0;
    centre_B_m_[i] = Vec3(hip.x(), hip.y() + side * radial, ground_z_B_m_);
    // The stroke runs outward of it, away from the neighbour on the same side: the front and
    // hind feet of a side stroke on one line, and the legs collide (self-collision).
    stroke_mid_B_m_[i] = centre_B_m_[i] + Vec3((hip.x() >= 0.0 ? 1.0 : -1.0) * config_.stroke_outward_m, 0.0, 0.0);
    for (const double end : {-1.0, 1.0}) {
      Vec3 q;
      const Vec3 p = stroke_mid_B_m_[i] + Vec3(end * config_.stroke_half_length_m, 0.0, config_.lift_height_m);
      if (kinematics_.InverseKinematics(i, p, &q) != IkStatus::kOk || kinematics_.InverseKinematics(i, centre_B_m_[i], &q) != IkStatus::kOk)
        throw std::invalid_argument("caster stroke of " + params.limbs[i].name + " is out of the leg's reach");
    }
  }
  pairs_ = params.roles.TrotPairs();
  // A leg's linear momentum relative to the body when its foot moves at v by hip yaw (the
  // stroke): each link moves at v r_link / r_foot, r the distance from the hip-yaw axis.
  Vec3 q;
  kinematics_.InverseKinematics(0, centre_B_m_[0], &q);
  const double c2 = std::cos(q[1]), c23 = std::cos(q[1] + q[2]);
  const double r_foot = l.yaw_to_pitch_m + l.femur_m * c2 + l.tibia_m * c23;
  double momentum = params.yaw_link.mass_kg * params.yaw_link.com_m.x() +
                    params.femur.mass_kg * (l.yaw_to_pitch_m + params.femur.com_m.x() * c2) +
                    params.tibia.mass_kg * (l.yaw_to_pitch_m + l.femur_m * c2 + params.tibia.com_m.x() * c23);
  if (params.wings() != nullptr) momentum += 2.0 * params.wings()->link.mass_kg * r_foot;   // at the foot
  leg_effective_mass_kg_ = momentum / r_foot;
}

bool CasterMode::CanEnter(const ControlInput& in, const char** why) const {
  const BodyState& x = *in.state;
  const Vec3 rpy = RollPitchYaw(x.q_WB.toRotationMatrix());
  if (std::abs(rpy.x()) > 0.15 || std::abs(rpy.y()) > 0.15) {
    *why = "the body is not level enough to sit on the casters";
    return false;
  }
  if (x.v_WB_mps.head<2>().norm() > 0.2) {
    *why = "the body is moving: sit down onto the casters at rest";
    return false;
  }
  return true;
}

void CasterMode::Begin(Stage stage, double t_s) {
  stage_ = stage;
  stage_t0_s_ = t_s;
}

void CasterMode::Activate(const ControlInput& in) {
  Reset();
  active_ = true;
  t_prev_s_ = in.t_s;
  for (int i = 0; i < kNumLimbs; ++i) {
    start_B_m_[i] = kinematics_.FootPosition(i, in.sensors->q_rad.segment<3>(3 * i));
    feet_[i] = Foot{};
    feet_[i].p_B_m = start_B_m_[i];
  }
  start_height_m_ = in.state->p_WB_m.z();
  // The feet's sphere centres in the world as the estimate has them, before any roll.
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  sit_feet_z_W_m_ = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) sit_feet_z_W_m_ += (in.state->p_WB_m + R_WB * start_B_m_[i]).z() / kNumLimbs;
  Begin(Stage::kSit, in.t_s);
}

void CasterMode::ActivateInMode(const ControlInput& in) {
  Reset();
  active_ = true;
  t_prev_s_ = in.t_s;
  // Sitting on the casters, the feet down where they are: they hold until a command.
  for (int i = 0; i < kNumLimbs; ++i) {
    feet_[i] = Foot{};
    feet_[i].phase = FootPhase::kStance;
    feet_[i].t0_s = in.t_s;
    feet_[i].p_B_m = kinematics_.FootPosition(i, in.sensors->q_rad.segment<3>(3 * i));
    feet_[i].p_B_m.z() = ground_z_B_m_ - config_.press_depth_m;
  }
  Begin(Stage::kRoll, in.t_s);
}

void CasterMode::Reset() {
  active_ = false;
  stage_ = Stage::kDone;
  sit_feet_z_W_m_ = std::numeric_limits<double>::quiet_NaN();
  exit_requested_ = false;
  failed_on_entry_ = false;
  reason_ = "";
  v_ref_B_mps_.setZero();
  w_ref_radps_ = 0.0;
  a_ref_B_mps2_.setZero();
  pushing_ = false;
  steering_ = false;
  hold_lifted_ = false;
  next_pair_ = 0;
  travel_dir_B_ = Vec2(1.0, 0.0);
  yaw_des_rad_ = 0.0;
  safe_ = false;
  manip_busy_ = faced_busy_ = still_ = resting_ = false;
}

void CasterMode::RequestExit() {
  if (stage_ == Stage::kRoll) {
    Begin(Stage::kBrake, t_prev_s_);
    brake_t0_s_ = t_prev_s_;
  }
  exit_requested_ = true;   // entering: taken up once the robot is on its casters
}

ModeProgress CasterMode::progress() const {
  ModeProgress p;
  p.reason = reason_;
  switch (stage_) {
    case Stage::kSit: case Stage::kSitSettle: case Stage::kTuck: p.phase = ModePhase::kEntering; break;
    case Stage::kRoll: p.phase = ModePhase::kActive; break;
    case Stage::kBrake: case Stage::kUntuck: case Stage::kRise: case Stage::kRiseSettle:
      p.phase = failed_on_entry_ ? ModePhase::kEntering : ModePhase::kExiting;
      break;
    case Stage::kDone: p.phase = ModePhase::kDone; break;
    case Stage::kFailed: case Stage::kSafeSit: p.phase = ModePhase::kFailed; break;
  }
  // Sitting and rising are quasi-static on the four feet (and the casters at the bottom):
  // the body's centre over the feet's polygon (the limbs are placed symmetrically about it).
  // Risen onto four loaded feet on the ground: the estimate's height, which drifted while
  // rolling (parked feet anchor nothing), can be taken from them before the hub takes over.
  // Caster mode rolls on flat ground (D 2.1: "across flat terrain"), so the feet come down on
  // the ground they left when the robot sat down.
  p.legs_anchor_height = stage_ == Stage::kRiseSettle && std::isfinite(sit_feet_z_W_m_);
  p.anchor_feet_z_W_m = sit_feet_z_W_m_;
  if (stage_ == Stage::kSit || stage_ == Stage::kRise) {
    SupportPoints support;
    for (int i = 0; i < kNumLimbs; ++i) support.Add(feet_[i].p_B_m.head<2>());
    p.support_margin_m = SupportMargin(support, Vec2::Zero());
  }
  return p;
}

void CasterMode::Expect(double t_s, ContactExpectation* out) const {
  for (int i = 0; i < kNumLimbs; ++i) {
    const Foot& f = feet_[i];
    FootExpectation& e = out->feet[i];
    e = FootExpectation{};
    const double elapsed = std::max(0.0, t_s - f.t0_s);
    switch (f.phase) {
      case FootPhase::kStance:
        e.scheduled_stance = true;
        e.elapsed_s = elapsed;
        e.remaining_s = kInf;   // the stroke ends where the foot reaches its end, not at a time
        break;
      case FootPhase::kSwing: case FootPhase::kTouchdown:
        e.scheduled_stance = false;
        e.elapsed_s = elapsed;
        e.remaining_s = std::max(0.0, f.duration_s - elapsed);
        break;
      case FootPhase::kParked:
        e.scheduled_stance = false;
        e.elapsed_s = elapsed;
        e.remaining_s = kInf;
        break;
    }
  }
}

ControllerStats CasterMode::stats() const {
  ControllerStats s;
  s.safe_stand = stage_ == Stage::kSafeSit;
  return s;
}

void CasterMode::Fail(const char* reason, double t_s) {
  reason_ = reason;
  Begin(Stage::kSafeSit, t_s);
}

Vec3 CasterMode::ParkPoint(int limb) const {
  Vec3 p = stroke_mid_B_m_[limb];
  p.head<2>() += config_.stroke_half_length_m * travel_dir_B_;
  p.z() = ground_z_B_m_ + config_.lift_height_m;
  return p;
}

// The body-frame velocity of a point fixed on the ground under a body with twist (v, w z).
Vec3 CasterMode::StanceVelocity(const Vec3& p_B_m, const Vec2& v_B_mps, double w_radps) const {
  return Vec3(-(v_B_mps.x() - w_radps * p_B_m.y()), -(v_B_mps.y() + w_radps * p_B_m.x()), 0.0);
}

void CasterMode::StartMove(int limb, double t_s, const Vec3& p1_B_m, const Vec3& v1_B_mps, double duration_s,
                           FootPhase phase, bool arc) {
  Foot& f = feet_[limb];
  f.p0_B_m = f.p_B_m;
  f.v0_B_mps = f.v_B_mps;
  f.p1_B_m = p1_B_m;
  f.v1_B_mps = v1_B_mps;
  f.t0_s = t_s;
  f.duration_s = duration_s;
  f.phase = phase;
  f.arc = arc;
}

// Horizontal: cubic Hermite between the ends' positions and velocities. Vertical: an arc
// over the straight line (tuck), a quarter sine up (lift-off), or a smooth step down (land).
void CasterMode::Track(Foot& f, double t_s) const {
  const double T = f.duration_s;
  const double s = Clamp((t_s - f.t0_s) / T, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const Vec2 p = h00 * f.p0_B_m.head<2>() + h10 * T * f.v0_B_mps.head<2>() + h01 * f.p1_B_m.head<2>() +
                 h11 * T * f.v1_B_mps.head<2>();
  const Vec2 v = (d00 * f.p0_B_m.head<2>() + d01 * f.p1_B_m.head<2>()) / T + d10 * f.v0_B_mps.head<2>() +
                 d11 * f.v1_B_mps.head<2>();
  const double z0 = f.p0_B_m.z(), dz = f.p1_B_m.z() - f.p0_B_m.z();
  double z, vz;
  if (f.arc) {
    z = z0 + dz * CosineRamp(s) + config_.lift_height_m * std::sin(kPi * s);
    vz = (dz * CosineRampRate(s) + config_.lift_height_m * kPi * std::cos(kPi * s)) / T;
  } else if (f.phase == FootPhase::kSwing) {
    z = z0 + dz * std::sin(0.5 * kPi * s);
    vz = dz * 0.5 * kPi * std::cos(0.5 * kPi * s) / T;
  } else {
    z = z0 + dz * (3 * s2 - 2 * s3);
    vz = dz * (6 * s - 6 * s2) / T;
  }
  if (s >= 1.0) vz = 0.0;
  f.p_B_m = Vec3(p.x(), p.y(), z);
  f.v_B_mps = Vec3(v.x(), v.y(), vz);
}

bool CasterMode::Stopped() const {
  for (const Foot& f : feet_)
    if (f.phase != FootPhase::kStance) return false;
  return v_ref_B_mps_.norm() < 1e-9 && std::abs(w_ref_radps_) < 1e-9;
}

void CasterMode::Roll(const ControlInput& in, double dt_s, bool braking) {
  const double t = in.t_s;
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  const Vec3 v_B = R_WB.transpose() * in.state->v_WB_mps;
  const Vec2 v_est_B = v_B.head<2>();
  const double w_est = in.state->w_B_radps.z();
  // The robot's centre-of-mass velocity: the body's plus the legs' momentum relative to it
  // (each leg's, m_eff times its foot's velocity; legs swinging forward slow the body, as
  // stance legs sweeping back speed it). The speed is regulated on it: the body's own speed
  // swings by 10-20 % with the strokes, the centre of mass coasts.
  Vec2 v_com_B = v_est_B;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 q = in.sensors->q_rad.segment<3>(3 * i), qd = in.sensors->qd_radps.segment<3>(3 * i);
    v_com_B += (leg_effective_mass_kg_ / params_.total_mass_kg) * (kinematics_.Jacobian(i, q) * qd).head<2>();
  }
  const VelocityCommand& cmd = in.command.velocity;
  const double vx_cmd = braking ? 0.0 : Clamp(cmd.vx_mps, -config_.max_speed_mps, config_.max_speed_mps);
  const double w_cmd = braking ? 0.0 : Clamp(cmd.yaw_rate_radps, -config_.max_yaw_rate_radps, config_.max_yaw_rate_radps);
  const bool moving = std::abs(vx_cmd) > 1e-3 || std::abs(w_cmd) > 1e-3;
  const double L = config_.stroke_half_length_m;

  int n_stance = 0;
  for (const Foot& f : feet_) n_stance += f.phase == FootPhase::kStance ? 1 : 0;
  // Holding still: a zero command at (near) rest; no foot lifts, the others come down.
  const bool hold = !moving && v_est_B.norm() <= config_.stop_speed_mps && std::abs(w_est) <= 0.05;
  // Leaving a hold: the feet that hold lift to their park points, the strokes begin from there.
  if (moving && n_stance == kNumLimbs && v_ref_B_mps_.norm() < 1e-9 && w_ref_radps_ == 0.0 && !hold_lifted_) {
    for (int i = 0; i < kNumLimbs; ++i)
      StartMove(i, t, ParkPoint(i), Vec3::Zero(), config_.tuck_time_s, FootPhase::kSwing, true);
    hold_lifted_ = true;
    n_stance = 0;
  }
  if (!moving) hold_lifted_ = false;
  if (!moving) steering_ = false;

  // The regulator: the centre of mass's speed between vx - band_low and vx + band_high. The
  // stance feet drive the body; stance legs sweep back with the ground, so the body goes
  // faster than the centre of mass by 1 / (1 - n m_eff / m).
  const double body_over_com = 1.0 / (1.0 - std::min(0.5, n_stance * leg_effective_mass_kg_ / params_.total_mass_kg));
  double vx_target = 0.0;
  // Heading: held where it is without a yaw-rate command, so the roll runs straight.
  const double yaw = YawOf(R_WB);
  // Heading: the integral of the yaw-rate command, tracked by the stance feet (which hold the
  // ground only part of the time: between strokes the body keeps its yaw rate).
  double w_target = w_cmd;
  double heading_error = 0.0;
  if (!moving) {
    yaw_des_rad_ = yaw;
  } else {
    yaw_des_rad_ = std::atan2(std::sin(yaw_des_rad_ + w_cmd * dt_s), std::cos(yaw_des_rad_ + w_cmd * dt_s));
    heading_error = std::atan2(std::sin(yaw_des_rad_ - yaw), std::cos(yaw_des_rad_ - yaw));
  }
  last_v_com_B_mps_ = v_com_B;
  if (moving) {
    if (std::abs(vx_cmd) > 1e-3) travel_dir_B_ = Vec2(vx_cmd > 0 ? 1.0 : -1.0, 0.0);
    const double sign = travel_dir_B_.x();
    vx_target = std::abs(vx_cmd) > 1e-3 ? (vx_cmd + sign * config_.band_high_mps) * body_over_com : 0.0;
    // Coasting, the legs parked, the body moves with the centre of mass: judge the speed
    // and the heading then (between strokes the body's own speed swings with the legs').
    bool coasting = true;
    for (const Foot& f : feet_) coasting &= f.phase == FootPhase::kParked;
    const bool slow = coasting && sign * v_com_B.x() < std::abs(vx_cmd) - config_.band_low_mps;
    // Steering, with hysteresis: a yaw-rate command, or a heading error above
    // steer_start_rad seen while coasting, keeps the pairs stroking until the error is below
    // steer_stop_rad (a single stroke corrects too little: each lift-off hands part of the
    // body's yaw rate to the legs, which carry most of the robot's yaw inertia).
    if (std::abs(w_cmd) > 1e-3 || (coasting && std::abs(heading_error) > config_.steer_start_rad)) steering_ = true;
    else if (std::abs(heading_error) < config_.steer_stop_rad) steering_ = false;
    const bool off_course = coasting && std::abs(v_est_B.y()) > 0.3;
    if (steering_ || slow || off_course) {
      pushing_ = true;
    } else if (n_stance > 0 && std::abs(v_ref_B_mps_.x() - vx_target) < 1e-6 && std::abs(v_ref_B_mps_.y()) < 1e-6) {
      pushing_ = false;   // reached: finish the strokes, park, coast
    }
  } else {
    pushing_ = v_est_B.norm() > config_.stop_speed_mps || std::abs(w_est) > 0.05 || v_ref_B_mps_.norm() > 0.0 ||
               w_ref_radps_ != 0.0;
  }
  // Strokes correct the heading; the last ones of a push end at the commanded yaw rate, so
  // that the coast that follows holds the heading.
  if (moving && pushing_) w_target = w_cmd + Clamp(config_.heading_gain_per_s * heading_error, -0.5, 0.5);

  // The reference twist: the estimate while no foot is down (coasting), else driven by the
  // stance feet toward the target at the acceleration limits.
  const Vec2 v_prev = v_ref_B_mps_;
  if (n_stance == 0) {
    v_ref_B_mps_ = v_est_B;
    w_ref_radps_ = w_est;
    a_ref_B_mps2_.setZero();
  } else {
    const double a = std::abs(vx_target) >= std::abs(v_ref_B_mps_.x()) && moving ? config_.accel_mps2 : config_.brake_mps2;
    if (pushing_ || !moving) {
      v_ref_B_mps_.x() = Toward(v_ref_B_mps_.x(), vx_target, a * dt_s);
      v_ref_B_mps_.y() = Toward(v_ref_B_mps_.y(), 0.0, config_.brake_mps2 * dt_s);
      w_ref_radps_ = Toward(w_ref_radps_, w_target, (steering_ ? config_.steer_yaw_accel_radps2 : config_.yaw_accel_radps2) * dt_s);
    }
    const Vec2 dv = dt_s > 0.0 ? Vec2((v_ref_B_mps_ - v_prev) / dt_s) : Vec2::Zero();
    // Body-frame acceleration of the reference: dv/dt + w x v.
    a_ref_B_mps2_ = Vec3(dv.x() - w_ref_radps_ * v_ref_B_mps_.y(), dv.y() + w_ref_radps_ * v_ref_B_mps_.x(), 0.0);
  }

  // The feet.
  double min_remaining_s = kInf;
  std::array<bool, kNumLimbs> lift{};   // a stance foot at the end of its stroke
  for (int i = 0; i < kNumLimbs; ++i) {
    Foot& f = feet_[i];
    switch (f.phase) {
      case FootPhase::kStance: {
        f.v_B_mps = StanceVelocity(f.p_B_m, v_ref_B_mps_, w_ref_radps_);
        f.p_B_m += f.v_B_mps * dt_s;
        f.p_B_m.z() = ground_z_B_m_ - config_.press_depth_m;
        const Vec2 rel = (f.p_B_m - stroke_mid_B_m_[i]).head<2>();
        const double along = rel.dot(travel_dir_B_);
        const double speed = f.v_B_mps.head<2>().norm();
        if (!hold && (along < -L || rel.norm() > L + 0.06)) {
          lift[i] = true;
        } else if (!hold) {
          min_remaining_s = std::min(min_remaining_s, (along + L) / std::max(speed, 0.1));
        }
        break;
      }
      case FootPhase::kSwing:
        Track(f, t);
        if (t - f.t0_s >= f.duration_s) {
          f.phase = FootPhase::kParked;
          f.t0_s = t;
          f.p_B_m = f.p1_B_m;
          f.v_B_mps.setZero();
        }
        break;
      case FootPhase::kTouchdown:
        // Land with the ground's speed under the foot now: the body's twist changes within
        // the touchdown (a turning body's most), and a foot landing with the old one fights it.
        f.v1_B_mps = n_stance > 0 ? StanceVelocity(f.p1_B_m, v_ref_B_mps_, w_ref_radps_)
                                  : StanceVelocity(f.p1_B_m, v_est_B, w_est);
        Track(f, t);
        if (t - f.t0_s >= f.duration_s) {
          f.phase = FootPhase::kStance;
          f.t0_s = t;
          f.p_B_m = f.p1_B_m;
        }
        break;
      case FootPhase::kParked:
        f.v_B_mps.setZero();
        break;
    }
  }

  // Touchdowns: the next diagonal pair comes down when the stance pair is about to lift (or
  // none is down); holding, every parked foot comes down.
  auto parked = [&](int k) {
    return feet_[pairs_[k][0]].phase == FootPhase::kParked && feet_[pairs_[k][1]].phase == FootPhase::kParked;
  };
  auto touch_down = [&](int limb) {
    Foot& f = feet_[limb];
    Vec3 ground = f.p_B_m;
    ground.z() = ground_z_B_m_ - config_.press_depth_m;
    const Vec3 v_td = StanceVelocity(ground, v_est_B, w_est);   // the ground's speed under the foot
    StartMove(limb, t, ground + 0.5 * config_.touchdown_time_s * v_td, v_td, config_.touchdown_time_s,
              FootPhase::kTouchdown, false);
  };
  // A diagonal pair lifts off together, when the first of its feet reaches its stroke's end:
  // the two swing point-symmetrically about the body's centre, so their swing puts no yaw
  // torque on the body (one foot's alone would).
  for (const LimbPair& pair : pairs_) {
    if (!(lift[pair[0]] || lift[pair[1]])) continue;
    for (const int i : pair)
      if (feet_[i].phase == FootPhase::kStance)
        StartMove(i, t, ParkPoint(i), Vec3::Zero(), config_.swing_time_s, FootPhase::kSwing, false);
  }
  n_stance = 0;
  for (const Foot& f : feet_) n_stance += f.phase == FootPhase::kStance ? 1 : 0;
  if (hold) {
    for (int i = 0; i < kNumLimbs; ++i)
      if (feet_[i].phase == FootPhase::kParked) touch_down(i);
  } else if (!moving && pushing_) {
    // Braking: every pair that is ready comes down, the more feet brake the better.
    for (int k = 0; k < 2; ++k) {
      if (!parked(k)) continue;
      touch_down(pairs_[k][0]);
      touch_down(pairs_[k][1]);
    }
  } else if (pushing_ && (min_remaining_s <= config_.touchdown_time_s || n_stance == 0)) {
    bool touching = false;
    for (const Foot& f : feet_) touching |= f.phase == FootPhase::kTouchdown;
    if (!touching) {
      int k = parked(next_pair_) ? next_pair_ : (parked(1 - next_pair_) && n_stance == 0 ? 1 - next_pair_ : -1);
      if (k >= 0) {
        touch_down(pairs_[k][0]);
        touch_down(pairs_[k][1]);
        next_pair_ = 1 - k;
      }
    }
  }
}

ControlStatus CasterMode::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  const double t = in.t_s;
  const double dt = Clamp(t - t_prev_s_, 0.0, 0.02);
  t_prev_s_ = t;
  const BodyState& x = *in.state;
  const bool finite_in = std::isfinite(t) && x.p_WB_m.allFinite() && x.v_WB_mps.allFinite() &&
                         x.w_B_radps.allFinite() && x.q_WB.coeffs().allFinite() && in.sensors->q_rad.allFinite() &&
                         std::isfinite(in.command.velocity.vx_mps) && std::isfinite(in.command.velocity.yaw_rate_radps);
  if (!finite_in && stage_ != Stage::kSafeSit) Fail("non-finite input: damping sit", t);
  if (stage_ == Stage::kSafeSit) {
    WriteDamping(out);
    ReportSupport(t);
    return ControlStatus::kSafeStand;
  }

  const double weight_n = params_.total_mass_kg * kGravity;
  std::array<double, kNumLimbs> down{};   // vertical force each leg puts on the ground, N
  Vec3 accel_ff = Vec3::Zero();
  const double elapsed = t - stage_t0_s_;
  switch (stage_) {
    case Stage::kSit: {
      // D 2.1 "lowers itself onto four caster wheels": the feet stay, the body comes down,
      // carried by them until 1-2 cm above the casters, then set down on them.
      const double s = elapsed / config_.sit_time_s;
      const double c = CosineRamp(s), cd = CosineRampRate(s) / config_.sit_time_s;
      const double carry = s < 0.85 ? 1.0 : std::max(0.0, (1.0 - s) / 0.15);
      for (int i = 0; i < kNumLimbs; ++i) {
        const double z1 = ground_z_B_m_ - config_.press_depth_m;
        feet_[i].p_B_m = Vec3(start_B_m_[i].x(), start_B_m_[i].y(), start_B_m_[i].z() + c * (z1 - start_B_m_[i].z()));
        feet_[i].v_B_mps = Vec3(0, 0, cd * (z1 - start_B_m_[i].z()));
        down[i] = carry * weight_n / kNumLimbs;
      }
      if (s >= 1.0) Begin(Stage::kSitSettle, t);
      break;
    }
    case Stage::kSitSettle:
      for (Foot& f : feet_) f.v_B_mps.setZero();
      if (elapsed >= config_.settle_s) {
        if (x.p_WB_m.z() > caster_height_m_ + 0.04) {
          failed_on_entry_ = true;
          reason_ = "did not come down onto the casters";
          Begin(Stage::kRise, t);
          start_height_m_ = x.p_WB_m.z();
          break;
        }
        for (int i = 0; i < kNumLimbs; ++i)
          StartMove(i, t, ParkPoint(i), Vec3::Zero(), config_.tuck_time_s, FootPhase::kSwing, true);
        Begin(Stage::kTuck, t);
      }
      break;
    case Stage::kTuck:
      for (Foot& f : feet_) Track(f, t);
      if (elapsed >= config_.tuck_time_s) {
        for (Foot& f : feet_) {
          f.phase = FootPhase::kParked;
          f.t0_s = t;
          f.p_B_m = f.p1_B_m;
          f.v_B_mps.setZero();
        }
        v_ref_B_mps_.setZero();
        w_ref_radps_ = 0.0;
        Begin(Stage::kRoll, t);
        if (exit_requested_) {
          Begin(Stage::kBrake, t);
          brake_t0_s_ = t;
        }
      }
      break;
    case Stage::kRoll:
    case Stage::kBrake: {
      const bool braking = stage_ == Stage::kBrake;
      // Leaving the mode with a pick under way: the pick ends first, the box set down and the
      // faced limb back down (ManipTaskDesk::Abort); the brake waits for it.
      if (braking && desk_.active()) {
        desk_.Abort(in, "aborted: the mode was left during the pick (the box set down and released, the legs back down)");
        brake_t0_s_ = t;
      }
      // At rest on the casters: no roll or turn commanded and stopped. The estimator takes the
      // body as still then (SupportState::body_still: the gyro reads its bias).
      still_ = !braking && v_ref_B_mps_.norm() < 1e-9 && std::abs(w_ref_radps_) < 1e-9 &&
               x.v_WB_mps.head<2>().norm() < config_.stop_speed_mps;
      // A task is taken at rest once the feet hold the body (after the sit they come down and
      // the body settles first): a request that arrives before waits; one while a roll or a turn
      // is commanded (the user's command) is refused.
      bool feet_down = true;
      for (const Foot& f : feet_) feet_down = feet_down && f.phase == FootPhase::kStance;
      const VelocityCommand& cmd = in.command.velocity;
      const bool commanded = std::abs(cmd.vx_mps) > 1e-3 || std::abs(cmd.vy_mps) > 1e-3 || std::abs(cmd.yaw_rate_radps) > 1e-3;
      if (!braking && (commanded || (still_ && feet_down) || desk_.active())) desk_.Take(in, still_);
      if (desk_.active() || manip_busy_) {
        // A pick under way (D 5.3): the manipulation pair is the desk's, the other feet hold
        // where they are; back in stance where the pair left the ground once it is done.
        for (const int limb : desk_.busy_limbs()) {
          Foot& f = feet_[limb];
          if (desk_.active()) {
            f.phase = FootPhase::kParked;
            manip_busy_ = true;
          } else {
            f = Foot{};
            f.t0_s = t;
            f.p_B_m = kinematics_.FootPosition(limb, in.sensors->q_rad.segment<3>(3 * limb));
            f.p_B_m.z() = ground_z_B_m_ - config_.press_depth_m;
          }
          f.v_B_mps.setZero();
        }
        if (!desk_.active()) manip_busy_ = false;
        // The faced limb while the lift folds it out of the box's way: off the ground, the
        // desk's; the opposite foot then stays down but hardly presses (pressed alone it tipped
        // the body forward over the front casters: 50 N at 0.5 m against ~3 N m of margin), so
        // the estimate keeps a contact. Both back in stance where they are after.
        if (const ManipulationTools* tools = params_.tools(); tools != nullptr && tools->faced_limb >= 0) {
          const LimbPair& pair = params_.roles.manipulation;
          for (int limb = 0; limb < kNumLimbs; ++limb) {
            if (limb == pair[0] || limb == pair[1]) continue;   // the faced limb and the opposite
            Foot& f = feet_[limb];
            if (desk_.faced_limb_busy()) {
              f.v_B_mps.setZero();
              if (limb == tools->faced_limb) {
                f.phase = FootPhase::kParked;
              } else {
                f.p_B_m.z() = ground_z_B_m_;   // on the ground, not into it: a light press below
              }
            } else if (faced_busy_) {
              f = Foot{};
              f.t0_s = t;
              f.p_B_m = kinematics_.FootPosition(limb, in.sensors->q_rad.segment<3>(3 * limb));
              f.p_B_m.z() = ground_z_B_m_ - config_.press_depth_m;
            }
          }
          faced_busy_ = desk_.faced_limb_busy();
        }
      } else {
        Roll(in, dt, braking);
      }
      int n_stance = 0;
      for (const Foot& f : feet_) n_stance += f.phase == FootPhase::kStance ? 1 : 0;
      const bool stopping = braking || (std::abs(in.command.velocity.vx_mps) < 1e-3 && std::abs(in.command.velocity.yaw_rate_radps) < 1e-3);
      const double press = stopping ? config_.brake_press_force_n : config_.press_force_n;
      // The feet press, the casters keep at least 40 % of the weight: four feet down (a hold,
      // a brake) press less each.
      const double capped = n_stance > 0 ? std::min(press, 0.6 * weight_n / n_stance) : 0.0;
      for (int i = 0; i < kNumLimbs; ++i) down[i] = feet_[i].phase == FootPhase::kStance ? capped : 0.0;
      if (faced_busy_)
        for (int i = 0; i < kNumLimbs; ++i) down[i] = std::min(down[i], config_.fold_press_force_n);
      if (n_stance > 0) accel_ff = a_ref_B_mps2_ * (params_.total_mass_kg / n_stance);
      if (braking && Stopped() && !desk_.active()) {
        for (int i = 0; i < kNumLimbs; ++i) {
          Vec3 target = omni_B_m_[i];
          target.z() = ground_z_B_m_ - config_.press_depth_m;
          StartMove(i, t, target, Vec3::Zero(), config_.tuck_time_s, FootPhase::kSwing, true);
        }
        Begin(Stage::kUntuck, t);
      } else if (braking && t - brake_t0_s_ > config_.stop_timeout_s) {
        Fail("could not brake to a stop on the casters", t);
        WriteDamping(out);
        ReportSupport(t);
        return ControlStatus::kSafeStand;
      }
      break;
    }
    case Stage::kUntuck:
      for (Foot& f : feet_) Track(f, t);
      if (elapsed >= config_.tuck_time_s) {
        for (int i = 0; i < kNumLimbs; ++i) {
          feet_[i].phase = FootPhase::kStance;
          feet_[i].t0_s = t;
          feet_[i].p_B_m = feet_[i].p1_B_m;
          start_B_m_[i] = feet_[i].p1_B_m;
        }
        start_height_m_ = x.p_WB_m.z();
        Begin(Stage::kRise, t);
      }
      break;
    case Stage::kRise: {
      // Back to omni's stance (the hub, D 2.1): the weight taken onto the feet within the
      // first tenth of the rise, then the body lifted along a cosine.
      const double s = elapsed / config_.rise_time_s;
      const double c = CosineRamp(s), cd = CosineRampRate(s) / config_.rise_time_s;
      const double carry = std::min(1.0, s / 0.1);
      for (int i = 0; i < kNumLimbs; ++i) {
        const Vec3 p1 = omni_B_m_[i];
        feet_[i].p_B_m = Vec3(p1.x(), p1.y(), start_B_m_[i].z() + c * (p1.z() - start_B_m_[i].z()));
        feet_[i].v_B_mps = Vec3(0, 0, cd * (p1.z() - start_B_m_[i].z()));
        feet_[i].phase = FootPhase::kStance;
        down[i] = carry * weight_n / kNumLimbs;
      }
      if (s >= 1.0) Begin(Stage::kRiseSettle, t);
      break;
    }
    case Stage::kRiseSettle:
    case Stage::kDone:
    case Stage::kFailed:
      for (int i = 0; i < kNumLimbs; ++i) {
        feet_[i].p_B_m = omni_B_m_[i];
        feet_[i].v_B_mps.setZero();
        feet_[i].phase = FootPhase::kStance;
        down[i] = weight_n / kNumLimbs;
      }
      if (stage_ == Stage::kRiseSettle && elapsed >= config_.settle_s) {
        // The height the legs hold the body at, from the joint angles and the tilt: not the
        // estimate's z, which has drifted while rolling (no foot anchored the filter).
        double legs_height_m = 0.0;
        for (int i = 0; i < kNumLimbs; ++i)
          legs_height_m -= (x.q_WB * kinematics_.FootPosition(i, in.sensors->q_rad.segment<3>(3 * i))).z();
        legs_height_m = legs_height_m / kNumLimbs + params_.foot_radius_m;
        if (legs_height_m < config_.rise_min_height_fraction * omni_height_m_) {
          Fail("the rise did not lift the body to omni's height: damping sit", t);
          WriteDamping(out);
          ReportSupport(t);
          return ControlStatus::kSafeStand;
        }
        Begin(failed_on_entry_ ? Stage::kFailed : Stage::kDone, t);
      }
      break;
    case Stage::kSafeSit:
      break;
  }
  WriteLimbs(in, down, accel_ff, out);
  if (desk_.active()) desk_.Step(in, out);
  out.magnet_on = out.magnet_on || desk_.holding();   // a picked package stays latched (D 6.1)
  ReportSupport(t);
  bool finite = true;
  for (int i = 0; i < kNumLimbs; ++i) {
    finite = finite && out.q_des_rad.segment<3>(3 * i).allFinite() && out.qd_des_radps.segment<3>(3 * i).allFinite() &&
             out.tau_ff_nm.segment<3>(3 * i).allFinite();
  }
  if (!finite) {
    Fail("non-finite command: damping sit", t);
    WriteDamping(out);
    return ControlStatus::kSafeStand;
  }
  // The reference for logs: the body where it is, moving with the reference twist.
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  reference_.p_WB_m = x.p_WB_m;
  reference_.rpy_rad = Vec3(0, 0, YawOf(R_WB));
  reference_.v_WB_mps = R_WB * Vec3(v_ref_B_mps_.x(), v_ref_B_mps_.y(), 0.0);
  reference_.w_B_radps = Vec3(0, 0, w_ref_radps_);
  for (int i = 0; i < kNumLimbs; ++i) reference_.contact[i] = feet_[i].phase == FootPhase::kStance;
  return ControlStatus::kRunning;
}

void CasterMode::WriteLimbs(const ControlInput& in, const std::array<double, kNumLimbs>& down_force_n,
                            const Vec3& accel_ff_B_mps2, hal::JointCommand& out) {
  const hal::SensorFrame& s = *in.sensors;
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  const Vec3 g_B = GravityInBody(R_WB);
  out.mode = hal::CommandMode::kPositionPd;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Foot& f = feet_[i];
    const Vec3 q = s.q_rad.segment<3>(3 * i);
    Vec3 q_des;
    kinematics_.InverseKinematics(i, f.p_B_m, &q_des);   // clamped and finite when out of reach
    const Mat3 J = kinematics_.Jacobian(i, q);
    Vec3 qd_des = Vec3::Zero();
    if (std::abs(J.determinant()) > 1e-6) qd_des = J.inverse() * f.v_B_mps;
    // The force the leg puts on the ground: down, and (stance) its share of the body's
    // reference acceleration, pushed backward.
    Vec3 f_leg_B = R_WB.transpose() * Vec3(0, 0, -down_force_n[i]);
    if (f.phase == FootPhase::kStance) f_leg_B -= accel_ff_B_mps2;
    out.q_des_rad.segment<3>(3 * i) = q_des;
    out.qd_des_radps.segment<3>(3 * i) = qd_des;
    out.tau_ff_nm.segment<3>(3 * i) = dynamics_.Gravity(i, q, g_B, s.wing_rad[i]) + J.transpose() * f_leg_B;
    out.kp_nm_per_rad.segment<3>(3 * i).setConstant(config_.kp_nm_per_rad);
    out.kd_nms_per_rad.segment<3>(3 * i).setConstant(config_.kd_nms_per_rad);
    out.wing_des_rad[i] = 0.0;
  }
}

void CasterMode::WriteDamping(hal::JointCommand& out) const {
  out.mode = hal::CommandMode::kPositionPd;
  out.tau_ff_nm.setZero();
  out.qd_des_radps.setZero();
  out.kp_nm_per_rad.setZero();
  out.kd_nms_per_rad.setConstant(config_.damping_kd_nms_per_rad);
  // q_des is ignored at kp = 0; keep it finite.
  for (int i = 0; i < kNumJoints; ++i)
    if (!std::isfinite(out.q_des_rad[i])) out.q_des_rad[i] = 0.0;
  out.wing_des_rad.fill(0.0);
}

void CasterMode::ReportSupport(double t_s) {
  if (context_.support == nullptr) return;
  SupportState& m = context_.support->Loan();
  for (int i = 0; i < kNumLimbs; ++i) m.stance_owned[i] = feet_[i].phase == FootPhase::kStance && stage_ != Stage::kSafeSit;
  m.ground = GroundPlaneEstimate{};
  // Still for the estimator once at rest and the pads not moving a box, for still_settle_s.
  const bool resting = still_ && stage_ == Stage::kRoll && !desk_.moving_box();
  if (resting && !resting_) resting_since_s_ = t_s;
  resting_ = resting;
  m.body_still = resting && t_s - resting_since_s_ >= config_.still_settle_s;
  // Parked: at rest on the casters, also while the pads move a box (the body turns on its
  // casters then, by -0.18 rad over pick_box4's lift, but does not travel: 3 cm over 10 s).
  m.body_parked = still_ && stage_ == Stage::kRoll;
  context_.support->Publish(t_s);
}

}  // namespace alphred
