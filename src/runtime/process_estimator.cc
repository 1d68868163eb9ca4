#include "runtime/process_estimator.h"

#include <unistd.h>

#include <cstdio>

namespace alphred {
namespace {

constexpr const char* kWhat = "estimator";

}  // namespace

ProcessEstimator::ProcessEstimator(StateEstimator& estimator, std::uint64_t beats_so_far, double answer_timeout_s)
    : estimator_(estimator),
      answer_timeout_s_(answer_timeout_s),
      child_(process_link::NewSession("est"), {"estimate", "estimator_heartbeat"}),
      out_(std::make_unique<EstimatorInputMessage>()),
      in_(std::make_unique<EstimateMessage>()) {
  beat_.count = beats_so_far;
  in_->state = estimator_.state();
  in_->has_covariance = estimator_.BodyCovariance(&in_->P);
  inputs_ = std::make_unique<ipc::ShmWriter<EstimatorInputMessage>>(
      ipc::TopicName(child_.session(), "estimator_input"), kEstimatorInputLayout, "EstimatorInputMessage");
  if (child_.Fork(kWhat)) ChildMain(estimator_, child_.session(), beats_so_far);
  try {
    estimates_ =
        process_link::AttachToChild<EstimateMessage>(child_, "estimate", kEstimateLayout, 10.0, "EstimateMessage", kWhat);
    heartbeat_ = process_link::AttachToChild<HeartbeatMessage>(child_, "estimator_heartbeat", kHeartbeatLayout, 10.0,
                                                               "HeartbeatMessage", kWhat);
  } catch (...) {
    child_.Stop(0.0);   // the topics it made before the failure go with it
    throw;
  }
}

ProcessEstimator::~ProcessEstimator() {
  if (child_.alive()) {
    out_->op = EstimatorOp::kStop;
    ++out_->sequence;
    inputs_->Write(*out_, 0.0);
  }
  child_.Stop(2.0);
}

void ProcessEstimator::Update(const EstimatorInput& in) {
  if (!child_.alive() || child_.paused()) return;   // killed or stopped (a fault): no estimate, no beat
  out_->op = EstimatorOp::kUpdate;
  out_->sensors = *in.sensors;
  out_->has_truth = in.truth != nullptr;
  if (in.truth) out_->truth = *in.truth;
  out_->contact_probability = in.contact_probability;
  Exchange();
}

bool ProcessEstimator::ReanchorHeight(double feet_z_W_m) {
  if (!child_.alive() || child_.paused()) return false;
  out_->op = EstimatorOp::kReanchorHeight;
  out_->feet_z_W_m = feet_z_W_m;
  Exchange();
  return true;
}

bool ProcessEstimator::BodyCovariance(BodyCov* P) const {
  if (!in_->has_covariance) return false;
  *P = in_->P;
  return true;
}

std::uint64_t ProcessEstimator::beats() const {
  HeartbeatMessage m;
  if (heartbeat_ && heartbeat_->Read(&m) == ipc::ReadStatus::kOk) beat_ = m;
  return beat_.count;
}

std::int64_t ProcessEstimator::loop_allocations() const {
  beats();
  return beat_.loop_allocations;
}

void ProcessEstimator::Exchange() {
  const ipc::ShmReader<EstimateMessage>& estimates = *estimates_;
  const std::uint64_t before = estimates.published();   // before asking; polls copy only a newer message
  ++out_->sequence;
  inputs_->Write(*out_, out_->sensors.t_s);
  const std::uint64_t asked = out_->sequence;
  EstimateMessage* in = in_.get();
  process_link::WaitFor(
      [&] {
        return estimates.published() > before && estimates.Read(in) == ipc::ReadStatus::kOk &&
               in->input_sequence == asked;
      },
      child_.pid_slot(), answer_timeout_s_, kWhat);
}

void ProcessEstimator::ChildMain(StateEstimator& estimator, const std::string& session, std::uint64_t beats) {
  int code = 0;
  try {
    ipc::ShmReader<EstimatorInputMessage> inputs(ipc::TopicName(session, "estimator_input"), kEstimatorInputLayout,
                                                 10.0, "EstimatorInputMessage");
    // The count before this child makes its topics: the parent sends its first message only
    // once it has attached to them, so no message can be missed (read after them, the count
    // could already hold the first one, which would never be answered).
    std::uint64_t seen = inputs.published();   // polls read the count, copy only a new message
    ipc::ShmWriter<EstimateMessage> estimates(ipc::TopicName(session, "estimate"), kEstimateLayout, "EstimateMessage");
    ipc::ShmWriter<HeartbeatMessage> heartbeat(ipc::TopicName(session, "estimator_heartbeat"), kHeartbeatLayout,
                                               "HeartbeatMessage");
    HeartbeatMessage beat{beats};
    heartbeat.Write(beat, estimator.state().t_s);
    auto msg = std::make_unique<EstimatorInputMessage>();
    auto out = std::make_unique<EstimateMessage>();
    std::uint64_t handled = 0;   // the parent's sequence numbers start at 1
    process_link::StartLoopAllocationCount();   // start-up done: the loop allocates nothing
    for (int polls = 0;; ++polls) {
      std::uint64_t count = 0;
      if (inputs.published() == seen || inputs.Read(msg.get(), nullptr, &count) != ipc::ReadStatus::kOk ||
          msg->sequence == handled) {
        if (polls >= 2000) process_link::Nap();
        continue;
      }
      seen = count;
      polls = 0;
      handled = msg->sequence;
      if (msg->op == EstimatorOp::kStop) break;
      if (msg->op == EstimatorOp::kReanchorHeight) {
        estimator.ReanchorHeight(msg->feet_z_W_m);
      } else {
        ++beat.count;   // one per estimate published, as Stack::StepEstimator counts in one process
        EstimatorInput in;
        in.sensors = &msg->sensors;
        in.truth = msg->has_truth ? &msg->truth : nullptr;
        in.contact_probability = msg->contact_probability;
        estimator.Update(in);
        beat.loop_allocations = process_link::LoopAllocations();
        heartbeat.Write(beat, msg->sensors.t_s);
      }
      out->input_sequence = msg->sequence;
      out->state = estimator.state();
      out->has_covariance = estimator.BodyCovariance(&out->P);
      estimates.Write(*out, out->state.t_s);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: estimator process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred
