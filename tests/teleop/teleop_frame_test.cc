// The wire format of docs/teleop.md, byte for byte: a frame built here field by field at the
// documented offsets must be what Encode writes and what Decode reads; every kind of damage
// is refused with its reason.
#include "teleop/teleop_frame.h"

#include <cstring>
#include <string_view>

#include <gtest/gtest.h>

#include "record/crc32.h"

namespace alphred::teleop {
namespace {

void PutLe(std::uint8_t* p, std::uint32_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void PutFloat(std::uint8_t* p, float f) {
  std::uint32_t v;
  std::memcpy(&v, &f, 4);
  PutLe(p, v, 4);
}
std::uint32_t Crc(const std::uint8_t* p, std::size_t n) {
  return record::Crc32(std::string_view(reinterpret_cast<const char*>(p), n));
}

// The documented layout, written by hand.
FrameBytes HandFrame() {
  FrameBytes b{};
  std::memcpy(&b[0], "ATEL", 4);
  PutLe(&b[4], 1, 2);
  PutLe(&b[6], 40, 2);
  PutLe(&b[8], 123456, 4);
  PutFloat(&b[12], 0.5f);
  PutFloat(&b[16], -0.25f);
  PutFloat(&b[20], 0.75f);
  b[24] = 3;      // trot + 1
  b[25] = 1;      // omni + 1
  b[26] = 0;
  b[27] = 2;      // zmp_qp
  b[28] = 0x01;   // deadman
  PutLe(&b[32], 987, 4);
  PutLe(&b[36], Crc(b.data(), 36), 4);
  return b;
}

TEST(TeleopFrame, EncodeWritesTheDocumentedLayout) {
  TeleopFrame f;
  f.sequence = 123456;
  f.vx_mps = 0.5f;
  f.vy_mps = -0.25f;
  f.yaw_rate_radps = 0.75f;
  f.gait = 3;
  f.mode = 1;
  f.planner = 2;
  f.flags = kFlagDeadman;
  f.client_time_ms = 987;
  EXPECT_EQ(Encode(f), HandFrame());
}

TEST(TeleopFrame, DecodeReadsTheDocumentedLayout) {
  const FrameBytes b = HandFrame();
  TeleopFrame f;
  ASSERT_EQ(Decode(b.data(), &f), DecodeStatus::kOk);
  EXPECT_EQ(f.sequence, 123456u);
  EXPECT_EQ(f.vx_mps, 0.5f);
  EXPECT_EQ(f.vy_mps, -0.25f);
  EXPECT_EQ(f.yaw_rate_radps, 0.75f);
  EXPECT_EQ(f.gait, 3);
  EXPECT_EQ(f.mode, 1);
  EXPECT_EQ(f.planner, 2);
  EXPECT_TRUE(f.deadman());
  EXPECT_FALSE(f.estop());
  EXPECT_EQ(f.client_time_ms, 987u);
}

TEST(TeleopFrame, DamageIsRefusedWithItsReason) {
  TeleopFrame f;
  auto expect = [&](FrameBytes b, DecodeStatus want, bool fix_crc) {
    if (fix_crc) PutLe(&b[36], Crc(b.data(), 36), 4);
    EXPECT_EQ(Decode(b.data(), &f), want) << ToString(want);
  };
  FrameBytes b = HandFrame();
  b[0] = 'X';
  expect(b, DecodeStatus::kBadMagic, true);
  b = HandFrame();
  b[4] = 2;
  expect(b, DecodeStatus::kBadVersion, true);
  b = HandFrame();
  b[6] = 41;
  expect(b, DecodeStatus::kBadSize, true);
  b = HandFrame();
  b[13] ^= 0x10;   // a flipped bit in vx
  expect(b, DecodeStatus::kBadCrc, false);
  b = HandFrame();
  b[30] = 1;
  expect(b, DecodeStatus::kBadReserved, true);
  b = HandFrame();
  b[28] = 0x08;    // an undefined flag
  expect(b, DecodeStatus::kBadReserved, true);
  b = HandFrame();
  b[24] = kMaxGaitByte + 1;
  expect(b, DecodeStatus::kBadReserved, true);
  b = HandFrame();
  b[25] = kMaxModeByte + 1;
  expect(b, DecodeStatus::kBadReserved, true);
}

TEST(TeleopFrame, ReplyRoundTripsAndItsLayoutStartsAsDocumented) {
  TeleopReply r;
  r.last_sequence = 77;
  r.server_tick = 9;
  r.t_s = 12.5f;
  r.x_m = 1.25f;
  r.yaw_rad = -0.5f;
  r.state = TeleopState::kRamping;
  r.gait = 3;
  r.flags = kReplyEstopLatched;
  r.commanded_vx_mps = 0.125f;
  r.rejected = 4;
  const ReplyBytes b = Encode(r);
  EXPECT_EQ(std::memcmp(&b[0], "ARBT", 4), 0);
  EXPECT_EQ(b[6], 64);
  EXPECT_EQ(b[8], 77);
  EXPECT_EQ(b[48], static_cast<std::uint8_t>(TeleopState::kRamping));
  std::uint32_t crc = 0;
  for (int i = 3; i >= 0; --i) crc = (crc << 8) | b[60 + i];
  EXPECT_EQ(crc, Crc(b.data(), 60));
  TeleopReply back;
  ASSERT_EQ(Decode(b.data(), &back), DecodeStatus::kOk);
  EXPECT_EQ(back.last_sequence, 77u);
  EXPECT_EQ(back.t_s, 12.5f);
  EXPECT_EQ(back.x_m, 1.25f);
  EXPECT_EQ(back.yaw_rad, -0.5f);
  EXPECT_EQ(back.state, TeleopState::kRamping);
  EXPECT_EQ(back.flags, kReplyEstopLatched);
  EXPECT_EQ(back.commanded_vx_mps, 0.125f);
  EXPECT_EQ(back.rejected, 4u);
}

}  // namespace
}  // namespace alphred::teleop
