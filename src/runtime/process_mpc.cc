#include "runtime/process_mpc.h"

#include <unistd.h>

#include <cstdio>
#include <limits>
#include <stdexcept>

namespace alphred {
namespace {

constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();
constexpr const char* kWhat = "MPC";

}  // namespace

ProcessMpc::ProcessMpc(MpcUnit& unit, double answer_timeout_s)
    : unit_(unit),
      answer_timeout_s_(answer_timeout_s),
      child_(process_link::NewSession("mpc"), {"mpc_solution", "mpc_heartbeat"}),
      out_(std::make_unique<MpcRequestMessage>()),
      in_(std::make_unique<MpcSolution>()) {
  requests_ = std::make_unique<ipc::ShmWriter<MpcRequestMessage>>(ipc::TopicName(child_.session(), "mpc_request"),
                                                                   kMpcRequestLayout, "MpcRequestMessage");
  if (child_.Fork(kWhat)) ChildMain(unit_, child_.session(), 0);
  try {
    solutions_ =
        process_link::AttachToChild<MpcSolution>(child_, "mpc_solution", kMpcSolutionLayout, 10.0, "MpcSolution", kWhat);
    heartbeat_ = process_link::AttachToChild<HeartbeatMessage>(child_, "mpc_heartbeat", kHeartbeatLayout, 10.0,
                                                               "HeartbeatMessage", kWhat);
  } catch (...) {
    child_.Stop(0.0);   // the topics it made before the failure (mpc_solution) go with it
    throw;
  }
  unit_.set_remote(this);
}

ProcessMpc::~ProcessMpc() {
  unit_.set_remote(nullptr);
  if (child_.alive()) {
    out_->sequence = kStop;
    requests_->Write(*out_, 0.0);
  }
  child_.Stop(2.0);
}

std::int64_t ProcessMpc::loop_allocations() const {
  HeartbeatMessage m;
  if (heartbeat_ && heartbeat_->Read(&m) == ipc::ReadStatus::kOk) beat_ = m;
  return beat_.loop_allocations;
}

void ProcessMpc::RequestPosted() {
  if (!child_.alive() || child_.paused()) return;   // killed or stopped (a fault): the request stays unanswered
  const Mailbox<MpcRequest>& box = unit_.request();
  const ipc::ShmReader<MpcSolution>& solutions = *solutions_;
  const std::uint64_t before = solutions.published();   // before asking; polls copy only a newer message
  out_->sequence = box.sequence();
  out_->request = box.Latest();
  requests_->Write(*out_, box.stamp_s());
  const std::uint64_t asked = out_->sequence;
  MpcSolution* in = in_.get();
  double stamp = 0.0;
  process_link::WaitFor(
      [&] {
        return solutions.published() > before && solutions.Read(in, &stamp) == ipc::ReadStatus::kOk &&
               in->request_sequence == asked;
      },
      child_.pid_slot(), answer_timeout_s_, kWhat);
  unit_.Deliver(*in_, stamp);
}

void ProcessMpc::ChildMain(MpcUnit& unit, const std::string& session, pid_t /*parent*/) {
  int code = 0;
  try {
    ipc::ShmReader<MpcRequestMessage> requests(ipc::TopicName(session, "mpc_request"), kMpcRequestLayout, 10.0,
                                               "MpcRequestMessage");
    // The count before this child makes its topics: the parent sends its first message only
    // once it has attached to them, so no message can be missed (read after them, the count
    // could already hold the first one, which would never be answered).
    std::uint64_t seen = requests.published();   // polls read the count, copy only a new message
    ipc::ShmWriter<MpcSolution> solutions(ipc::TopicName(session, "mpc_solution"), kMpcSolutionLayout, "MpcSolution");
    ipc::ShmWriter<HeartbeatMessage> heartbeat(ipc::TopicName(session, "mpc_heartbeat"), kHeartbeatLayout,
                                               "HeartbeatMessage");
    auto msg = std::make_unique<MpcRequestMessage>();
    std::uint64_t solved = unit.request().sequence();   // what the fork already had
    double stamp = 0.0;
    HeartbeatMessage beat;
    heartbeat.Write(beat, 0.0);
    process_link::StartLoopAllocationCount();   // start-up done: the loop allocates nothing
    for (int polls = 0;; ++polls) {
      std::uint64_t count = 0;
      if (requests.published() != seen && requests.Read(msg.get(), &stamp, &count) == ipc::ReadStatus::kOk &&
          msg->sequence != solved) {
        seen = count;
        if (msg->sequence == kStop) break;
        const MpcSolution& s = unit.Solve(msg->request, msg->sequence);
        ++beat.count;   // one per solve; the safety layer's MPC beat stays the answer (heartbeat.h)
        beat.loop_allocations = process_link::LoopAllocations();
        heartbeat.Write(beat, msg->request.t_s);
        solutions.Write(s, msg->request.t_s);
        solved = msg->sequence;
        polls = 0;
        continue;
      }
      if (polls >= 2000) process_link::Nap();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: MPC process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred
