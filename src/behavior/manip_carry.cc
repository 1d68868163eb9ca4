#include "behavior/manip_carry.h"

#include <algorithm>
#include <cmath>

namespace alphred {

namespace {
bool SamePackage(const task::PackageOnBody& a, const task::PackageOnBody& b) {
  return a.mass_kg == b.mass_kg && a.size_m == b.size_m && a.p_BK_m == b.p_BK_m && a.R_BK == b.R_BK;
}
}  // namespace

ManipCarry::ManipCarry(const mpc::SrbBody& robot, const std::array<MpcStance*, kMaxStances>& stances,
                       const ManipCarryConfig& config)
    : robot_(robot), stances_(stances), config_(config) {}

void ManipCarry::EnableApproach(const RobotModel& model, const ManipApproachConfig& config) {
  approach_ = std::make_unique<ManipApproach>(model, config);
}

const char* ManipCarry::BusyReason() const {
  return records_[running_].kind == TaskKind::kApproach ? "an approach is under way" : "a carry_to is under way";
}

void ManipCarry::Update(const ControlInput& in, const task::PackageOnBody* held, const MachineView& machine,
                        ControlCommand* command) {
  const bool in_caster = machine.state == MachineState::kCaster;
  const bool trotting =
      machine.state == MachineState::kDynamic && !machine.in_transition && machine.gait != GaitType::kStand;
  held_ = held != nullptr;
  // The payload: composed once per new estimate (a later pick re-learns it), cleared on release.
  const bool want = held_ && config_.payload_model;
  if (want && (!applied_ || !SamePackage(*held, applied_box_))) {
    const mpc::SrbBody body = task::AddPackage(robot_, *held);
    if (mpc::IsValidSrbBody(body)) {
      body_ = body;
      applied_box_ = *held;
      applied_ = true;
      for (MpcStance* s : stances_)
        if (s) s->SetBody(body_);
    }
  } else if (!want && applied_) {
    applied_ = false;
    for (MpcStance* s : stances_)
      if (s) s->ClearBody();
  }

  // A new carry_to outside the caster mode (on the casters the desk takes it).
  const TaskRequest& r = in.command.task;
  if (r.kind == TaskKind::kCarryTo && r.index != last_index_ && !in_caster && count_ < kMaxTaskRecords) {
    last_index_ = r.index;
    TaskRecord& rec = records_[count_];
    rec = TaskRecord{};
    tracking_[count_] = CarryTracking{};
    miss_m_[count_] = 0.0;
    rec.index = r.index;
    rec.kind = r.kind;
    rec.t_request_s = rec.t_start_s = rec.t_end_s = in.t_s;
    rec.status = TaskStatus::kRefused;
    ++count_;
    if (running_ >= 0)
      rec.reason = BusyReason();
    else if (!held_)
      rec.reason = "no package is held (no pick-up has completed)";
    else if (!trotting)
      rec.reason = "not trotting: carry_to needs the dynamic mode with a trot gait";
    else {
      rec.status = TaskStatus::kRunning;
      rec.reason = "trotting to the point";
      rec.t_end_s = -1.0;
      running_ = count_ - 1;
      target_W_m_ = r.point_W_m;
      const Mat3 R = in.state->q_WB.toRotationMatrix();
      yaw_hold_rad_ = std::atan2(R(1, 0), R(0, 0));
      arrived_ = false;
      sum_v2_ = sum_h_ = sum_h2_ = sum_roll2_ = sum_pitch2_ = 0.0;
      live_ = CarryTracking{};
    }
  }
  if (r.kind == TaskKind::kApproach && r.index != last_index_ && count_ < kMaxTaskRecords) TakeApproach(in, machine);
  if (running_ < 0) return;
  if (records_[running_].kind == TaskKind::kApproach) {
    StepApproach(in, machine, command);
    return;
  }

  // The package's set-down point (where the pick found it, in B's heading) is what goes to the
  // point: the drop-off puts the box down there (D 5.3 in reverse).
  const Vec3 d_B = held_ ? held->p_B_set_down_m : Vec3::Zero();
  const PointLoopError e = PointLoopErrorOf(*in.state, target_W_m_, d_B);
  const double dist = e.dist_m;
  if (!std::isfinite(dist)) {   // never a non-finite command: stop where the estimate failed
    Finish(in.t_s, TaskStatus::kFailed, "the state estimate is not finite", 0.0);
    command->velocity = VelocityCommand{};
    return;
  }
  if (!held_) {
    Finish(in.t_s, TaskStatus::kFailed, "the package was released during the carry", dist);
    return;
  }
  if (!trotting) {
    if (!arrived_)
      Finish(in.t_s, TaskStatus::kFailed, "the trot stopped before the point was reached", dist);
    else if (dist <= config_.hold_tol_m)
      Finish(in.t_s, TaskStatus::kOk, "carried to the point at a trot with the package latched, held there until the trot stopped", dist);
    else
      Finish(in.t_s, TaskStatus::kFailed, "the trot stopped with the set-down point off the point by more than the hold tolerance", dist);
    return;
  }
  if (!arrived_ && dist < config_.arrive_tol_m) {
    arrived_ = true;
    records_[running_].reason = "at the point: holding it until the trot stops";
  }
  if (!arrived_ && in.t_s - records_[running_].t_start_s > config_.timeout_s) {
    Finish(in.t_s, TaskStatus::kFailed, "the point was not reached within the carry's timeout", dist);
    command->velocity = VelocityCommand{};
    return;
  }
  const PointLoopGains gains{config_.speed_mps, config_.gain_per_s, config_.heading_gain_per_s, config_.max_yaw_rate_radps};
  command->velocity = PointLoopCommand(e, yaw_hold_rad_, gains);
  if (!arrived_) Accumulate(in, Vec3(command->velocity.vx_mps, command->velocity.vy_mps, 0.0));
}

void ManipCarry::TakeApproach(const ControlInput& in, const MachineView& machine) {
  const TaskRequest& r = in.command.task;
  last_index_ = r.index;
  TaskRecord& rec = records_[count_];
  rec = TaskRecord{};
  tracking_[count_] = CarryTracking{};
  miss_m_[count_] = 0.0;
  approach_results_[count_] = ApproachResult{};
  rec.index = r.index;
  rec.kind = r.kind;
  rec.t_request_s = rec.t_start_s = rec.t_end_s = in.t_s;
  rec.status = TaskStatus::kRefused;
  ++count_;
  const char* why = "";
  if (running_ >= 0)
    rec.reason = BusyReason();
  else if (held_)
    rec.reason = "a package is already latched on the back";
  else if (!approach_)
    rec.reason = "the approach is not enabled for this robot (no manipulation tools)";
  else if (!approach_->Start(in, r, machine, &why))
    rec.reason = why;
  else {
    rec.status = TaskStatus::kRunning;
    rec.reason = approach_->reason();
    rec.t_end_s = -1.0;
    running_ = count_ - 1;
    live_ = CarryTracking{};
  }
  approach_results_[count_ - 1] = approach_ ? approach_->result() : ApproachResult{};
}

void ManipCarry::StepApproach(const ControlInput& in, const MachineView& machine, ControlCommand* command) {
  const ManipApproach::Phase p = approach_->Step(in, machine, command);
  const ApproachResult& a = approach_->result();
  approach_results_[running_] = a;
  records_[running_].reason = approach_->reason();
  if (p == ManipApproach::Phase::kDone)
    Finish(in.t_s, TaskStatus::kOk, approach_->reason(), std::hypot(a.placement_error.x(), a.placement_error.y()));
  else if (p == ManipApproach::Phase::kFailed)
    Finish(in.t_s, TaskStatus::kFailed, approach_->reason(), std::hypot(a.stop_error.x(), a.stop_error.y()));
}

void ManipCarry::Accumulate(const ControlInput& in, const Vec3& v_ref_H) {
  const BodyState& x = *in.state;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec3 v_H(c * x.v_WB_mps.x() + s * x.v_WB_mps.y(), -s * x.v_WB_mps.x() + c * x.v_WB_mps.y(), 0.0);
  const double roll = std::atan2(R_WB(2, 1), R_WB(2, 2));
  const double pitch = std::asin(std::clamp(-R_WB(2, 0), -1.0, 1.0));
  CarryTracking& t = live_;
  ++t.samples;
  sum_v2_ += (v_H - v_ref_H).squaredNorm();
  sum_h_ += x.p_WB_m.z();
  sum_h2_ += x.p_WB_m.z() * x.p_WB_m.z();
  sum_roll2_ += roll * roll;
  sum_pitch2_ += pitch * pitch;
  t.max_abs_roll_rad = std::max(t.max_abs_roll_rad, std::abs(roll));
  t.max_abs_pitch_rad = std::max(t.max_abs_pitch_rad, std::abs(pitch));
  const double n = t.samples;
  t.velocity_rmse_mps = std::sqrt(sum_v2_ / n);
  t.height_mean_m = sum_h_ / n;
  t.height_std_m = std::sqrt(std::max(0.0, sum_h2_ / n - t.height_mean_m * t.height_mean_m));
  t.roll_rmse_rad = std::sqrt(sum_roll2_ / n);
  t.pitch_rmse_rad = std::sqrt(sum_pitch2_ / n);
}

void ManipCarry::Finish(double t_s, TaskStatus status, const char* reason, double miss_m) {
  TaskRecord& rec = records_[running_];
  rec.status = status;
  rec.reason = reason;
  rec.t_end_s = t_s;
  miss_m_[running_] = miss_m;
  tracking_[running_] = live_;
  running_ = -1;
}

void ManipCarry::SaveResults(ManipCarryResults* out) const {
  out->count = count_;
  out->records = records_;
  out->tracking = tracking_;
  out->miss_m = miss_m_;
  out->approach = approach_results_;
  out->applied = applied_;
  out->body = body_;
}

void ManipCarry::LoadResults(const ManipCarryResults& in) {
  count_ = in.count;
  records_ = in.records;
  tracking_ = in.tracking;
  miss_m_ = in.miss_m;
  approach_results_ = in.approach;
  applied_ = in.applied;
  body_ = in.body;
}

}  // namespace alphred
