// TeleopServerProcess: the teleop server (teleop/teleop_server.h, D 2.3's 40 Hz user-input
// loop) in its own process, so that nothing the operator's side does (a socket that blocks, a
// flood, a crash of the server) can stall the HAL's process (`alphred serve --teleop`,
// docs/runtime.md). Forked before the simulation (a small image, before any thread starts);
// the child binds, serves and bridges every 1 ms over shared memory:
//   "teleop_input"    child -> HAL   the operator's latest input (TeleopInput, as the server's
//                                    seqlock holds it; its rx_s is CLOCK_MONOTONIC, one clock
//                                    for both processes)
//   "teleop_state"    HAL -> child   the robot's state for the replies (TeleopReply)
//   "teleop_status"   child -> HAL   the port bound (or why not), the counters, the bridge's
//                                    heartbeat (one beat per 1 ms bridge cycle, with the
//                                    process's allocations since its server started: a test's
//                                    probe, process_link::SetChildAllocationProbe), at the end
//                                    the loop's timing
//   "teleop_control"  HAL -> child   start, stop
// The HAL side (ReadInput, PublishState, counters) is loads and stores only. A server that dies
// reads as no operator: its input topic stops changing, TeleopSafety ages the last frame out
// (0.5 s: the stop) and the operator's connection is gone with the process.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <string>

#include "ipc/shm_topic.h"
#include "runtime/heartbeat.h"
#include "runtime/loop_timing.h"
#include "runtime/process_link.h"
#include "teleop/teleop_server.h"

namespace alphred::app {

struct TeleopStatusMessage {
  int port = 0;          // bound (0: not yet)
  bool failed = false;   // could not bind: error holds why
  char error[240] = {};
  teleop::TeleopCounters counters;
  HeartbeatMessage beat;   // bridge cycles; loop_allocations from the server's start (-1: not counted)
  bool stopped = false;  // the loop has ended: timing is final
  LoopTimingStats timing;
};

struct TeleopControlMessage {
  bool start = false;
  bool stop = false;
};

// Every message here (and TeleopInput, TeleopReply) is trivially copyable: ipc::ShmCopyable.
inline constexpr std::uint32_t kTeleopInputLayout = 1;     // bump with TeleopInput / TeleopFrame
inline constexpr std::uint32_t kTeleopStateLayout = 1;     // bump with TeleopReply
inline constexpr std::uint32_t kTeleopStatusLayout = 2;    // bump with TeleopCounters / LoopTimingStats / HeartbeatMessage / this
inline constexpr std::uint32_t kTeleopControlLayout = 1;

class TeleopServerProcess final : public teleop::TeleopInputReader {
 public:
  // Forks the server's process and waits (up to 10 s) for it to bind: std::runtime_error with
  // the server's own message when it cannot (an address in use, a bad address).
  explicit TeleopServerProcess(const teleop::TeleopServerConfig& config);
  ~TeleopServerProcess() override;   // stops (if not yet) and reaps
  TeleopServerProcess(const TeleopServerProcess&) = delete;
  TeleopServerProcess& operator=(const TeleopServerProcess&) = delete;

  void Start();   // the server's loop starts accepting
  void Stop();    // ends its loop, keeps its final counters and timing, reaps the process
  // Fault injection (`kill process: teleop`): SIGKILL and reap. Its input then stops changing
  // (the command source reads no operator) and its timing is lost (counters: the last bridged).
  void Kill(double t_s);
  // Fault injection (`stall process: teleop`): SIGSTOP / SIGCONT, as the stack's children. Its
  // input stops changing meanwhile (the teleop rules ramp the command to zero, then stop) and
  // its operator's frames wait in the socket.
  void Pause(bool paused) { child_.Pause(paused); }
  bool paused() const { return child_.paused(); }
  bool alive() const { return child_.alive(); }
  pid_t killed_pid() const { return child_.killed_pid(); }   // -1: none
  double killed_s() const { return child_.killed_s(); }
  int port() const { return port_; }
  pid_t child() const { return child_.pid(); }

  // Robot side: loads and stores only.
  ipc::ReadStatus ReadInput(teleop::TeleopInput* out) const override { return input_->Read(out); }
  void PublishState(const teleop::TeleopReply& state, double stamp_s) { state_->Write(state, stamp_s); }
  teleop::TeleopCounters counters() const;
  // The bridge's heartbeat as last published (after Stop(): the final one): its count and the
  // process's allocations since its server started (-1: not counted).
  HeartbeatMessage beat() const;
  LoopTimingStats timing() const { return final_.timing; }   // after Stop()

 private:
  [[noreturn]] static void ChildMain(const teleop::TeleopServerConfig& config, const std::string& session);

  process_link::Child child_;
  int port_ = 0;
  std::unique_ptr<ipc::ShmWriter<teleop::TeleopReply>> state_;
  std::unique_ptr<ipc::ShmWriter<TeleopControlMessage>> control_;
  std::unique_ptr<ipc::ShmReader<teleop::TeleopInput>> input_;
  std::unique_ptr<ipc::ShmReader<TeleopStatusMessage>> status_;
  mutable TeleopStatusMessage last_;   // the last status read
  TeleopStatusMessage final_;
  bool stopped_ = false;
};

}  // namespace alphred::app
