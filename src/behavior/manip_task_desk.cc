#include "behavior/manip_task_desk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace alphred {

namespace {
ManipScanConfig LiftConfig() {
  ManipScanConfig c;
  c.lift = true;
  return c;
}
}  // namespace

ManipTaskDesk::ManipTaskDesk(const RobotModel& params)
    : params_(params), study_(task::BellyGraspStudy(params)), scan_(params, LiftConfig()) {}

void ManipTaskDesk::Reset() { last_index_ = -1; }

bool ManipTaskDesk::moving_box() const {
  if (!scan_.active()) return false;
  switch (scan_.phase()) {
    case ManipScan::Phase::kReach: case ManipScan::Phase::kWidth: case ManipScan::Phase::kRise:
    case ManipScan::Phase::kDescend: case ManipScan::Phase::kLength: case ManipScan::Phase::kClampApproach:
    case ManipScan::Phase::kClose: case ManipScan::Phase::kHold: case ManipScan::Phase::kRelease:
    case ManipScan::Phase::kRetreat: case ManipScan::Phase::kReturn:
      return false;   // the scan and the clamp: the box stays on the ground
    default:
      return true;
  }
}

void ManipTaskDesk::Step(const ControlInput& in, hal::JointCommand& out) {
  if (running_ < 0) return;
  const ManipScan::Phase p = scan_.Update(in, out);
  if (records_[running_].kind == TaskKind::kDrop) {
    EndDrop(in, p);
    return;
  }
  if (p != ManipScan::Phase::kDone && p != ManipScan::Phase::kFailed) return;
  TaskRecord& rec = records_[running_];
  const int k = running_;
  ManipDeskResults& r = results_;
  r.scanned[k] = true;
  r.scans[k] = scan_.result();
  r.scan_widths[k] = scan_.width();
  rec.t_end_s = in.t_s;
  rec.status = TaskStatus::kFailed;
  const bool clamped = scan_.clamp().state() == task::AutoClampState::kClamped;
  r.clamp_torque_nm[k] = clamped ? scan_.clamp().clamp_cap_nm() : 0.0;
  r.clamp_force_n[k] = {scan_.clamp_force_n(0), scan_.clamp_force_n(1)};
  r.clamp_slide_m[k] = scan_.clamp_slide_m();
  if (clamped) rec.t_contact_s = scan_.clamp().t_contact_s();
  r.lifted[k] = scan_.lift_off_time_s() >= 0.0;
  r.mass_hip_pitch[k] = scan_.mass_hip_pitch();
  r.mass_least_squares[k] = scan_.mass_least_squares();
  r.grip_force_n[k] = scan_.grip_force_n();
  r.payload[k] = scan_.payload();
  const Vec3 set_down_B = scan_.SetDownCentreB();
  r.payload[k].p_B_set_down_m = set_down_B.allFinite() ? set_down_B : Vec3::Zero();
  if (p == ManipScan::Phase::kDone && scan_.latched()) {
    rec.status = TaskStatus::kOk;
    rec.reason = "scanned, clamped, lifted onto the back and latched; mass and inertia estimated";
    r.holding = true;
    r.held_record = k;
  } else {
    rec.reason = p == ManipScan::Phase::kFailed ? scan_.failure() : "the pick ended without the box latched on the back";
  }
  running_ = -1;
}

void ManipTaskDesk::EndDrop(const ControlInput& in, ManipScan::Phase p) {
  ManipDeskResults& r = results_;
  // The magnet let go: nothing rides on the back any more (the MPC's payload and the magnet
  // hold end with it, behavior/manip_carry.h).
  if (scan_.unlatched()) r.holding = false;
  if (p != ManipScan::Phase::kDone && p != ManipScan::Phase::kFailed) return;
  TaskRecord& rec = records_[running_];
  rec.t_end_s = in.t_s;
  if (p == ManipScan::Phase::kDone && scan_.unlatched()) {
    rec.status = TaskStatus::kOk;
    rec.reason = "set down in front where the pick found it (its path in reverse), released; the legs back down";
    const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
    r.set_down_W_m[running_] = in.state->p_WB_m + R_WB * scan_.SetDownCentreB();
  } else {
    rec.status = TaskStatus::kFailed;
    rec.reason = scan_.failure()[0] != '\0' ? scan_.failure() : "the drop ended without the box released";
  }
  if (!scan_.unlatched()) r.holding = true;   // still on the back: a later drop may try again
  running_ = -1;
}

void ManipTaskDesk::Take(const ControlInput& in, bool at_rest) {
  const TaskRequest& r = in.command.task;
  // carry_to is ManipCarry's (taken trotting, behavior/manip_carry.h): a request still standing
  // from before the sit is not the desk's to refuse.
  const bool manipulation = r.kind == TaskKind::kPick || r.kind == TaskKind::kDrop;
  if (!manipulation || r.index == last_index_) return;
  last_index_ = r.index;
  if (count_ >= kMaxTaskRecords) return;   // the record is full: further tasks are not kept
  const int k = count_;
  TaskRecord& rec = records_[k];
  ManipDeskResults& res = results_;
  task::GraspChoice& grasp = res.grasps[k];
  ++count_;
  rec = TaskRecord{};
  grasp = task::GraspChoice{};
  res.placements[k] = Vec3::Zero();
  res.faced_foot_far_u_m[k] = 0.0;
  res.scanned[k] = false;
  res.clamp_torque_nm[k] = 0.0;
  res.clamp_force_n[k] = {0.0, 0.0};
  res.clamp_slide_m[k] = 0.0;
  res.lifted[k] = false;
  res.mass_hip_pitch[k] = res.mass_least_squares[k] = task::MassEstimate{};
  res.grip_force_n[k] = 0.0;
  res.payload[k] = task::PackageOnBody{};
  res.set_down_W_m[k] = res.aim_W_m[k] = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  res.drop_tip_margin_m[k] = std::numeric_limits<double>::quiet_NaN();
  res.reaim_m[k] = 0.0;
  rec.index = r.index;
  rec.kind = r.kind;
  rec.t_request_s = in.t_s;
  rec.t_start_s = in.t_s;
  rec.t_end_s = in.t_s;
  rec.status = TaskStatus::kRefused;
  if (running_ >= 0) {
    rec.reason = records_[running_].kind == TaskKind::kDrop ? "a drop is under way" : "a pick is under way";
  } else if (!at_rest) {
    rec.reason = "the robot is rolling: stop on the casters before a manipulation task";
  } else if (r.kind == TaskKind::kDrop && res.holding) {
    // D 5.3: the pick-up in reverse with what it learned (ManipScan::StartDrop).
    const char* why = "";
    if (scan_.StartDrop(in, &why)) {
      rec.status = TaskStatus::kRunning;
      rec.reason = "setting the box down";
      res.aim_W_m[k] = in.state->p_WB_m + in.state->q_WB.toRotationMatrix() * scan_.SetDownCentreB();   // re-aimed
      res.reaim_m[k] = scan_.reaim_m();
      rec.t_end_s = -1.0;
      running_ = k;
    } else {
      rec.reason = why;
    }
    res.drop_tip_margin_m[k] = scan_.tip_margin_m();
  } else if (r.kind == TaskKind::kDrop) {
    rec.reason = "no package is held (no pick-up has completed)";
  } else if (res.holding) {
    rec.reason = "a package is already latched on the back";
  } else {
    // The faced limb's foot as it stands (the encoders through the kinematics): its far edge
    // along the heading bounds the box's near face (task::ChooseBellyGrasp with the foot).
    double foot_far_u = -std::numeric_limits<double>::infinity();   // no tools: no faced limb
    if (const ManipulationTools* tools = params_.tools(); tools != nullptr && tools->faced_limb >= 0) {
      const int faced = tools->faced_limb;
      const double a_f = params_.limbs[faced].limb_angle_rad;
      const Vec3 p_BF = params_.kinematics().FootPosition(faced, in.sensors->q_rad.segment<3>(3 * faced));
      foot_far_u = p_BF.x() * std::cos(a_f) + p_BF.y() * std::sin(a_f) + params_.foot_radius_m;
    }
    res.faced_foot_far_u_m[k] = foot_far_u;
    grasp = task::ChooseBellyGrasp(params_, r.package_size_m, study_, foot_far_u);
    if (grasp.check.verdict != task::GraspVerdict::kGraspable) {
      rec.reason = grasp.check.reason;
    } else {
      // Where the box is, in the body's heading: along u, across it, and the yaw of the
      // clamped faces' normal off u's normal (the box's y axis, or its x axis when turned).
      const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
      const Vec3 c_B = R_WB.transpose() * (r.point_W_m - in.state->p_WB_m);
      const double a = params_.limbs[params_.tools()->faced_limb].limb_angle_rad;
      const Vec3 u(std::cos(a), std::sin(a), 0.0), y = Vec3::UnitZ().cross(u);
      const double body_yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
      // The clamped faces' normal: the box's y (as given) or x (turned), in B's heading.
      const double normal_yaw = r.package_yaw_rad + (grasp.turned ? 0.0 : 0.5 * std::numbers::pi) - body_yaw;
      const Vec3 n(std::cos(normal_yaw), std::sin(normal_yaw), 0.0);
      const double yaw_off = std::acos(std::min(1.0, std::abs(n.dot(y))));
      const Vec3 placement(c_B.dot(u), c_B.dot(y), yaw_off);
      res.placements[k] = placement;
      if (std::abs(placement.y()) > kLateralTolM)
        rec.reason = "refused before contact: the box is not on the faced limb's heading (more than 5 cm off): position the robot first";
      else if (placement.x() < grasp.check.front_d_min_m - kReachTolM || placement.x() > grasp.check.front_d_max_m + kReachTolM)
        rec.reason = "refused before contact: the box is outside the pads' reach along the faced limb's heading: position the robot first";
      else if (yaw_off > kYawTolRad)
        rec.reason = "refused before contact: the box's clamped faces are turned more than 10 deg from the pads: position the robot first";
      else {
        // D 5.2.3 on the a-priori sizes along K: X the extent along u, Y across the clamped faces.
        const Vec3& size = r.package_size_m;
        const Vec3 size_K = grasp.turned ? Vec3(size.y(), size.x(), size.z()) : size;
        scan_.Start(in, Vec3(placement.x(), placement.y(), 0.0), size_K);
        if (scan_.phase() == ManipScan::Phase::kFailed) {
          rec.status = TaskStatus::kFailed;
          rec.reason = scan_.failure();
        } else {
          rec.status = TaskStatus::kRunning;
          rec.reason = "scanning";
          rec.t_end_s = -1.0;
          running_ = k;
        }
      }
    }
  }
}

}  // namespace alphred
