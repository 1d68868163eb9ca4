// FrameParser over byte streams cut at every position: frames come out whole and in order,
// and each run of bad bytes between good frames is counted once.
#include "teleop/frame_parser.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace alphred::teleop {
namespace {

std::vector<std::uint8_t> FrameOf(std::uint32_t seq) {
  TeleopFrame f;
  f.sequence = seq;
  f.vx_mps = 0.1f * static_cast<float>(seq);
  f.flags = kFlagDeadman;
  const FrameBytes b = Encode(f);
  return {b.begin(), b.end()};
}

void Add(std::vector<std::uint8_t>* s, const std::vector<std::uint8_t>& b) { s->insert(s->end(), b.begin(), b.end()); }

// Feeds `stream` in pieces of `piece` bytes; returns the sequences parsed.
std::vector<std::uint32_t> Parse(const std::vector<std::uint8_t>& stream, std::size_t piece, FrameParser* p) {
  std::vector<std::uint32_t> seqs;
  TeleopFrame f;
  for (std::size_t i = 0; i < stream.size(); i += piece) {
    const std::size_t n = std::min(piece, stream.size() - i);
    std::size_t used = 0;
    while (used < n) {
      used += p->Append(stream.data() + i + used, n - used);
      while (p->Next(&f)) seqs.push_back(f.sequence);
    }
  }
  return seqs;
}

TEST(FrameParser, FramesSurviveAnyCutAndBadRunsCountOnce) {
  std::vector<std::uint8_t> s;
  Add(&s, FrameOf(1));
  Add(&s, {0x00, 0x13, 0x99, 0x07, 0x41, 0x41});       // garbage (with a lone 'A')      -> 1
  Add(&s, FrameOf(2));
  std::vector<std::uint8_t> truncated = FrameOf(3);
  truncated.resize(20);
  Add(&s, truncated);                                   // a frame cut short              -> 1
  Add(&s, FrameOf(4));
  std::vector<std::uint8_t> flipped = FrameOf(5);
  flipped[15] ^= 0x01;
  Add(&s, flipped);                                     // bad CRC                        -> 1
  Add(&s, FrameOf(6));
  Add(&s, FrameOf(8));
  Add(&s, {0x41, 0x54});                                // a magic prefix at the end: kept, not yet counted
  for (std::size_t piece : {std::size_t{1}, std::size_t{3}, std::size_t{7}, std::size_t{40}, std::size_t{4096}}) {
    FrameParser p;
    const std::vector<std::uint32_t> seqs = Parse(s, piece, &p);
    EXPECT_EQ(seqs, (std::vector<std::uint32_t>{1, 2, 4, 6, 8})) << "piece " << piece;
    EXPECT_EQ(p.malformed(), 3u) << "piece " << piece;
  }
}

TEST(FrameParser, WellDelimitedFrameWithBadContentsIsDroppedWhole) {
  std::vector<std::uint8_t> bad = FrameOf(7);
  bad[29] = 5;
  // Recompute the CRC over the damaged bytes: the envelope is good, the contents are not.
  TeleopFrame f;
  std::vector<std::uint8_t> s;
  // A valid CRC over the damaged bytes, computed bit by bit here (Encode never writes
  // reserved bytes): reflected polynomial 0xEDB88320, the CRC of docs/teleop.md.
  std::uint32_t crc = 0xFFFFFFFFu;
  for (int i = 0; i < 36; ++i) {
    crc ^= bad[static_cast<std::size_t>(i)];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  crc ^= 0xFFFFFFFFu;
  for (int i = 0; i < 4; ++i) bad[36 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  ASSERT_EQ(Decode(bad.data(), &f), DecodeStatus::kBadReserved);
  Add(&s, bad);
  Add(&s, FrameOf(9));
  FrameParser p;
  EXPECT_EQ(Parse(s, 5, &p), (std::vector<std::uint32_t>{9}));
  EXPECT_EQ(p.malformed(), 1u);
  EXPECT_EQ(p.last_error(), DecodeStatus::kBadReserved);
}

TEST(FrameParser, RandomGarbageNeverYieldsAFrame) {
  std::mt19937 rng(5);
  std::vector<std::uint8_t> s(200000);
  for (auto& b : s) b = static_cast<std::uint8_t>(rng());
  FrameParser p;
  EXPECT_TRUE(Parse(s, 1000, &p).empty());
  EXPECT_GE(p.malformed(), 1u);
}

}  // namespace
}  // namespace alphred::teleop
