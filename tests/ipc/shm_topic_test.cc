// The shared-memory transport across two real processes (fork): a message crosses whole,
// readers never see a torn message while the writer overwrites as fast as it can, attach
// waits for a late writer and gives up after its timeout, a peer with another layout is
// refused naming both versions or sizes, a topic has one writer and a dead writer's segment
// is reclaimed.
#include "ipc/shm_topic.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "ipc_test_util.h"

namespace alphred::ipc {
namespace {

using testing::Pipe;
using testing::Session;
using testing::WaitChild;

// 512 bytes over 8 cache lines: every word is a function of k, so a mix of two messages shows.
struct Stripe {
  std::uint64_t k = 0;
  std::array<std::uint64_t, 63> w{};
  static Stripe Of(std::uint64_t k) {
    Stripe s;
    s.k = k;
    for (std::size_t i = 0; i < s.w.size(); ++i) s.w[i] = k * 1000003u + i;
    return s;
  }
  bool Whole() const {
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i] != k * 1000003u + i) return false;
    return true;
  }
};

// 5 bytes: not a multiple of the word size, the last word is partial.
struct Odd {
  std::array<std::uint8_t, 5> b{};
};

constexpr std::uint32_t kStripeVersion = 3;

TEST(ShmTopic, MessageCrossesToAnotherProcessWholeAfterALateWriter) {
  const std::string topic = TopicName(Session(), "stripe");
  Pipe done;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The writer starts after the reader began to attach: attach must wait for it.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ShmWriter<Stripe> out(topic, kStripeVersion, "Stripe");
    out.Write(Stripe::Of(41), 0.5);
    out.Write(Stripe::Of(42), 1.5);
    done.Receive();   // keep the segment until the parent has read
    _exit(0);
  }
  ShmReader<Stripe> in(topic, kStripeVersion, 10.0, "Stripe");
  Stripe got;
  double stamp = 0;
  std::uint64_t count = 0;
  // Bounded: the child writes right after creating; 10 s of polling is far more than enough.
  for (int i = 0; i < 10000 && count < 2; ++i) {
    if (in.Read(&got, &stamp, &count) != ReadStatus::kOk) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  done.Send('x');
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(got.k, 42u);
  EXPECT_TRUE(got.Whole());
  EXPECT_EQ(stamp, 1.5);
  EXPECT_EQ(in.writer_pid(), static_cast<std::uint32_t>(child));
  EXPECT_EQ(WaitChild(child), 0);
  ShmSegment::Unlink(topic);   // the child ended with _exit: no destructor removed its name
}

TEST(ShmTopic, PartialLastWordRoundTrips) {
  const std::string topic = TopicName(Session(), "odd");
  ShmWriter<Odd> out(topic, 1);
  ShmReader<Odd> in(topic, 1, 1.0);
  Odd o, got;
  EXPECT_EQ(in.Read(&got), ReadStatus::kEmpty);
  o.b = {1, 2, 3, 4, 250};
  out.Write(o, 2.0);
  ASSERT_EQ(in.Read(&got), ReadStatus::kOk);
  EXPECT_EQ(got.b, o.b);
}

// The writer (child) overwrites a 512-byte message 2 million times while the reader (parent)
// copies it in a loop: every copy the reader accepts is one whole message, its number is the
// writer's k, and k never goes backwards.
TEST(ShmTopic, TornReadStressAcrossProcesses) {
  const std::string topic = TopicName(Session(), "stress");
  constexpr std::uint64_t kWrites = 2000000;
  Pipe ready, go;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ShmWriter<Stripe> out(topic, kStripeVersion);
    ready.Send('r');   // created
    go.Receive();      // the reader has attached
    for (std::uint64_t k = 1; k <= kWrites; ++k) out.Write(Stripe::Of(k), static_cast<double>(k));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));   // let the reader see the last one
    _exit(0);
  }
  ASSERT_EQ(ready.Receive(), 'r');
  ShmReader<Stripe> in(topic, kStripeVersion, 5.0);
  go.Send('g');
  std::uint64_t last_k = 0, accepted = 0, distinct = 0, torn = 0, busy = 0, backwards = 0, mismatched = 0;
  Stripe got;
  double stamp = 0;
  std::uint64_t count = 0;
  while (last_k < kWrites) {
    const ReadStatus st = in.Read(&got, &stamp, &count);
    if (st == ReadStatus::kBusy) {
      ++busy;
      continue;
    }
    if (st != ReadStatus::kOk) continue;
    ++accepted;
    if (!got.Whole()) ++torn;
    if (count != got.k || stamp != static_cast<double>(got.k)) ++mismatched;
    if (got.k < last_k) ++backwards;
    if (got.k != last_k) ++distinct;
    last_k = got.k;
  }
  EXPECT_EQ(WaitChild(child), 0);
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(mismatched, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_EQ(last_k, kWrites);
  EXPECT_GT(accepted, 1u);
  EXPECT_GT(distinct, 1u) << "the reader never overlapped the writer";
  RecordProperty("accepted_reads", std::to_string(accepted));
  RecordProperty("distinct_messages_seen", std::to_string(distinct));
  RecordProperty("busy_reads", std::to_string(busy));
  ShmSegment::Unlink(topic);
}

TEST(ShmTopic, LayoutVersionAndSizeMismatchAreRefusedNamingBoth) {
  const std::string topic = TopicName(Session(), "versioned");
  Pipe ready, done;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ShmWriter<Stripe> out(topic, kStripeVersion, "Stripe");
    ready.Send('r');
    done.Receive();
    _exit(0);
  }
  ASSERT_EQ(ready.Receive(), 'r');
  try {
    ShmReader<Stripe> in(topic, kStripeVersion + 1, 1.0, "Stripe");
    ADD_FAILURE() << "attached across a layout version change";
  } catch (const IpcError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("layout version 3, this reader expects 4"), std::string::npos) << m;
    EXPECT_NE(m.find(topic), std::string::npos) << m;
    EXPECT_NE(m.find("pid " + std::to_string(child)), std::string::npos) << m;
  }
  try {
    ShmReader<Odd> in(topic, kStripeVersion, 1.0, "Odd");
    ADD_FAILURE() << "attached with another message size";
  } catch (const IpcError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("message size 512 bytes, this reader expects 5"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(ShmReader<Stripe>(topic, kStripeVersion, 1.0));
  done.Send('x');
  EXPECT_EQ(WaitChild(child), 0);
  ShmSegment::Unlink(topic);
}

TEST(ShmTopic, AttachGivesUpAfterItsTimeout) {
  const std::string topic = TopicName(Session(), "nobody");
  try {
    ShmReader<Stripe> in(topic, kStripeVersion, 0.05);
    ADD_FAILURE() << "attached to a topic nobody writes";
  } catch (const IpcError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("timed out"), std::string::npos) << m;
    EXPECT_NE(m.find(topic), std::string::npos) << m;
  }
}

TEST(ShmTopic, OneWriterPerTopicAndADeadWritersSegmentIsReclaimed) {
  const std::string topic = TopicName(Session(), "owned");
  {
    ShmWriter<Stripe> first(topic, kStripeVersion);
    try {
      ShmWriter<Stripe> second(topic, kStripeVersion);
      ADD_FAILURE() << "two writers on one topic";
    } catch (const IpcError& e) {
      EXPECT_NE(std::string(e.what()).find("already has a writer (pid " + std::to_string(getpid()) + ")"), std::string::npos)
          << e.what();
    }
  }
  // A writer that dies without cleaning up (no destructor runs) leaves its segment behind.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto* leaked = new ShmWriter<Stripe>(topic, kStripeVersion);
    leaked->Write(Stripe::Of(7), 1.0);
    _exit(0);
  }
  ASSERT_EQ(WaitChild(child), 0);
  {
    ShmReader<Stripe> stale(topic, kStripeVersion, 1.0);
    EXPECT_EQ(stale.writer_pid(), static_cast<std::uint32_t>(child));
  }
  ShmWriter<Stripe> again(topic, kStripeVersion);
  ShmReader<Stripe> in(topic, kStripeVersion, 1.0);
  EXPECT_EQ(in.writer_pid(), static_cast<std::uint32_t>(getpid()));
  Stripe got;
  EXPECT_EQ(in.Read(&got), ReadStatus::kEmpty);   // a fresh segment, not the dead writer's data
}

TEST(ShmTopic, BadNamesAreRefused) {
  EXPECT_THROW(ShmWriter<Odd>("no_slash", 1), IpcError);
  EXPECT_THROW(ShmWriter<Odd>("/two/slashes", 1), IpcError);
}

}  // namespace
}  // namespace alphred::ipc
