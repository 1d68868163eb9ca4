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
    "MpcSolution", "mpc_heartbeat", "mpc_loop", [](MpcRequestMessage* m) { m->sequence = kStop; },
    [](const MpcRequestMessage& m) { return m.sequence == kStop; },
    [](const MpcSolution& m) { return m.request_sequence; }};

}  // namespace

ProcessMpc::ProcessMpc(MpcUnit& unit, double answer_timeout_s) : unit_(unit), proxy_(kSpec, answer_timeout_s) {
  proxy_.Start([&](const std::string& session) { ChildMain(unit_, session); });
  unit_.set_remote(this);
}

ProcessMpc::~ProcessMpc() { unit_.set_remote(nullptr); }   // then the proxy sends the stop and reaps

void ProcessMpc::RequestPosted() {
  // killed or stopped (a fault): the request stays unanswered
  if (!proxy_.child().alive() || proxy_.child().paused()) return;
  const Mailbox<MpcRequest>& box = unit_.request();
  MpcRequestMessage& out = proxy_.out();
  out.sequence = box.sequence();
  out.request = box.Latest();
  double stamp = 0.0;
  const MpcSolution& in = proxy_.Ask(out.sequence, box.stamp_s(), &stamp);
  DeliverOnce(in, stamp);
}

void ProcessMpc::Poll() {
  if (!proxy_.is_free_running() || !proxy_.child().alive() || proxy_.child().paused()) return;
  double stamp = 0.0;
  const MpcSolution& in = proxy_.Poll(&stamp);
  DeliverOnce(in, stamp);
}

void ProcessMpc::DeliverOnce(const MpcSolution& in, double stamp_s) {
  // Lockstep: always the request's answer. Free-running: the latest solution, delivered once.
  if (in.request_sequence == 0 || in.request_sequence == delivered_) return;
  delivered_ = in.request_sequence;
  unit_.Deliver(in, stamp_s);
}

void ProcessMpc::ChildMain(MpcUnit& unit, const std::string& session) {
  int code = 0;
  try {
    ipc::ShmReader<MpcRequestMessage> requests(ipc::TopicName(session, "mpc_request"), kMpcRequestLayout, 10.0,
                                               "MpcRequestMessage");
    // The count before this child makes its topics: the parent sends its first message only
    // once it has attached to them, so no message can be missed (read after them, the count
    // could already hold the first one, which would never be answered).
    const std::uint64_t seen = requests.published();
    ipc::ShmWriter<MpcSolution> solutions(ipc::TopicName(session, "mpc_solution"), kMpcSolutionLayout, "MpcSolution");
    ipc::ShmWriter<HeartbeatMessage> heartbeat(ipc::TopicName(session, "mpc_heartbeat"), kHeartbeatLayout,
                                               "HeartbeatMessage");
    auto msg = std::make_unique<MpcRequestMessage>();
    HeartbeatMessage beat;
    heartbeat.Write(beat, 0.0);
    process_link::StartLoopAllocationCount();   // start-up done: the loop allocates nothing
    auto solve = [&](const MpcRequestMessage& in) {
      const MpcSolution& s = unit.Solve(in.request, in.sequence);
      ++beat.count;   // one per solve; the safety layer's MPC beat stays the answer (heartbeat.h)
      beat.loop_allocations = process_link::LoopAllocations();
      heartbeat.Write(beat, in.request.t_s);
      solutions.Write(s, in.request.t_s);
    };
    // The request the fork already had is not solved again.
    process_link::ServeInputsAt(kSpec, session, requests, seen, unit.request().sequence(), msg.get(),
                                process_link::free_running().mpc_hz, solve);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: MPC process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred
