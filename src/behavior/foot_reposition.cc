#include "behavior/foot_reposition.h"

#include <algorithm>
#include <cmath>

#include "core/ramp.h"
#include "core/so3.h"

namespace alphred {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kUnloadFraction = 0.4;   // of the lift phase: unload first, then rise

Vec2 Lerp(const Vec2& a, const Vec2& b, double s) { return a + s * (b - a); }

}  // namespace

FootReposition::FootReposition(const RobotModel& model, const FootRepositionConfig& config)
    : model_(model), kinematics_(model.kinematics()), dynamics_(model), config_(config) {}

std::array<double, kNumLimbs> FootReposition::LoadShares(const std::array<Vec2, kNumLimbs>& feet_xy,
                                                         const std::array<bool, kNumLimbs>& use,
                                                         const Vec2& com_xy, double weight_n) {
  // Force and moment balance about the CoM for vertical forces: A f = b with rows
  // sum f_i = W, sum f_i (x_i - x_c) = 0, sum f_i (y_i - y_c) = 0; least norm f = A^T (A A^T)^-1 b.
  Eigen::Matrix<double, 3, kNumLimbs> A = Eigen::Matrix<double, 3, kNumLimbs>::Zero();
  int n = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!use[i]) continue;
    A.col(i) << 1.0, feet_xy[i].x() - com_xy.x(), feet_xy[i].y() - com_xy.y();
    ++n;
  }
  std::array<double, kNumLimbs> f{};
  if (n == 0) return f;
  const Vec3 b(weight_n, 0.0, 0.0);
  const Mat3 AAt = A * A.transpose();
  Vec4 x = Vec4::Zero();
  if (n >= 3 && std::abs(AAt.determinant()) > 1e-12) {
    x = A.transpose() * AAt.ldlt().solve(b);
  } else {
    for (int i = 0; i < kNumLimbs; ++i) x[i] = use[i] ? weight_n / n : 0.0;   // degenerate: equal shares
  }
  // Outside the support the balance needs a pull: clamp to pushes and keep the total.
  double sum = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    f[i] = use[i] ? std::max(0.0, x[i]) : 0.0;
    sum += f[i];
  }
  if (sum > 0.0)
    for (double& fi : f) fi *= weight_n / sum;
  return f;
}

bool FootReposition::ShiftTarget(const std::array<Vec2, 3>& tri, const Vec2& from, double margin_m, Vec2* out) {
  SupportPoints pts;
  for (const Vec2& p : tri) pts.Add(p);
  // Incentre: vertices weighted by the lengths of the opposite sides; the point of largest margin.
  const double a = (tri[1] - tri[2]).norm(), b = (tri[2] - tri[0]).norm(), c = (tri[0] - tri[1]).norm();
  const double perimeter = a + b + c;
  const Vec2 incentre = perimeter > 0.0 ? Vec2((a * tri[0] + b * tri[1] + c * tri[2]) / perimeter) : tri[0];
  if (SupportMargin(pts, from) >= margin_m) {
    *out = from;
    return true;
  }
  if (SupportMargin(pts, incentre) < margin_m) {
    *out = incentre;
    return false;
  }
  // The margin is concave along the segment: bisect for its first crossing of margin_m.
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (SupportMargin(pts, Lerp(from, incentre, mid)) >= margin_m ? hi : lo) = mid;
  }
  *out = Lerp(from, incentre, hi);
  return true;
}

Vec3 FootReposition::FootInS(int i, const Vec3& q, const Vec3& p_WB, const Mat3& R_WB) const {
  return R_WS_.transpose() * (p_WB + R_WB * kinematics_.FootPosition(i, q) - o_W_m_);
}

