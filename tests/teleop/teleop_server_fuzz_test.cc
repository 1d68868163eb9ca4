// The teleop server against a hostile operator on 127.0.0.1 (issue 14 "Bad teleop input"),
// bounded in count (1000 seeded actions) and time (20 s): valid frames with out-of-range
// velocities, NaN velocities, garbage, corrupted and truncated frames, repeated sequence
// numbers, floods, second clients, a silent client. The server must stay up, count each kind
// exactly as the test counts what it sent, and the command the robot side reads must stay
// finite and within the documented limits throughout.
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "teleop/teleop_command_source.h"
#include "teleop/teleop_server.h"
#include "teleop_test_client.h"

namespace alphred::teleop {
namespace {

using testing::Client;

struct Expected {
  std::uint64_t ok = 0, out_of_range = 0, non_finite = 0, stale = 0, malformed = 0, refused = 0;
};

// The robot side: polls the command source like the stack does, and watches every command.
class RobotSide {
 public:
  RobotSide(TeleopServer& server, const TeleopLimits& limits) : server_(server), source_(server, limits), limits_(limits) {
    thread_ = std::thread([this] { Loop(); });
  }
  ~RobotSide() {
    stop_ = true;
    thread_.join();
  }
  long violations() const { return violations_; }
  long polls() const { return polls_; }
  TeleopState state() const { return state_; }

 private:
  void Loop() {
    double t = 0;
    while (!stop_) {
      const ControlCommand& c = source_.Poll(t);
      const VelocityCommand& v = c.velocity;
      const bool bad = !std::isfinite(v.vx_mps) || !std::isfinite(v.vy_mps) || !std::isfinite(v.yaw_rate_radps) ||
                       std::abs(v.vx_mps) > limits_.vx_max_mps || std::abs(v.vy_mps) > limits_.vy_max_mps ||
                       std::abs(v.yaw_rate_radps) > limits_.yaw_rate_max_radps;
      if (bad) ++violations_;
      state_ = source_.safety().state();
      TeleopReply r;
      r.t_s = static_cast<float>(t);
      r.state = state_;
      r.commanded_vx_mps = static_cast<float>(v.vx_mps);
      server_.PublishState(r, t);
      ++polls_;
      t += 0.001;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  TeleopServer& server_;
  TeleopCommandSource source_;
  TeleopLimits limits_;
  std::atomic<bool> stop_{false};
  std::atomic<long> violations_{0}, polls_{0};
  std::atomic<TeleopState> state_{TeleopState::kNoClient};
  std::thread thread_;
};

// Waits (bounded) until the server's counters satisfy `done`.
template <class F>
bool WaitFor(const TeleopServer& s, F done, double timeout_s = 5.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (done(s.counters())) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done(s.counters());
}

TEST(TeleopServerFuzz, HostileOperatorIsCountedAndSurvived) {
  TeleopServerConfig cfg;
  cfg.silent_drop_s = 0.3;
  TeleopServer server(cfg);
  server.Start();
  RobotSide robot(server, cfg.limits);

  auto a = std::make_unique<Client>(server.port());
  ASSERT_TRUE(a->ok());
  std::uint32_t seq = 1, accepted_seq = 0;
  Expected e;
  std::mt19937 rng(14);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto valid = [&]() {
    TeleopFrame f;
    f.sequence = seq++;
    f.vx_mps = static_cast<float>(uniform(-3, 3));
    f.vy_mps = static_cast<float>(uniform(-1, 1));
    f.yaw_rate_radps = static_cast<float>(uniform(-2, 2));
    f.flags = rng() % 4 == 0 ? 0 : kFlagDeadman;
    f.gait = static_cast<std::uint8_t>(rng() % (kMaxGaitByte + 1));
    accepted_seq = f.sequence;
    ++e.ok;
    if (!cfg.limits.InRange(f.vx_mps, f.vy_mps, f.yaw_rate_radps)) ++e.out_of_range;
    return f;
  };
  // The operator takes the robot: a frame, and its reply.
  TeleopFrame first = valid();
  first.flags = kFlagDeadman;
  ASSERT_TRUE(a->Send(first));
  TeleopReply reply;
  ASSERT_TRUE(a->Receive(&reply));
  EXPECT_EQ(reply.last_sequence, first.sequence);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  int actions = 0;
  for (; actions < 1000 && std::chrono::steady_clock::now() < deadline; ++actions) {
    const unsigned kind = rng() % 20;
    if (kind < 8) {
      ASSERT_TRUE(a->Send(valid()));
    } else if (kind < 10) {   // a NaN or infinite velocity in a well-formed frame
      const std::uint32_t before = accepted_seq;
      TeleopFrame f = valid();
      --e.ok;
      if (!cfg.limits.InRange(f.vx_mps, f.vy_mps, f.yaw_rate_radps)) --e.out_of_range;
      accepted_seq = before;   // refused: the server's last sequence stays
      (rng() % 2 ? f.vx_mps : f.yaw_rate_radps) =
          rng() % 2 ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
      ++e.non_finite;
      ASSERT_TRUE(a->Send(f));
    } else if (kind < 12) {   // garbage without an 'A' (no magic can start in it), then a frame
      std::vector<std::uint8_t> g(1 + rng() % 100);
      for (auto& b : g) {
        do b = static_cast<std::uint8_t>(rng());
        while (b == 0x41);
      }
      ++e.malformed;
      ASSERT_TRUE(a->Send(g));
      ASSERT_TRUE(a->Send(valid()));
    } else if (kind < 14) {   // a frame with one byte damaged, or cut short, then a frame
      const std::uint32_t before = accepted_seq;
      const std::uint64_t oor = e.out_of_range;
      const FrameBytes fb = Encode(valid());
      --e.ok;   // this one will not count
      e.out_of_range = oor;
      accepted_seq = before;
      std::vector<std::uint8_t> b(fb.begin(), fb.end());
      if (rng() % 2) b[rng() % kFrameBytes] ^= static_cast<std::uint8_t>(1 + rng() % 255);
      else b.resize(1 + rng() % (kFrameBytes - 1));
      ++e.malformed;
      ASSERT_TRUE(a->Send(b));
      ASSERT_TRUE(a->Send(valid()));
    } else if (kind < 16) {   // a sequence number that does not increase
      TeleopFrame f;
      f.sequence = accepted_seq;
      f.flags = kFlagDeadman;
      f.vx_mps = 0.9f;
      ++e.stale;
      ASSERT_TRUE(a->Send(f));
    } else if (kind < 19) {   // a flood: 50 frames at once
      std::vector<std::uint8_t> burst;
      for (int i = 0; i < 50; ++i) {
        const FrameBytes fb = Encode(valid());
        burst.insert(burst.end(), fb.begin(), fb.end());
      }
      ASSERT_TRUE(a->Send(burst));
    } else {   // a second operator: refused
      Client b(server.port());
      ASSERT_TRUE(b.ok());
      ++e.refused;
      EXPECT_TRUE(b.ClosedByServer());
    }
  }
  // In step: everything sent has been read.
  EXPECT_TRUE(WaitFor(server, [&](const TeleopCounters& c) {
    return c.frames_ok + c.non_finite + c.stale_sequence >= e.ok + e.non_finite + e.stale && c.malformed >= e.malformed;
  })) << "the server fell behind or lost bytes";
  const TeleopCounters c = server.counters();
  EXPECT_EQ(c.frames_ok, e.ok);
  EXPECT_EQ(c.out_of_range, e.out_of_range);
  EXPECT_EQ(c.non_finite, e.non_finite);
  EXPECT_EQ(c.stale_sequence, e.stale);
  EXPECT_EQ(c.malformed, e.malformed);
  EXPECT_EQ(c.refused_clients, e.refused);
  EXPECT_EQ(c.connections, 1u);
  EXPECT_GT(c.flood_frames, 0u);
  RecordProperty("actions", actions);

  // A client that connects and says nothing is closed after silent_drop_s.
  a.reset();   // the operator leaves
  ASSERT_TRUE(WaitFor(server, [](const TeleopCounters& k) { return k.disconnects == 1; }));
  a = std::make_unique<Client>(server.port());
  ASSERT_TRUE(a->ok());
  EXPECT_TRUE(a->ClosedByServer());
  EXPECT_TRUE(WaitFor(server, [](const TeleopCounters& k) { return k.silent_drops == 1 && k.connections == 2; }));
  EXPECT_EQ(server.counters().refused_clients, e.refused);

  // The server still serves: a new operator drives, and its reply comes back.
  Client d(server.port());
  ASSERT_TRUE(d.ok());
  TeleopFrame f;
  f.sequence = 1;
  f.flags = kFlagDeadman;
  f.vx_mps = 0.4f;
  ASSERT_TRUE(d.Send(f));
  ASSERT_TRUE(d.Receive(&reply));
  EXPECT_EQ(reply.last_sequence, 1u);
  EXPECT_EQ(reply.rejected, static_cast<std::uint32_t>(e.malformed + e.non_finite + e.stale));
  server.Stop();
  EXPECT_EQ(robot.violations(), 0) << "a command out of the limits or not finite reached the robot side";
  EXPECT_GT(robot.polls(), 0);
}

// The operator's connection dies: the robot side sees no operator at once (kNoClient) and
// holds still.
TEST(TeleopServer, ClientKilledStopsTheRobot) {
  TeleopServer server(TeleopServerConfig{});
  server.Start();
  TeleopCommandSource source(server, TeleopLimits{});
  {
    Client op(server.port());
    TeleopFrame f;
    f.sequence = 1;
    f.flags = kFlagDeadman;
    f.vx_mps = 0.5f;
    ASSERT_TRUE(op.Send(f));
    TeleopReply r;
    ASSERT_TRUE(op.Receive(&r));
    EXPECT_DOUBLE_EQ(source.Poll(0.0).velocity.vx_mps, 0.5);
  }
  ASSERT_TRUE(WaitFor(server, [](const TeleopCounters& k) { return k.disconnects == 1; }));
  EXPECT_EQ(source.Poll(1.0).velocity.vx_mps, 0.0);
  EXPECT_EQ(source.safety().state(), TeleopState::kNoClient);
  ASSERT_EQ(source.safety().trips(), 1u);
  EXPECT_EQ(source.safety().trip(0).kind, TripKind::kOperatorLost);
}

TEST(TeleopServer, BadAddressIsAnError) {
  TeleopServerConfig c;
  c.address = "not-an-address";
  EXPECT_THROW(TeleopServer{c}, std::runtime_error);
}

}  // namespace
}  // namespace alphred::teleop
