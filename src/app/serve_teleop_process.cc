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
    : session_(process_link::NewSession("tel")) {
  state_ = std::make_unique<ipc::ShmWriter<teleop::TeleopReply>>(ipc::TopicName(session_, "teleop_state"),
                                                                  kTeleopStateLayout, "TeleopReply");
  control_ = std::make_unique<ipc::ShmWriter<TeleopControlMessage>>(ipc::TopicName(session_, "teleop_control"),
                                                                     kTeleopControlLayout, "TeleopControlMessage");
  control_->Write(TeleopControlMessage{}, 0.0);
  child_ = process_link::ForkChild(kWhat);
  if (child_ == 0) ChildMain(config, session_);
  try {
    status_ = std::make_unique<ipc::ShmReader<TeleopStatusMessage>>(ipc::TopicName(session_, "teleop_status"),
                                                                    kTeleopStatusLayout, kAttachS, "TeleopStatusMessage");
    TeleopStatusMessage* m = &last_;
    const ipc::ShmReader<TeleopStatusMessage>& status = *status_;
    process_link::WaitFor([&] { return status.Read(m) == ipc::ReadStatus::kOk && (m->port > 0 || m->failed); },
                          &child_, kAttachS, kWhat);
    if (last_.failed) throw std::runtime_error(last_.error);
    port_ = last_.port;
    input_ = std::make_unique<ipc::ShmReader<teleop::TeleopInput>>(ipc::TopicName(session_, "teleop_input"),
                                                                   kTeleopInputLayout, kAttachS, "TeleopInput");
  } catch (...) {
    process_link::KillAndReap(child_);
    child_ = -1;
    for (const char* topic : {"teleop_status", "teleop_input"}) ipc::ShmSegment::Unlink(ipc::TopicName(session_, topic));
    throw;
  }
}

TeleopServerProcess::~TeleopServerProcess() {
  Stop();
  for (const char* topic : {"teleop_status", "teleop_input"}) ipc::ShmSegment::Unlink(ipc::TopicName(session_, topic));
}

void TeleopServerProcess::Start() {
  TeleopControlMessage c;
  c.start = true;
  control_->Write(c, process_link::MonotonicNowS());
}

void TeleopServerProcess::Stop() {
  if (stopped_) return;
  stopped_ = true;
  final_ = last_;
  if (child_ <= 0) return;
  TeleopControlMessage c;
  c.start = true;
  c.stop = true;
  control_->Write(c, process_link::MonotonicNowS());
  TeleopStatusMessage* m = &final_;
  const ipc::ShmReader<TeleopStatusMessage>& status = *status_;
  try {
    process_link::WaitFor([&] { return status.Read(m) == ipc::ReadStatus::kOk && m->stopped; }, &child_, 5.0, kWhat);
  } catch (const std::runtime_error& e) {   // died or late: its last counters stand, no timing
    std::fprintf(stderr, "alphred serve: %s\n", e.what());
  }
  process_link::Reap(child_, 2.0);
  child_ = -1;
}

void TeleopServerProcess::Kill(double t_s) {
  if (child_ <= 0) return;
  counters();   // the last counters it bridged
  process_link::KillAndReap(child_);
  killed_pid_ = child_;
  killed_s_ = t_s;
  child_ = -1;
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
