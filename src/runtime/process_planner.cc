#include "runtime/process_planner.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace alphred {
namespace {

constexpr const char* kWhat = "planner";
constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();

const process_link::ProxySpec<PlannerInputMessage, PlannerOutputMessage> kSpec{
    kWhat, "pln", "planner_input", kPlannerInputLayout, "PlannerInputMessage", "planner_output",
    kPlannerOutputLayout, "PlannerOutputMessage", "planner_heartbeat", nullptr,   // its exchange stays lockstep
    [](PlannerInputMessage* m) { m->sequence = kStop; }, [](const PlannerInputMessage& m) { return m.sequence == kStop; },
    [](const PlannerOutputMessage& m) { return m.input_sequence; }};

// A record's status is a static string (PlanRecord::status): the texts that came from the
// planner's process, kept for the run (planning side: allocates once per new text).
const char* Interned(const char* text) {
  static std::set<std::string> texts;
  return texts.insert(text).first->c_str();
}

}  // namespace

void ToMessage(const PlanRecord& r, std::uint64_t count, PlanRecordMessage* m) {
  if (r.map.size() > static_cast<std::size_t>(PlanRecordMessage::kMaxCells))
    throw std::logic_error("plan record: " + std::to_string(r.map.size()) +
                           " map cells, more than PlanRecordMessage holds (" +
                           std::to_string(PlanRecordMessage::kMaxCells) + ": the default ElevationMapConfig's)");
  m->count = count;
  m->index = r.index;
  m->t_request_s = r.t_request_s;
  m->t_ready_s = r.t_ready_s;
  m->t_start_s = r.t_start_s;
  m->solve_ms = r.solve_ms;
  m->iterations = r.iterations;
  m->used = r.used;
  m->status.fill('\0');
  std::strncpy(m->status.data(), r.status ? r.status : "", m->status.size() - 1);
  m->origin_W_m = r.origin_W_m;
  m->yaw_W_rad = r.yaw_W_rad;
  m->plan = r.plan;
  m->nominal_W_m = r.nominal_W_m;
  m->adjusted_W_m = r.adjusted_W_m;
  m->alpha = r.alpha;
  m->map_cells = static_cast<int>(r.map.size());
  std::copy(r.map.begin(), r.map.end(), m->map.begin());
}

PlanRecord FromMessage(const PlanRecordMessage& m) {
  PlanRecord r;
  r.index = m.index;
  r.t_request_s = m.t_request_s;
  r.t_ready_s = m.t_ready_s;
  r.t_start_s = m.t_start_s;
  r.solve_ms = m.solve_ms;
  r.iterations = m.iterations;
  r.used = m.used;
  std::array<char, 64> status = m.status;
  status.back() = '\0';
  r.status = Interned(status.data());
  r.origin_W_m = m.origin_W_m;
  r.yaw_W_rad = m.yaw_W_rad;
  r.plan = m.plan;
  r.nominal_W_m = m.nominal_W_m;
  r.adjusted_W_m = m.adjusted_W_m;
  r.alpha = m.alpha;
  const int n = std::clamp(m.map_cells, 0, PlanRecordMessage::kMaxCells);
  r.map.assign(m.map.begin(), m.map.begin() + n);
  return r;
}

ProcessPlanner::ProcessPlanner(Stack& stack, double answer_timeout_s)
    : proxy_(kSpec, answer_timeout_s, stack.heartbeats().planner, {"planner_plan", "planner_record"}),
      image_out_(std::make_unique<PlannerImageMessage>()),
      plan_in_(std::make_unique<ControllerPlanMessage>()),
      record_in_(std::make_unique<PlanRecordMessage>()) {
  if (!stack.planning()) throw std::logic_error("ProcessPlanner: the stack has no trajectory planner");
  const std::uint64_t beats_so_far = stack.heartbeats().planner;
  plan_seen_ = stack.plan_inbox_sequence();
  records_seen_ = stack.planning()->records().size();
  images_ = std::make_unique<ipc::ShmWriter<PlannerImageMessage>>(
      ipc::TopicName(proxy_.child().session(), "planner_image"), kPlannerImageLayout, "PlannerImageMessage");
  proxy_.Start([&](const std::string& session) { ChildMain(stack, session, beats_so_far); });
  try {
    plans_ = process_link::AttachToChild<ControllerPlanMessage>(proxy_.child(), "planner_plan", kControllerPlanLayout,
                                                                10.0, "ControllerPlanMessage", kWhat);
    records_ = process_link::AttachToChild<PlanRecordMessage>(proxy_.child(), "planner_record", kPlanRecordLayout,
                                                              10.0, "PlanRecordMessage", kWhat);
  } catch (...) {
    proxy_.child().Stop(0.0);
    throw;
  }
}

ProcessPlanner::~ProcessPlanner() = default;   // the proxy sends the stop and reaps

