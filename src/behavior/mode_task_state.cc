// The modes' task records across processes (behavior/mode_task_state.h): a copy each way.
#include "behavior/mode_task_state.h"

#include <algorithm>

#include "behavior/manip_task_desk.h"
#include "behavior/tripod_mode.h"

namespace alphred {

void TripodMode::SaveTasks(ModeTaskState* out) const {
  out->count = record_count_;
  out->records = records_;
}

void TripodMode::LoadTasks(const ModeTaskState& in) {
  record_count_ = std::clamp(in.count, 0, kMaxTaskRecords);
  records_ = in.records;
}

void ManipTaskDesk::SaveResults(ModeTaskState* out) const {
  out->count = count_;
  out->records = records_;
  ManipDeskResults& d = out->desk;
  d.grasps = grasps_;
  d.placements = placements_;
  d.scanned = scanned_;
  d.scans = scans_;
  d.scan_widths = scan_widths_;
  d.clamp_torque_nm = clamp_torque_nm_;
  d.clamp_force_n = clamp_force_n_;
  d.clamp_slide_m = clamp_slide_m_;
  d.lifted = lifted_;
  d.mass_hip_pitch = mass_pitch_;
  d.mass_least_squares = mass_ls_;
  d.grip_force_n = grip_n_;
  d.payload = payload_;
  d.holding = holding_;
  d.held_record = held_;
}

void ManipTaskDesk::LoadResults(const ModeTaskState& in) {
  count_ = std::clamp(in.count, 0, kMaxTaskRecords);
  records_ = in.records;
  const ManipDeskResults& d = in.desk;
  grasps_ = d.grasps;
  placements_ = d.placements;
  scanned_ = d.scanned;
  scans_ = d.scans;
  scan_widths_ = d.scan_widths;
  clamp_torque_nm_ = d.clamp_torque_nm;
  clamp_force_n_ = d.clamp_force_n;
  clamp_slide_m_ = d.clamp_slide_m;
  lifted_ = d.lifted;
  mass_pitch_ = d.mass_hip_pitch;
  mass_ls_ = d.mass_least_squares;
  grip_n_ = d.grip_force_n;
  payload_ = d.payload;
  holding_ = d.holding;
  held_ = d.held_record;
}

}  // namespace alphred
