// TeleopServer: the user-input loop of D 2.3, a TCP server ticking at 40 Hz on its own thread.
// Each tick it accepts, reads every byte the operator sent (FrameParser), keeps the newest
// valid frame, hands it to the robot side through a seqlock (TeleopInput; TeleopCommandSource
// reads it) and replies with the robot's state (TeleopReply, written by the robot side).
//
// One operator at a time (docs/teleop.md "Several clients"): while a connection holds the
// robot, a new one is accepted and closed at once, counted as refused, and the operator is
// told in the next reply. A connection that delivers no valid frame for silent_drop_s is
// closed (a silent client, or one that only sends garbage), so that another may take over.
//
// What is refused and counted (TeleopCounters): malformed bytes (bad magic, version, size,
// CRC, reserved or request bytes), non-finite velocities, sequence numbers that do not
// increase, frames beyond one per tick (a flood: all are checked, only the newest is used).
// Out-of-range velocities are counted and passed on: TeleopSafety clamps them.
//
// The server is the only part that makes system calls; the robot side's reads of its seqlock
// are loads only.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "ipc/local_topic.h"
#include "runtime/loop_timing.h"
#include "teleop/frame_parser.h"
#include "teleop/teleop_frame.h"
#include "teleop/teleop_safety.h"

namespace alphred::teleop {

struct TeleopServerConfig {
  std::string address = "127.0.0.1";   // an IPv4 address to bind; 0.0.0.0 for a handheld on the network
  int port = 0;                         // 0: any free port (tests), see port()
  double period_s = 1.0 / 40.0;         // D 2.3
  double silent_drop_s = 2.0;           // close a connection with no valid frame for this long
  TeleopLimits limits;                  // for counting out-of-range frames
};

struct TeleopCounters {
  std::uint64_t ticks = 0;
  std::uint64_t connections = 0;       // accepted as the operator
  std::uint64_t refused_clients = 0;   // accepted and closed: an operator was connected
  std::uint64_t disconnects = 0;       // the operator closed or failed
  std::uint64_t silent_drops = 0;      // closed by us: no valid frame for silent_drop_s
  std::uint64_t frames_ok = 0;         // valid frames passed on (before flood thinning)
  std::uint64_t malformed = 0;
  std::uint64_t non_finite = 0;
  std::uint64_t stale_sequence = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t flood_frames = 0;      // valid frames beyond the newest of a tick
  std::uint64_t replies_sent = 0;
  std::uint64_t replies_dropped = 0;   // the operator's socket was full
  std::uint64_t rejected() const { return malformed + non_finite + stale_sequence; }
};

// Where the robot side reads the operator's latest input (TeleopCommandSource): the server in
// this process, or the server's own process (app/serve_teleop_process.h). Loads only.
class TeleopInputReader {
 public:
  virtual ~TeleopInputReader() = default;
  virtual ipc::ReadStatus ReadInput(TeleopInput* out) const = 0;
};

class TeleopServer final : public TeleopInputReader {
 public:
  // Binds and listens (std::runtime_error naming the address on failure); Start() runs the loop.
  explicit TeleopServer(const TeleopServerConfig& config);
  ~TeleopServer() override;   // stops the loop, closes every socket
  TeleopServer(const TeleopServer&) = delete;
  TeleopServer& operator=(const TeleopServer&) = delete;

  void Start();
  void Stop();
  int port() const { return port_; }

  // Robot side, any thread: the operator's latest input (loads only), and the state to
  // report (the server fills the sequence, tick, rejected count and refused flag).
  const ipc::LocalTopic<TeleopInput>& input() const { return input_; }
  ipc::ReadStatus ReadInput(TeleopInput* out) const override { return input_.Read(out); }
  void PublishState(const TeleopReply& state, double stamp_s) { state_.Write(state, stamp_s); }

  // A consistent copy of the counters, any thread (published by the server every tick).
  TeleopCounters counters() const;
  // The loop's own schedule (runtime/loop_timing.h); only after Stop().
  LoopTimingStats timing() const { return timing_.Stats(); }
  bool connected() const { return counters().connections > counters().disconnects + counters().silent_drops; }

 private:
  void Loop();
  void Accept(double now_s);
  void Receive(double now_s);
  void Reply();
  void Close(bool silent);

  TeleopServerConfig config_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> running_{false};
  std::thread thread_;
  ipc::LocalTopic<TeleopInput> input_;
  ipc::LocalTopic<TeleopReply> state_;
  ipc::LocalTopic<TeleopCounters> counters_out_;
  // Server thread only:
  TeleopCounters counters_;
  struct Conn {
    int fd = -1;
    std::uint32_t id = 0;
    double last_valid_s = 0.0;   // or the connect time before any frame
    bool any_frame = false;
    std::uint32_t last_sequence = 0;
    std::uint64_t malformed_seen = 0;   // the parser's count already added to counters_
    FrameParser parser;
  } conn_;
  bool refused_since_reply_ = false;
  std::uint32_t next_id_ = 1;
  LoopTiming timing_;
};

}  // namespace alphred::teleop