void ProcessPlanner::Run(double t_s, const BodyState& x, const hal::SensorFrame& sensors, const hal::DepthImage* image,
                         const VelocityCommand& command_B, Mailbox<WorldPlan>& inbox, PlanningLoop& planning) {
  // not asked by the stack (its fault gate)
  if (!proxy_.child().alive() || proxy_.child().paused()) return;
  PlannerInputMessage& out = proxy_.out();
  if (image && image->sequence != image_sent_) {   // a new frame, before the input that names it
    image_out_->image = *image;
    images_->Write(*image_out_, image->t_s);
    image_sent_ = image->sequence;
  }
  out.has_image = image != nullptr;
  out.image_sequence = image ? image->sequence : 0;
  out.t_s = t_s;
  out.estimate = x;
  out.sensors = sensors;
  out.command_B = command_B;
  ++out.sequence;
  const PlannerOutputMessage& in = proxy_.Ask(out.sequence, t_s);
  // Written before the output that counts them; the child waits for the next input, so no
  // later plan or record has replaced them.
  if (in.plan_sequence != plan_seen_) {
    plan_seen_ = in.plan_sequence;
    if (plans_->Read(plan_in_.get()) != ipc::ReadStatus::kOk || plan_in_->sequence != plan_seen_)
      throw std::runtime_error("runtime: plan " + std::to_string(plan_seen_) + " missing from planner_plan");
    inbox.Write(plan_in_->plan, plan_in_->stamp_s);
  }
  if (in.records != records_seen_) {
    records_seen_ = in.records;
    if (records_->Read(record_in_.get()) != ipc::ReadStatus::kOk || record_in_->count != records_seen_)
      throw std::runtime_error("runtime: plan record " + std::to_string(records_seen_) +
                               " missing from planner_record");
    planning.AddRemoteRecord(FromMessage(*record_in_));
  }
  planning.SetRemoteStats(in.stats);
}

void ProcessPlanner::ChildMain(Stack& stack, const std::string& session, std::uint64_t beats) {
  int code = 0;
  try {
    ipc::ShmReader<PlannerInputMessage> inputs(ipc::TopicName(session, "planner_input"), kPlannerInputLayout, 10.0,
                                               "PlannerInputMessage");
    // The count before this child makes its topics: the parent sends its first message only
    // once it has attached to them, so no message can be missed.
    const std::uint64_t seen = inputs.published();
    ipc::ShmReader<PlannerImageMessage> images(ipc::TopicName(session, "planner_image"), kPlannerImageLayout, 10.0,
                                               "PlannerImageMessage");
    ipc::ShmWriter<ControllerPlanMessage> plans(ipc::TopicName(session, "planner_plan"), kControllerPlanLayout,
                                                "ControllerPlanMessage");
    ipc::ShmWriter<PlanRecordMessage> records(ipc::TopicName(session, "planner_record"), kPlanRecordLayout,
                                              "PlanRecordMessage");
    ipc::ShmWriter<PlannerOutputMessage> outputs(ipc::TopicName(session, "planner_output"), kPlannerOutputLayout,
                                                 "PlannerOutputMessage");
    ipc::ShmWriter<HeartbeatMessage> heartbeat(ipc::TopicName(session, "planner_heartbeat"), kHeartbeatLayout,
                                               "HeartbeatMessage");
    HeartbeatMessage beat{beats};
    heartbeat.Write(beat, stack.time_s());
    const Mailbox<WorldPlan>& inbox = *stack.plan_inbox();
    const PlanningLoop& planning = *stack.planning();
    auto msg = std::make_unique<PlannerInputMessage>();
    auto image = std::make_unique<PlannerImageMessage>();
    auto plan = std::make_unique<ControllerPlanMessage>();
    auto record = std::make_unique<PlanRecordMessage>();
    PlannerOutputMessage out;
    out.plan_sequence = inbox.sequence();   // what the fork already had
    out.records = planning.records().size();
    long image_seen = -1;
    process_link::StartLoopAllocationCount();   // counted, not claimed zero: a plan allocates
    process_link::ServeInputs(kSpec, inputs, seen, 0, msg.get(), [&](const PlannerInputMessage& in) {
      if (in.has_image && in.image_sequence != image_seen) {
        image_seen = in.image_sequence;
        if (images.Read(image.get()) != ipc::ReadStatus::kOk || image->image.sequence != image_seen)
          throw std::runtime_error("depth frame " + std::to_string(image_seen) + " missing from planner_image");
      }
      stack.RunPlannerCycle(in.t_s, in.estimate, in.sensors, in.has_image ? &image->image : nullptr, in.command_B);
      if (inbox.sequence() != out.plan_sequence) {   // a plan published: before the output that counts it
        out.plan_sequence = inbox.sequence();
        plan->sequence = out.plan_sequence;
        plan->stamp_s = inbox.stamp_s();
        plan->plan = inbox.Latest();
        plans.Write(*plan, plan->stamp_s);
      }
      const std::uint64_t made = planning.records().size();
      if (made != out.records) {   // PlanningLoop::Step makes at most one plan
        if (made != out.records + 1) throw std::logic_error("more than one plan record in one planning cycle");
        out.records = made;
        ToMessage(planning.records().back(), made, record.get());
        records.Write(*record, in.t_s);
      }
      ++beat.count;   // one per planning cycle, as Stack::StepPlanner counts in one process
      beat.loop_allocations = process_link::LoopAllocations();
      heartbeat.Write(beat, in.t_s);
      out.input_sequence = in.sequence;
      out.stats = planning.stats();
      outputs.Write(out, in.t_s);
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: planner process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred
