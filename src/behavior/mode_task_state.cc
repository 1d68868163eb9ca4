// The modes' task records across processes (behavior/mode_task_state.h): a copy each way.
#include "behavior/mode_task_state.h"

#include <algorithm>

#include "behavior/biped_pick_desk.h"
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
  out->desk = results_;
}

void ManipTaskDesk::LoadResults(const ModeTaskState& in) {
  count_ = std::clamp(in.count, 0, kMaxTaskRecords);
  records_ = in.records;
  results_ = in.desk;
}

void BipedPickDesk::SaveResults(ModeTaskState* out) const {
  out->count = count_;
  out->records = records_;
  out->biped = results_;
}

void BipedPickDesk::LoadResults(const ModeTaskState& in) {
  count_ = std::clamp(in.count, 0, kMaxTaskRecords);
  records_ = in.records;
  results_ = in.biped;
}

}  // namespace alphred
