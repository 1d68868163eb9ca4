// CRC32 (record/crc32.h) against the published check values of CRC-32/ISO-HDLC (the zlib /
// PNG / MCAP CRC) and against itself split at every point.
#include "record/crc32.h"

#include <gtest/gtest.h>

#include <string>

namespace alphred::record {
namespace {

TEST(Crc32, KnownVectors) {
  EXPECT_EQ(Crc32(""), 0x00000000u);
  EXPECT_EQ(Crc32("a"), 0xE8B7BE43u);
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926u);   // the catalogue's check value
  EXPECT_EQ(Crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
  EXPECT_EQ(Crc32(std::string(32, '\0')), 0x190A55ADu);   // 32 zero bytes
  EXPECT_EQ(Crc32(std::string(32, '\xff')), 0xFF6CAB0Bu); // 32 bytes of 0xFF
}

TEST(Crc32, IncrementalEqualsOneShot) {
  const std::string s = "\x89MCAP0\r\n and some bytes that span the table's every index \x01\x7f\x80\xfe";
  const std::uint32_t whole = Crc32(s);
  for (std::size_t cut = 0; cut <= s.size(); ++cut) {
    std::uint32_t st = Crc32Update(Crc32Init(), s.data(), cut);
    st = Crc32Update(st, s.data() + cut, s.size() - cut);
    EXPECT_EQ(Crc32Final(st), whole) << "split at " << cut;
  }
}

}  // namespace
}  // namespace alphred::record
