#include "runtime/process_mpc.h"

#include <unistd.h>

#include <cstdio>
#include <limits>
#include <stdexcept>

namespace alphred {
namespace {

constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();
constexpr const char* kWhat = "MPC";

const process_link::ProxySpec<MpcRequestMessage, MpcSolution> kSpec{
    kWhat, "mpc", "mpc_request", kMpcRequestLayout, "MpcRequestMessage", "mpc_solution", kMpcSolutionLayout,
    "MpcSolution", "mpc_heartbeat", [](MpcRequestMessage* m) { m->sequence = kStop; },
    [](const MpcSolution& m) { return m.request_sequence; }};

}  // namespace

ProcessMpc::ProcessMpc(MpcUnit& unit, double answer_timeout_s) : unit_(unit), proxy_(kSpec, answer_timeout_s) {
  proxy_.Start([&](const std::string& session) { ChildMain(unit_, session); });
  unit_.set_remote(this);
}

ProcessMpc::~ProcessMpc() { unit_.set_remote(nullptr); }   // then the proxy sends the stop and reaps

void ProcessMpc::RequestPosted() {
  if (!alive() || paused()) return;   // killed or stopped (a fault): the request stays unanswered
  const Mailbox<MpcRequest>& box = unit_.request();
  MpcRequestMessage& out = proxy_.out();
  out.sequence = box.sequence();
  out.request = box.Latest();
  double stamp = 0.0;
  const MpcSolution& in = proxy_.Ask(out.sequence, box.stamp_s(), &stamp);
  unit_.Deliver(in, stamp);
}

void ProcessMpc::ChildMain(MpcUnit& unit, const std::string& session) {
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
