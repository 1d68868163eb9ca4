// The drop-off of ManipScan (behavior/manip_scan.h "The drop-off"): D 5.3, "for the drop-off
// repeat in reverse with the parameters learned at the pick-up". The learned parameters are the
// pick's: its frame K and lift path (task/lift_path.h), the faces as the pads held them, the
// carry's grip force (D (5.1) inverted each cycle, D 5.2.2) and the weighed mass (fed forward to
// the pair once the magnet lets go, the tip check of task/tip_margin.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "behavior/manip_scan.h"
#include "core/ramp.h"
#include "task/tip_margin.h"

namespace alphred {
namespace {

// The support the body sits on now may lie this far from the pick's (K's Z) before the drop
// refuses: the path's ground end would press the box into the ground or let it fall from there.
constexpr double kMaxSupportShiftM = 0.03;
constexpr double kUnlatchWaitS = 0.5;     // the magnet off: then the legs take the box away
constexpr double kUnlatchTimeoutS = 2.0;  // the sensor still says latched: the drop gives up

}  // namespace

Vec3 ManipScan::BoxCentreK(const task::LiftWaypoint& w) const {
  const double y = 0.5 * (task::FaceY(scene_, plan_, 0, w.shift, w.z_m) + task::FaceY(scene_, plan_, 1, w.shift, w.z_m));
  return Vec3(w.x_m + scene_.centre_dx_m, y, w.z_m);
}

Vec3 ManipScan::SetDownCentreB() const {
  if (!plan_.ok) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  return R_KB_.transpose() * BoxCentreK(plan_.w[0]) + p_BK_m_;
}

bool ManipScan::StartDrop(const ControlInput& in, const char** why) {
  *why = "";
  if (!active()) tip_margin_m_ = std::numeric_limits<double>::quiet_NaN();   // this drop's, once checked
  if (!latched_ || !plan_.ok || dropping_ || active()) {
    *why = "no box latched on the back by a pick";
    return false;
  }
  if (!in.sensors->magnet_latched) {
    *why = "the magnet does not hold the box on the back";
    return false;
  }
  // The pick's K, its ground moved to the support the body sits on now (the sit after the carry
  // puts the body on its casters as before, within millimetres).
  Mat3 R_KB_now;
  Vec3 p_BK_now;
  Frame(in, &R_KB_now, &p_BK_now);
  const double dz = (R_KB_ * (p_BK_now - p_BK_m_)).z();
  if (!(std::abs(dz) <= kMaxSupportShiftM)) {
    *why = "the ground under the body is more than 3 cm from where the pick found it: not set down";
    return false;
  }
  task::LiftPlan plan = plan_;
  plan.w[0].z_m += dz;
  plan.w[1].z_m += dz;
  // Re-aimed at the target (the last carry_to's point): the carry and the sit leave the body a
  // few cm off (deliver_box4: 7 cm on the estimate), so the set-down moves along K's X (the
  // faced limb's heading) by the target's offset there, as far as the pads reach.
  // Not toward the body: the faced limb unfolds back where it stood at the pick, just inside
  // the box's near face. Across X the pads cannot move it: that part of the offset stays.
  reaim_m_ = 0.0;
  const task::LiftPlan unshifted = plan;
  if (in.command.task.has_point) {
    const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
    const Vec3 aim_W = in.state->p_WB_m + R_WB * SetDownCentreB();
    const Vec3 e_W(in.command.task.point_W_m.x() - aim_W.x(), in.command.task.point_W_m.y() - aim_W.y(), 0.0);
    const double dx = (R_KB_ * R_WB.transpose() * e_W).x();
    // The largest shift up to dx the pads reach (bisection to 1/64 of dx): the lift path's
    // ground end lies near the pads' outer reach, so the full offset is often out of it; the
    // rest of the offset stays (summary.json estimate.reaim_m, aim_miss_m).
    if (dx > 0.0 && std::isfinite(dx)) {
      if (task::ShiftSetDown(params_, scene_, config_.lift_path, dx, &plan)) {
        reaim_m_ = dx;
      } else {
        double lo = 0.0, hi = dx;
        for (int k = 0; k < 6; ++k) {
          const double mid = 0.5 * (lo + hi);
          task::LiftPlan trial = plan;
          if (task::ShiftSetDown(params_, scene_, config_.lift_path, mid, &trial)) lo = mid; else hi = mid;
        }
        if (lo > 0.0) task::ShiftSetDown(params_, scene_, config_.lift_path, lo, &plan);
        reaim_m_ = lo;
      }
    }
  }
  // The box held out in front (away) with the faced limb folded, as the pick's tip check
  // (ManipScan::FoldKeepsTheBodyDown), the pair's joints there from the plan.
  std::array<Vec3, kNumLimbs> q;
  for (int i = 0; i < kNumLimbs; ++i) q[i] = in.sensors->q_rad.segment<3>(3 * i);
  q[params_.tools()->faced_limb] = config_.lift_path.tuck_q_rad;
  std::array<Vec3, kNumLimbs> q_lift_off = q;   // the faced limb unfolded by then (at `away`)
  q_lift_off[params_.tools()->faced_limb] = faced_park_q_;
  for (const int leg : {0, 1, 2}) {
    const task::LiftWaypoint& w = plan.w[leg];
    for (int side = 0; side < 2; ++side) {
      Vec3 qs;
      double tool;
      task::ClampGeometry g;
      if (!task::LiftPadJoints(params_, scene_, side, w.x_m, w.z_m, task::FaceY(scene_, plan, side, w.shift, w.z_m),
                               config_.lift_path.knee_sign, &qs, &tool, &g)) {
        *why = "the set-down on the ground under the body is out of the pads' reach: not set down";
        return false;
      }
      if (leg == 2) q[limbs_[side]] = qs;
      if (leg == 1) q_lift_off[limbs_[side]] = qs;
    }
  }
  // The tip check held out at `away` (the faced limb folded, `away` is not moved by the re-aim);
  // re-aimed, also at the moved lift-off point with the faced limb unfolded back down (the
  // casters' polygon only): beyond the margin the drop sets down where the pick found it.
  tip_margin_m_ = task::CasterTipMarginM(params_, q, R_KB_.transpose() * BoxCentreK(plan.w[2]) + p_BK_m_, mass_kg_);
  if (reaim_m_ > 0.0 &&
      !(task::CasterTipMarginM(params_, q_lift_off, R_KB_.transpose() * BoxCentreK(plan.w[1]) + p_BK_m_, mass_kg_) >=
        config_.tip_margin_min_m)) {
    plan = unshifted;
    reaim_m_ = 0.0;
  }
  if (!(tip_margin_m_ >= config_.tip_margin_min_m)) {
    *why = "the weighed box held out in front would tip the body over its front casters with the faced limb folded "
           "(task/tip_margin.h): not set down, the box stays latched";
    return false;
  }
  plan_ = plan;
  dropping_ = true;
  failure_ = "";
  set_down_ = false;
  tucked_ = true;
  leg_ = task::LiftPlan::kWaypoints - 1;
  at_ = from_ = plan_.w[leg_];
  open_m_ = config_.standoff_m + config_.inside_m;
  weight_ff_kg_ = 0.0;
  slip_.Disarm();
  for (int side = 0; side < 2; ++side) {
    q_home_[side] = q_from_[side] = q_to_[side] = in.sensors->q_rad.segment<3>(3 * limbs_[side]);
    tool_from_[side] = tool_to_[side] = in.sensors->tool_rad[limbs_[side]];
  }
  faced_busy_ = false;
  BeginFacedMove(in, config_.lift_path.tuck_q_rad);
  Begin(Phase::kDropTuck, in.t_s);
  return true;
}

ManipScan::PairMotion ManipScan::StepDropJoint(const ControlInput& in, double elapsed_s) {
  if (phase_ == Phase::kDropTuck) {
    faced_s_ = CosineRamp(elapsed_s / config_.tuck_time_s);
    if (elapsed_s < config_.tuck_time_s + 0.3) return {true, 1.0};   // the pair holds where its feet stand
    // The pair to the pads open beside the box on the back: the pose the pick's `open` left them
    // in (the faces as held, standoff + inside outside them), the way the pick's `clear` came.
    // Both sides' targets first: where either is out of reach the pair keeps the tuck's hold.
    std::array<Vec3, 2> q_pads_rad{};
    std::array<double, 2> tool_pads_rad{};
    for (int side = 0; side < 2 && dropping_; ++side) {
      const double out_sign = side == 0 ? 1.0 : -1.0;
      const double y_face = task::FaceY(scene_, plan_, side, at_.shift, at_.z_m) + out_sign * open_m_;
      task::ClampGeometry g;
      if (!task::LiftPadJoints(params_, scene_, side, at_.x_m, at_.z_m, y_face, config_.lift_path.knee_sign,
                               &q_pads_rad[side], &tool_pads_rad[side], &g)) {
        // The pick reached this pose to open; a support moved since can put it out of reach.
        failure_ = "the pads cannot reach the box on the back: not set down";
        dropping_ = false;
      } else {
        const JointRange& yr = params_.joint_limits.hip_yaw;
        q_pads_rad[side][0] = std::clamp(q_pads_rad[side][0] + g.press_sign * config_.inside_m / g.lever_m,
                                         yr.lo_rad + 0.002, yr.hi_rad - 0.002);
      }
    }
    if (!dropping_) {
      BeginFacedMove(in, faced_park_q_);
      tucked_ = false;
      Begin(Phase::kUntuck, in.t_s);   // the pair is home: the faced limb back down, then kFailed
      return {true, 1.0};
    }
    for (int side = 0; side < 2; ++side) {
      q_from_[side] = in.sensors->q_rad.segment<3>(3 * limbs_[side]);
      tool_from_[side] = in.sensors->tool_rad[limbs_[side]];
      q_to_[side] = q_pads_rad[side];
      tool_to_[side] = tool_pads_rad[side];
    }
    Begin(Phase::kDropApproach, in.t_s);
    return {true, 0.0};
  }
  const double s = CosineRamp(elapsed_s / config_.reach_time_s);
  if (elapsed_s >= config_.reach_time_s + 0.2) Begin(Phase::kDropGrip, in.t_s);
  return {true, s};
}

void ManipScan::StepDropGrip(const ControlInput& in, double elapsed_s) {
  const double t_s = in.t_s;
  if (phase_ == Phase::kDropGrip) {
    // The pads close onto the faces under the carry's grip (the cap sets the force, D 5.2.2).
    open_m_ = (1.0 - CosineRamp(elapsed_s / config_.close_time_s)) * (config_.standoff_m + config_.inside_m);
    if (elapsed_s >= config_.close_time_s + config_.hold_s) {
      latched_ = false;   // the magnet off (D 6.1)
      weight_ff_kg_ = mass_kg_;
      Begin(Phase::kUnlatch, t_s);
    }
    return;
  }
  // kUnlatch: the magnet released, the box in the pads: back along the path to the support.
  if (!in.sensors->magnet_latched && elapsed_s >= kUnlatchWaitS) {
    set_down_ = true;
    from_ = at_;
    leg_ = task::LiftPlan::kWaypoints - 2;
    leg_time_s_ = LegTime(plan_.w[leg_]);
    Begin(Phase::kSetDown, t_s);
  } else if (elapsed_s >= kUnlatchTimeoutS) {
    failure_ = "the magnet did not release the box: the pads opened, the box stays on the back";
    latched_ = true;
    dropping_ = false;
    weight_ff_kg_ = 0.0;
    Begin(Phase::kOpen, t_s);
  }
}

}  // namespace alphred