RepositionFrame FootReposition::Frame(const ControlInput& in, const ModePose& target) const {
  RepositionFrame f;
  const BodyState& x = *in.state;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  f.yaw_rad = YawOf(R_WB);
  const Mat3 R_WS = RotationFromRollPitchYaw(0.0, 0.0, f.yaw_rad);
  int n_stance = 0;
  double z_sum = 0.0;
  std::array<Vec3, kNumLimbs> p_WF{};
  for (int i = 0; i < kNumLimbs; ++i) {
    p_WF[i] = x.p_WB_m + R_WB * kinematics_.FootPosition(i, in.sensors->q_rad.segment<3>(3 * i));
    f.stance[i] = in.contacts->contact[i];
    if (f.stance[i]) {
      ++n_stance;
      z_sum += p_WF[i].z();
    }
  }
  f.o_W_m = Vec3(x.p_WB_m.x(), x.p_WB_m.y(), n_stance > 0 ? z_sum / n_stance : x.p_WB_m.z() - target.base_height_m);
  for (int i = 0; i < kNumLimbs; ++i) f.foot_S_m[i] = R_WS.transpose() * (p_WF[i] - f.o_W_m);
  f.height_start_m = x.p_WB_m.z() - f.o_W_m.z();
  // The target's body height above its feet' centres.
  int n_target = 0;
  double depth = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!target.stance[i]) continue;
    depth -= target.foot_pos_B_m[i].z();
    ++n_target;
  }
  f.height_target_m = n_target > 0 ? depth / n_target : f.height_start_m;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3& p = target.foot_pos_B_m[i];
    f.target_stance[i] = target.stance[i];
    f.target_S_m[i] = Vec3(p.x(), p.y(), target.stance[i] ? 0.0 : f.height_target_m + p.z());
    const bool there = (f.foot_S_m[i] - f.target_S_m[i]).head<2>().norm() < config_.skip_distance_m;
    f.done[i] = there && f.stance[i] == f.target_stance[i];
  }
  return f;
}

void FootReposition::Start(const ControlInput& in, const ModePose& target) {
  const RepositionFrame f = Frame(in, target);
  yaw0_rad_ = f.yaw_rad;
  R_WS_ = RotationFromRollPitchYaw(0.0, 0.0, yaw0_rad_);
  status_ = RepositionStatus::kRunning;
  reason_ = "";
  recovered_ = false;
  recovering_ = false;
  margin_m_ = min_margin_m_ = std::numeric_limits<double>::quiet_NaN();
  int n_stance = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    stance_[i] = f.stance[i];
    lost_s_[i] = 0.0;
    n_stance += stance_[i] ? 1 : 0;
  }
  o_W_m_ = f.o_W_m;
  foot_S_m_ = f.foot_S_m;
  c_S_m_ = Vec2::Zero();
  h_S_m_ = f.height_start_m;
  height_start_m_ = h_S_m_;
  height_target_m_ = f.height_target_m;
  target_S_m_ = f.target_S_m;
  target_stance_ = f.target_stance;
  done_ = f.done;
  t_last_s_ = in.t_s;
  t_lift_s_ = in.t_s;
  share_ = 1.0;
  foot_ = -1;
  if (n_stance < 3) {
    Fail("fewer than three feet on the ground at the start", in.t_s);
    return;
  }
  NextStep(in.t_s);
}

int FootReposition::NextFoot(const std::array<bool, kNumLimbs>& done, const std::array<bool, kNumLimbs>& stance,
                             const std::array<bool, kNumLimbs>& target_stance) {
  int next = -1;
  for (int pass = 0; pass < 3 && next < 0; ++pass) {
    for (int i = 0; i < kNumLimbs && next < 0; ++i) {
      if (done[i]) continue;
      const bool up = !stance[i];
      if ((pass == 0 && up) || (pass == 1 && !up && target_stance[i]) || (pass == 2 && !up && !target_stance[i]))
        next = i;
    }
  }
  return next;
}

double FootReposition::LiftMargin(const std::array<Vec2, 3>& tri) const {
  const double sides = (tri[0] - tri[1]).norm() + (tri[1] - tri[2]).norm() + (tri[2] - tri[0]).norm();
  const Vec2 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
  const double inradius = sides > 0.0 ? std::abs(e1.x() * e2.y() - e1.y() * e2.x()) / sides : 0.0;
  return std::max(config_.margin_m, config_.inradius_fraction * inradius);
}

int FootReposition::OtherFeet(const std::array<Vec3, kNumLimbs>& feet_S, const std::array<bool, kNumLimbs>& stance,
                              int foot, std::array<Vec2, 3>* tri) {
  int n = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (i == foot || !stance[i]) continue;
    if (n < 3) (*tri)[n] = feet_S[i].head<2>();
    ++n;
  }
  return n;
}

bool FootReposition::CentreTarget(const std::array<Vec3, kNumLimbs>& feet_S, const std::array<bool, kNumLimbs>& stance,
                                  Vec2* c_S) const {
  std::array<Vec2, 3> tri;
  const int n = OtherFeet(feet_S, stance, -1, &tri);
  Vec2 mean = Vec2::Zero();
  for (int i = 0; i < kNumLimbs; ++i)
    if (stance[i]) mean += feet_S[i].head<2>();
  if (n > 0) *c_S = Vec2(mean / n);
  return n != 3 || ShiftTarget(tri, *c_S, config_.margin_m, c_S);
}

int FootReposition::Preview(const RepositionFrame& frame, std::array<RepositionStop, kMaxRepositionStops>* out) const {
  std::array<Vec3, kNumLimbs> feet = frame.foot_S_m;
  std::array<bool, kNumLimbs> stance = frame.stance, done = frame.done;
  Vec2 c = Vec2::Zero();
  int n_out = 0;
  auto stop = [&](double h) {
    RepositionStop& s = (*out)[n_out++];
    s.c_S_m = c;
    s.h_S_m = h;
    s.feet_S_m = feet;
    s.stance = stance;
  };
  for (int step = 0; step < kNumLimbs; ++step) {
    const int next = NextFoot(done, stance, frame.target_stance);
    if (next < 0) break;
    std::array<Vec2, 3> tri;
    const int n = OtherFeet(feet, stance, next, &tri);
    if (n == 3) {
      if (!ShiftTarget(tri, c, LiftMargin(tri), &c)) return 0;
    } else if (stance[next]) {
      return 0;   // a step would leave fewer than three feet down
    }
    stop(frame.height_start_m);
    feet[next] = frame.target_S_m[next];
    stance[next] = frame.target_stance[next];
    done[next] = true;
    stop(frame.height_start_m);
  }
  if (!CentreTarget(feet, stance, &c)) return 0;
  stop(frame.height_target_m);
  return n_out;
}

void FootReposition::NextStep(double t_s) {
  t_phase_s_ = t_s;
  c_from_S_m_ = c_S_m_;
  share_ = 1.0;
  const int next = NextFoot(done_, stance_, target_stance_);
  foot_ = next;
  if (next < 0) {   // every foot stepped: centre over the new stance
    c_to_S_m_ = c_S_m_;
    if (!CentreTarget(foot_S_m_, stance_, &c_to_S_m_)) {
      Fail("the three-foot stance is too small for the support margin", t_s);
      return;
    }
    h_from_m_ = h_S_m_;
    phase_ = Phase::kCentre;
    return;
  }
  std::array<Vec2, 3> tri;
  const int n = OtherFeet(foot_S_m_, stance_, next, &tri);
  airborne_ = !stance_[next];
  if (airborne_) {   // already up: over to the target and down, the CoM first over the other three
    swing_from_S_m_ = foot_S_m_[next];
    swing_S_m_ = foot_S_m_[next];
    step_origin_S_m_ = Vec3(foot_S_m_[next].x(), foot_S_m_[next].y(), 0.0);
    share_ = 0.0;
    t_lift_s_ = t_s;
    if (n != 3) {
      phase_ = Phase::kMove;
      return;
    }
  } else if (n != 3) {
    Fail("a step would leave fewer than three feet on the ground", t_s);
    return;
  }
  if (!ShiftTarget(tri, c_S_m_, LiftMargin(tri), &c_to_S_m_)) {
    Fail("the support triangle is too small for the margin", t_s);
    return;
  }
  phase_ = Phase::kShift;
}

void FootReposition::Fail(const char* why, double t_s) {
  if (recovering_) {   // a failure while recovering: hold where it is
    phase_ = Phase::kDone;
    foot_ = -1;
    return;
  }
  status_ = RepositionStatus::kFailed;
  reason_ = why;
  recovering_ = true;
  // Recovery: the stepping foot back where it stood, any other foot that is up straight down,
  // then the body centres.
  for (int i = 0; i < kNumLimbs; ++i) {
    target_stance_[i] = true;
    done_[i] = stance_[i];
    if (!stance_[i]) target_S_m_[i] = Vec3(foot_S_m_[i].x(), foot_S_m_[i].y(), 0.0);
  }
  if (foot_ >= 0 && !stance_[foot_] && (phase_ == Phase::kLift || phase_ == Phase::kMove || phase_ == Phase::kPlace)) {
    // The stepping foot: from where it is now back onto the ground it came from.
    target_S_m_[foot_] = Vec3(step_origin_S_m_.x(), step_origin_S_m_.y(), 0.0);
    foot_S_m_[foot_] = swing_S_m_;
  } else if (foot_ >= 0 && phase_ == Phase::kLift) {
    stance_[foot_] = true;   // it had not left yet: it stands
    done_[foot_] = true;
  }
  NextStep(t_s);
}

RepositionStatus FootReposition::Update(const ControlInput& in, hal::JointCommand& out) {
  const hal::SensorFrame& s = *in.sensors;
  const BodyState& x = *in.state;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  const double t = in.t_s;
  const double dt = std::max(0.0, t - t_last_s_);
  t_last_s_ = t;

  // Measurements: feet in S, the margin over the feet that hold the body.
  std::array<Vec3, kNumLimbs> q{}, fs{};
  for (int i = 0; i < kNumLimbs; ++i) {
    q[i] = s.q_rad.segment<3>(3 * i);
    fs[i] = FootInS(i, q[i], x.p_WB_m, R_WB);
  }
  const Vec2 com_S = (R_WS_.transpose() * (x.p_WB_m - o_W_m_)).head<2>();
  SupportPoints support;
  for (int i = 0; i < kNumLimbs; ++i)
    if (stance_[i] && !(i == foot_ && phase_ == Phase::kLift)) support.Add(fs[i].head<2>());
  margin_m_ = SupportMargin(support, com_S);
  if (std::isnan(min_margin_m_) || margin_m_ < min_margin_m_) min_margin_m_ = margin_m_;

  const bool foot_up = foot_ >= 0 && (phase_ == Phase::kLift || phase_ == Phase::kMove || phase_ == Phase::kPlace);
  // The checks guard the planned steps; a recovery puts its feet down whatever it meets.
  if (status_ == RepositionStatus::kRunning && !recovering_) {
    const Vec3 rpy = RollPitchYaw(R_WB);
    if (std::abs(rpy.x()) > config_.max_tilt_rad || std::abs(rpy.y()) > config_.max_tilt_rad)
      Fail("the body tilted beyond max_tilt_rad", t);
    else if (foot_up && share_ < 1.0 && margin_m_ < config_.min_margin_m)
      Fail("the CoM left the support triangle", t);
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    // A lightly loaded foot may read open; it is lost only when it has also moved.
    const bool down = in.contacts->contact[i] || in.contacts->switch_closed[i];
    const Vec3 moved = fs[i] - foot_S_m_[i];
    const bool off = moved.z() > config_.lift_off_m || moved.head<2>().norm() > config_.slip_m;
    lost_s_[i] = stance_[i] && !down && off ? lost_s_[i] + dt : 0.0;
    if (status_ == RepositionStatus::kRunning && foot_up && i != foot_ && lost_s_[i] > config_.contact_loss_s)
      Fail("a stance foot lost the ground", t);
  }

  // Phases.
  const double since = t - t_phase_s_;
  switch (phase_) {
    case Phase::kShift: {
      c_S_m_ = Lerp(c_from_S_m_, c_to_S_m_, CosineRamp(since / config_.shift_s));
      if (since < config_.shift_s) break;
      // The measured CoM must be inside the triangle of the other three before the lift.
      SupportPoints tri;
      for (int i = 0; i < kNumLimbs; ++i)
        if (stance_[i] && i != foot_) tri.Add(fs[i].head<2>());
      if (airborne_) {   // up already: no lift
        phase_ = Phase::kMove;
        t_phase_s_ = t;
        t_lift_s_ = t;
        swing_from_S_m_ = swing_S_m_;
      } else if (SupportMargin(tri, com_S) >= 0.5 * config_.margin_m) {
        phase_ = Phase::kLift;
        t_phase_s_ = t;
        t_lift_s_ = t;
        swing_S_m_ = foot_S_m_[foot_];
        step_origin_S_m_ = foot_S_m_[foot_];
      } else if (since > config_.shift_s + config_.max_shift_wait_s) {
        Fail("the CoM did not reach the support triangle", t);
      }
      break;
    }
    case Phase::kLift: {
      const double u = since / config_.lift_s;
      share_ = 1.0 - CosineRamp(u / kUnloadFraction);
      if (u >= kUnloadFraction) stance_[foot_] = false;
      swing_S_m_ = foot_S_m_[foot_];
      swing_S_m_.z() += config_.step_height_m * CosineRamp((u - kUnloadFraction) / (1.0 - kUnloadFraction));
      if (u >= 1.0) {
        stance_[foot_] = false;
        share_ = 0.0;
        swing_from_S_m_ = swing_S_m_;
        phase_ = Phase::kMove;
        t_phase_s_ = t;
      }
      break;
    }
    case Phase::kMove: {
      const double r = CosineRamp(since / config_.move_s);
      const Vec3& to = target_S_m_[foot_];
      const double z_to = target_stance_[foot_] ? config_.step_height_m : to.z();
      swing_S_m_ << Lerp(swing_from_S_m_.head<2>(), to.head<2>(), r), swing_from_S_m_.z() + r * (z_to - swing_from_S_m_.z());
      if (since < config_.move_s) break;
      if (!target_stance_[foot_]) {   // a free foot: held where it is
        foot_S_m_[foot_] = swing_S_m_;
        done_[foot_] = true;
        NextStep(t);
      } else {
        place_z_S_m_ = swing_S_m_.z();
        phase_ = Phase::kPlace;
        t_phase_s_ = t;
      }
      break;
    }
    case Phase::kPlace: {
      place_z_S_m_ -= config_.place_speed_mps * dt;
      swing_S_m_.z() = place_z_S_m_;
      const bool down = in.contacts->contact[foot_] || in.contacts->switch_closed[foot_];
      if (down && place_z_S_m_ < 0.5 * config_.step_height_m) {
        foot_S_m_[foot_] = fs[foot_];
        stance_[foot_] = true;
        share_ = 0.0;
        phase_ = Phase::kLoad;
        t_phase_s_ = t;
      } else if (place_z_S_m_ < -config_.max_place_depth_m * (recovering_ ? 2.0 : 1.0)) {
        Fail("the foot found no ground", t);
      }
      break;
    }
    case Phase::kLoad: {
      share_ = CosineRamp(since / config_.load_s);
      if (since >= config_.load_s) {
        done_[foot_] = true;
        NextStep(t);
      }
      break;
    }
    case Phase::kCentre: {
      const double r = CosineRamp(since / config_.centre_s);
      c_S_m_ = Lerp(c_from_S_m_, c_to_S_m_, r);
      h_S_m_ = h_from_m_ + r * ((recovering_ ? h_from_m_ : height_target_m_) - h_from_m_);
      if (since >= config_.centre_s) {
        phase_ = Phase::kDone;
        foot_ = -1;
        if (recovering_) recovered_ = true;
        else status_ = RepositionStatus::kDone;
      }
      break;
    }
    case Phase::kDone: break;
  }

  // Loads: the stepping foot's share blends its four-foot load into the others'.
  std::array<Vec2, kNumLimbs> xy{};
  for (int i = 0; i < kNumLimbs; ++i) xy[i] = foot_S_m_[i].head<2>();
  std::array<bool, kNumLimbs> with = stance_, without = stance_;
  const bool blending = foot_ >= 0 && (phase_ == Phase::kLift || phase_ == Phase::kLoad);
  if (blending) {
    with[foot_] = true;
    without[foot_] = false;
  }
  const double weight_n = model_.total_mass_kg * kGravity;
  const std::array<double, kNumLimbs> f_with = LoadShares(xy, with, c_S_m_, weight_n);
  const std::array<double, kNumLimbs> f_without = blending ? LoadShares(xy, without, c_S_m_, weight_n) : f_with;
  const double w = blending ? share_ : 1.0;

  const Vec3 g_B = GravityInBody(R_WB);
  const Vec3 body_S(c_S_m_.x(), c_S_m_.y(), h_S_m_);
  out.mode = hal::CommandMode::kPositionPd;
  out.qd_des_radps.setZero();
  for (int i = 0; i < kNumLimbs; ++i) {
    const bool stepping = foot_ >= 0 && i == foot_ && phase_ != Phase::kLoad && phase_ != Phase::kShift && phase_ != Phase::kCentre;
    const Vec3 p_S = stepping ? swing_S_m_ : foot_S_m_[i];
    // A level body with the start's heading: body axes are S's.
    const Vec3 p_BF = p_S - body_S;
    Vec3 q_des;
    kinematics_.InverseKinematics(i, p_BF, &q_des);   // limited targets come back clamped, finite
    const double f_i = w * f_with[i] + (1.0 - w) * f_without[i];
    Vec3 tau = dynamics_.Gravity(i, q[i], g_B, s.wing_rad[i]);
    tau += kinematics_.Jacobian(i, q[i]).transpose() * (R_WB.transpose() * Vec3(0.0, 0.0, -f_i));
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(q_des[k])) q_des[k] = q[i][k];
      if (!std::isfinite(tau[k])) tau[k] = 0.0;
    }
    out.q_des_rad.segment<3>(3 * i) = q_des;
    out.tau_ff_nm.segment<3>(3 * i) = tau;
    out.kp_nm_per_rad.segment<3>(3 * i).setConstant(config_.kp_nm_per_rad);
    out.kd_nms_per_rad.segment<3>(3 * i).setConstant(config_.kd_nms_per_rad);
    out.wing_des_rad[i] = 0.0;
    reference_.contact[i] = stance_[i];
    reference_.limb_state[i] = -1;
  }
  reference_.p_WB_m = o_W_m_ + R_WS_ * body_S;
  reference_.rpy_rad = Vec3(0.0, 0.0, yaw0_rad_);
  reference_.v_WB_mps.setZero();
  reference_.w_B_radps.setZero();
  return status_;
}

void FootReposition::Expect(double t_s, ContactExpectation* out) const {
  const double arrive_s =
      t_lift_s_ + config_.lift_s * (1.0 - kUnloadFraction) + config_.move_s + config_.step_height_m / config_.place_speed_mps;
  for (int i = 0; i < kNumLimbs; ++i) {
    FootExpectation& f = out->feet[i];
    const bool up = !stance_[i] && !(foot_ == i && phase_ == Phase::kLoad);
    f.scheduled_stance = !up;
    f.elapsed_s = up ? std::max(0.0, t_s - t_lift_s_) : kInf;
    f.remaining_s = up ? std::max(0.0, arrive_s - t_s) : kInf;
    f.ground_from_plan = false;
    f.ground_z_W_m = 0.0;
  }
}

}  // namespace alphred
