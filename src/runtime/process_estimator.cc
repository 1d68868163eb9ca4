#include "runtime/process_estimator.h"

#include <unistd.h>

#include <cstdio>

namespace alphred {
namespace {

constexpr const char* kWhat = "estimator";

const process_link::ProxySpec<EstimatorInputMessage, EstimateMessage> kSpec{
    kWhat, "est", "estimator_input", kEstimatorInputLayout, "EstimatorInputMessage", "estimate", kEstimateLayout,
    "EstimateMessage", "estimator_heartbeat", "estimator_loop",
    [](EstimatorInputMessage* m) {
      m->op = EstimatorOp::kStop;
      ++m->sequence;
    },
    [](const EstimatorInputMessage& m) { return m.op == EstimatorOp::kStop; },
    [](const EstimateMessage& m) { return m.input_sequence; }};

}  // namespace

ProcessEstimator::ProcessEstimator(StateEstimator& estimator, std::uint64_t beats_so_far, double answer_timeout_s)
    : estimator_(estimator), proxy_(kSpec, answer_timeout_s, beats_so_far) {
  EstimateMessage& first = proxy_.answer();
  first.state = estimator_.state();
  first.has_covariance = estimator_.BodyCovariance(&first.P);
  proxy_.Start([&](const std::string& session) { ChildMain(estimator_, session, beats_so_far); });
}

ProcessEstimator::~ProcessEstimator() = default;   // the proxy sends the stop and reaps

void ProcessEstimator::Update(const EstimatorInput& in) {
  // killed or stopped (a fault): no estimate, no beat
  if (!proxy_.child().alive() || proxy_.child().paused()) return;
  EstimatorInputMessage& out = proxy_.out();
  out.op = EstimatorOp::kUpdate;
  out.sensors = *in.sensors;
  out.has_truth = in.truth != nullptr;
  if (in.truth) out.truth = *in.truth;
  out.contact_probability = in.contact_probability;
  out.body_still = in.body_still;
  out.body_parked = in.body_parked;
  Exchange();
}

bool ProcessEstimator::ReanchorHeight(double feet_z_W_m) {
  if (!proxy_.child().alive() || proxy_.child().paused()) return false;
  EstimatorInputMessage& out = proxy_.out();
  out.op = EstimatorOp::kReanchorHeight;
  ++out.reanchors;
  out.feet_z_W_m = feet_z_W_m;
  Exchange();
  return true;
}

bool ProcessEstimator::BodyCovariance(BodyCov* P) const {
  const EstimateMessage& in = proxy_.answer();
  if (!in.has_covariance) return false;
  *P = in.P;
  return true;
}

void ProcessEstimator::Exchange() {
  EstimatorInputMessage& out = proxy_.out();
  ++out.sequence;
  proxy_.Ask(out.sequence, out.sensors.t_s);
}

void ProcessEstimator::ChildMain(StateEstimator& estimator, const std::string& session, std::uint64_t beats) {
  int code = 0;
  try {
    ipc::ShmReader<EstimatorInputMessage> inputs(ipc::TopicName(session, "estimator_input"), kEstimatorInputLayout,
                                                 10.0, "EstimatorInputMessage");
    // The count before this child makes its topics: the parent sends its first message only
    // once it has attached to them, so no message can be missed (read after them, the count
    // could already hold the first one, which would never be answered).
    const std::uint64_t seen = inputs.published();
    ipc::ShmWriter<EstimateMessage> estimates(ipc::TopicName(session, "estimate"), kEstimateLayout, "EstimateMessage");
    ipc::ShmWriter<HeartbeatMessage> heartbeat(ipc::TopicName(session, "estimator_heartbeat"), kHeartbeatLayout,
                                               "HeartbeatMessage");
    HeartbeatMessage beat{beats};
    heartbeat.Write(beat, estimator.state().t_s);
    auto msg = std::make_unique<EstimatorInputMessage>();
    auto out = std::make_unique<EstimateMessage>();
    process_link::StartLoopAllocationCount();   // start-up done: the loop allocates nothing
    std::uint64_t reanchors = 0;   // the re-anchors done (EstimatorInputMessage::reanchors)
    const double rate_hz = process_link::free_running().estimator_hz;
    auto serve = [&](const EstimatorInputMessage& in) {
      if (in.reanchors != reanchors) {
        reanchors = in.reanchors;
        estimator.ReanchorHeight(in.feet_z_W_m);
      }
      if (in.op == EstimatorOp::kUpdate) {
        ++beat.count;   // one per estimate published, as Stack::StepEstimator counts in one process
        EstimatorInput update;
        update.sensors = &in.sensors;
        update.truth = in.has_truth ? &in.truth : nullptr;
        update.contact_probability = in.contact_probability;
        update.body_still = in.body_still;
        update.body_parked = in.body_parked;
        estimator.Update(update);
        beat.loop_allocations = process_link::LoopAllocations();
        heartbeat.Write(beat, in.sensors.t_s);
      }
      out->input_sequence = in.sequence;
      out->state = estimator.state();
      out->has_covariance = estimator.BodyCovariance(&out->P);
      estimates.Write(*out, out->state.t_s);
    };
    process_link::ServeInputsAt(kSpec, session, inputs, seen, 0, msg.get(), rate_hz, serve);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: estimator process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred
