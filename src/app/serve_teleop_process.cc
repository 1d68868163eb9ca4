#include "app/serve_teleop_process.h"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "runtime/process_link.h"

namespace alphred::app {
namespace {

constexpr const char* kWhat = "teleop server";
constexpr double kAttachS = 10.0;
constexpr long kBridgeNs = 1000000;   // 1 ms: a small part of the 25 ms frame period

void Publish(ipc::ShmWriter<TeleopStatusMessage>& status, const TeleopStatusMessage& m) {
  status.Write(m, process_link::MonotonicNowS());
}

}  // namespace

TeleopServerProcess::TeleopServerProcess(const teleop::TeleopServerConfig& config)
    : child_(process_link::NewSession("tel"), {"teleop_status", "teleop_input"}) {
  const std::string& session = child_.session();
  state_ = std::make_unique<ipc::ShmWriter<teleop::TeleopReply>>(ipc::TopicName(session, "teleop_state"),
                                                                  kTeleopStateLayout, "TeleopReply");
  control_ = std::make_unique<ipc::ShmWriter<TeleopControlMessage>>(ipc::TopicName(session, "teleop_control"),
                                                                     kTeleopControlLayout, "TeleopControlMessage");
  control_->Write(TeleopControlMessage{}, 0.0);
  if (child_.Fork(kWhat)) ChildMain(config, session);
  try {
    status_ = process_link::AttachToChild<TeleopStatusMessage>(child_, "teleop_status", kTeleopStatusLayout, kAttachS,
                                                               "TeleopStatusMessage", kWhat);
    TeleopStatusMessage* m = &last_;
    const ipc::ShmReader<TeleopStatusMessage>& status = *status_;
    process_link::WaitFor([&] { return status.Read(m) == ipc::ReadStatus::kOk && (m->port > 0 || m->failed); },
                          child_.pid_slot(), kAttachS, kWhat);
    if (last_.failed) throw std::runtime_error(last_.error);
    port_ = last_.port;
    input_ = process_link::AttachToChild<teleop::TeleopInput>(child_, "teleop_input", kTeleopInputLayout, kAttachS,
                                                              "TeleopInput", kWhat);
  } catch (...) {
    child_.Stop(0.0);   // the topics it made before the failure go with it
    stopped_ = true;
    throw;
  }
}

TeleopServerProcess::~TeleopServerProcess() { Stop(); }

void TeleopServerProcess::Start() {
  TeleopControlMessage c;
  c.start = true;
  control_->Write(c, process_link::MonotonicNowS());
}

void TeleopServerProcess::Stop() {
  if (stopped_) return;
  stopped_ = true;
  final_ = last_;
  if (!child_.alive()) {
    child_.Stop(0.0);
    return;
  }
  TeleopControlMessage c;
  c.start = true;
  c.stop = true;
  control_->Write(c, process_link::MonotonicNowS());
  TeleopStatusMessage* m = &final_;
  const ipc::ShmReader<TeleopStatusMessage>& status = *status_;
  try {
    process_link::WaitFor([&] { return status.Read(m) == ipc::ReadStatus::kOk && m->stopped; }, child_.pid_slot(),
                          5.0, kWhat);
  } catch (const std::runtime_error& e) {   // died or late: its last counters stand, no timing
    std::fprintf(stderr, "alphred serve: %s\n", e.what());
  }
  child_.Stop(2.0);
}

void TeleopServerProcess::Kill(double t_s) {
  if (!child_.alive()) return;
  counters();   // the last counters it bridged
  child_.Kill(t_s);
}

HeartbeatMessage TeleopServerProcess::beat() const {
  counters();   // reads the status
  return stopped_ ? final_.beat : last_.beat;
}

teleop::TeleopCounters TeleopServerProcess::counters() const {
  if (stopped_) return final_.counters;
  TeleopStatusMessage m;
  if (status_->Read(&m) == ipc::ReadStatus::kOk) last_ = m;
  return last_.counters;
}

void TeleopServerProcess::ChildMain(const teleop::TeleopServerConfig& config, const std::string& session) {
  int code = 0;
  try {
    ipc::ShmWriter<TeleopStatusMessage> status(ipc::TopicName(session, "teleop_status"), kTeleopStatusLayout,
                                               "TeleopStatusMessage");
    ipc::ShmReader<TeleopControlMessage> control(ipc::TopicName(session, "teleop_control"), kTeleopControlLayout,
                                                 kAttachS, "TeleopControlMessage");
    ipc::ShmReader<teleop::TeleopReply> state(ipc::TopicName(session, "teleop_state"), kTeleopStateLayout, kAttachS,
                                              "TeleopReply");
    TeleopStatusMessage st;
    std::unique_ptr<teleop::TeleopServer> server;
    try {
      server = std::make_unique<teleop::TeleopServer>(config);
    } catch (const std::runtime_error& e) {
      st.failed = true;
      std::snprintf(st.error, sizeof(st.error), "%s", e.what());
      Publish(status, st);
      _exit(1);
    }
    ipc::ShmWriter<teleop::TeleopInput> input(ipc::TopicName(session, "teleop_input"), kTeleopInputLayout, "TeleopInput");
    input.Write(teleop::TeleopInput{}, 0.0);   // nobody connected yet
    st.port = server->port();
    Publish(status, st);
    bool started = false;
    std::uint64_t input_seen = 0, state_seen = 0;
    teleop::TeleopInput in;
    teleop::TeleopReply reply;
    TeleopControlMessage c;
    timespec next;
    clock_gettime(CLOCK_MONOTONIC, &next);
    for (;;) {
      if (control.Read(&c) == ipc::ReadStatus::kOk) {
        if (c.start && !started) {
          server->Start();
          started = true;
          process_link::StartLoopAllocationCount();   // its thread runs: from here on, nothing allocates
        }
        if (c.stop) break;
      }
      std::uint64_t count = 0;
      if (server->input().Read(&in, nullptr, &count) == ipc::ReadStatus::kOk && count != input_seen) {
        input_seen = count;
        input.Write(in, in.rx_s);
      }
      double stamp = 0.0;
      if (state.Read(&reply, &stamp, &count) == ipc::ReadStatus::kOk && count != state_seen) {
        state_seen = count;
        server->PublishState(reply, stamp);
      }
      st.counters = server->counters();
      ++st.beat.count;
      st.beat.loop_allocations = started ? process_link::LoopAllocations() : -1;
      Publish(status, st);
      next.tv_nsec += kBridgeNs;
      if (next.tv_nsec >= 1000000000L) {
        next.tv_nsec -= 1000000000L;
        ++next.tv_sec;
      }
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    }
    server->Stop();
    st.counters = server->counters();
    st.timing = server->timing();
    st.stopped = true;
    Publish(status, st);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: %s process: %s\n", kWhat, e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred::app
