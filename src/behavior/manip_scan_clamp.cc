// The auto-clamp of D 5.2.1 (manip_scan.h): approach, close, hold, release; and the way back
// without the box: retreat, return.
#include <algorithm>
#include <cmath>

#include "behavior/manip_scan.h"
#include "core/ramp.h"

namespace alphred {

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

// The pads `standoff_m` off the measured faces, their centres at the faces' centres.
ManipScan::PairMotion ManipScan::StepClampApproach(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  // The lift's pose turns the servo by pi: joint space there (the pads clear of the faces).
  const double r = CosineRamp(elapsed / (config_.lift ? config_.reach_time_s : config_.move_time_s));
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
  return {config_.lift && elapsed < config_.reach_time_s, r};
}

// The targets 1 cm inside the faces under the cap, raised until the faces flex (D 5.2.1-5.2.2).
ManipScan::PairMotion ManipScan::StepClose(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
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
      return {};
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
  return {};
}

// hold_s at the cap; then the lift (config.lift) or the release.
ManipScan::PairMotion ManipScan::StepHold(const ControlInput& in, double elapsed) {
  if (elapsed < config_.hold_s) return {};
  c_from_K_m_ = c_K_m_;
  if (config_.lift) BeginLift(in);
  else Begin(Phase::kRelease, in.t_s);
  return {};
}

// The targets back out to the standoff.
ManipScan::PairMotion ManipScan::StepRelease(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  const double r = CosineRamp(elapsed / config_.close_time_s);
  for (int side = 0; side < 2; ++side) {
    const double out_sign = side == 0 ? 1.0 : -1.0;
    c_K_m_[side].y() = c_from_K_m_[side].y() + r * (face_y_m_[side] + out_sign * config_.standoff_m - c_from_K_m_[side].y());
  }
  if (elapsed >= config_.close_time_s + 0.2) {
    c_from_K_m_ = c_K_m_;
    Begin(Phase::kRetreat, t);
  }
  return {};
}

// Back out to the scan's start in K (the way in was clear), then joint space home.
void ManipScan::BeginReturn(const ControlInput& in) {
  c_from_K_m_ = c_K_m_;
  Begin(Phase::kRetreat, in.t_s);
}

ManipScan::PairMotion ManipScan::StepRetreat(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  const double r = CosineRamp(elapsed / config_.move_time_s);
  for (int side = 0; side < 2; ++side)
    c_K_m_[side] = c_from_K_m_[side] + r * (c_start_K_m_[side] - c_from_K_m_[side]);
  if (elapsed >= config_.move_time_s + 0.2) {
    BeginJointHome(in);
    Begin(Phase::kReturn, t);
  }
  return {};
}

ManipScan::PairMotion ManipScan::StepReturn(const ControlInput& in, double elapsed) {
  if (elapsed >= config_.reach_time_s) Begin(failure_[0] != '\0' ? Phase::kFailed : Phase::kDone, in.t_s);
  return {true, CosineRamp(elapsed / config_.reach_time_s)};
}

}  // namespace alphred
