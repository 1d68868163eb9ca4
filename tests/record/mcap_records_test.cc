// MCAP record layouts (record/mcap_records.h) against bytes computed by hand from the MCAP
// specification's tables: <opcode uint8><content length uint64 LE><fields>, strings and
// maps with uint32 byte lengths.
#include "record/mcap_records.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace alphred::record {
namespace {

std::string Bytes(std::initializer_list<int> bytes) {
  std::string s;
  for (const int b : bytes) s.push_back(static_cast<char>(b));
  return s;
}

// A hex dump for failure messages.
std::string Hex(const std::string& s) {
  static const char* d = "0123456789abcdef";
  std::string h;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    h += d[u >> 4];
    h += d[u & 15];
    h += ' ';
  }
  return h;
}

#define EXPECT_BYTES(actual, expected) EXPECT_EQ(Hex(actual), Hex(expected))

TEST(McapRecords, Magic) { EXPECT_BYTES(std::string(kMcapMagic), Bytes({0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'})); }

TEST(McapRecords, Header) {
  std::string out;
  AppendHeader(&out, "", "ab");
  // content: profile "" (4 + 0) + library "ab" (4 + 2) = 10 bytes
  EXPECT_BYTES(out, Bytes({0x01, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 'a', 'b'}));
}

TEST(McapRecords, Footer) {
  std::string out;
  AppendFooter(&out, 0x0102, 0x0304, 0xAABBCCDDu);
  EXPECT_BYTES(out, Bytes({0x02, 20, 0, 0, 0, 0, 0, 0, 0,                 // 8 + 8 + 4
                           0x02, 0x01, 0, 0, 0, 0, 0, 0, 0x04, 0x03, 0, 0, 0, 0, 0, 0,
                           0xDD, 0xCC, 0xBB, 0xAA}));
}

TEST(McapRecords, Schema) {
  std::string out;
  AppendSchema(&out, 1, "s", "jsonschema", "{}");
  // 2 + (4 + 1) + (4 + 10) + (4 + 2) = 27
  EXPECT_BYTES(out, Bytes({0x03, 27, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 's', 10, 0, 0, 0, 'j', 's', 'o', 'n',
                           's', 'c', 'h', 'e', 'm', 'a', 2, 0, 0, 0, '{', '}'}));
}

TEST(McapRecords, ChannelWithMetadata) {
  std::string out;
  AppendChannel(&out, 0x0201, 3, "/t", "json", {{"k", "v"}});
  // 2 + 2 + (4 + 2) + (4 + 4) + map (4 + (4 + 1) + (4 + 1)) = 32
  EXPECT_BYTES(out, Bytes({0x04, 32, 0, 0, 0, 0, 0, 0, 0, 0x01, 0x02, 3, 0, 2, 0, 0, 0, '/', 't', 4, 0, 0, 0, 'j',
                           's', 'o', 'n', 10, 0, 0, 0, 1, 0, 0, 0, 'k', 1, 0, 0, 0, 'v'}));
}

TEST(McapRecords, Message) {
  std::string out;
  AppendMessage(&out, 2, 7, 0x0102030405060708ull, 9, "x");
  // 2 + 4 + 8 + 8 + 1 = 23; the data is the rest of the record, no length prefix
  EXPECT_BYTES(out, Bytes({0x05, 23, 0, 0, 0, 0, 0, 0, 0, 2, 0, 7, 0, 0, 0, 8, 7, 6, 5, 4, 3, 2, 1, 9, 0, 0, 0, 0, 0, 0,
                           0, 'x'}));
}

TEST(McapRecords, Chunk) {
  std::string out;
  AppendChunk(&out, 5, 6, 3, 0x11223344u, "", "abc");
  // 8 + 8 + 8 + 4 + (4 + 0) + (8 + 3) = 43
  EXPECT_BYTES(out, Bytes({0x06, 43, 0, 0, 0, 0, 0, 0, 0, 5, 0, 0, 0, 0, 0, 0, 0, 6, 0, 0, 0, 0, 0, 0, 0,
                           3, 0, 0, 0, 0, 0, 0, 0, 0x44, 0x33, 0x22, 0x11, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0,
                           'a', 'b', 'c'}));
}

TEST(McapRecords, MessageIndex) {
  std::string out;
  AppendMessageIndex(&out, 4, {{1, 2}, {3, 0x100}});
  // 2 + array (4 + 2 * 16) = 38
  EXPECT_BYTES(out, Bytes({0x07, 38, 0, 0, 0, 0, 0, 0, 0, 4, 0, 32, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 0,
                           0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}));
}

TEST(McapRecords, ChunkIndex) {
  ChunkIndex ci;
  ci.message_start_time_ns = 1;
  ci.message_end_time_ns = 2;
  ci.chunk_start_offset = 3;
  ci.chunk_length = 4;
  ci.message_index_offsets = {{5, 6}};
  ci.message_index_length = 7;
  ci.compression = "zstd";
  ci.compressed_size = 8;
  ci.uncompressed_size = 9;
  std::string out;
  AppendChunkIndex(&out, ci);
  // 4 * 8 + map (4 + 2 + 8) + 8 + (4 + 4) + 8 + 8 = 78
  EXPECT_BYTES(out, Bytes({0x08, 78, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0,
                           0, 0, 0, 0, 4, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 5, 0, 6, 0, 0, 0, 0, 0, 0, 0, 7, 0, 0, 0,
                           0, 0, 0, 0, 4, 0, 0, 0, 'z', 's', 't', 'd', 8, 0, 0, 0, 0, 0, 0, 0, 9, 0, 0, 0, 0, 0, 0,
                           0}));
}

TEST(McapRecords, Statistics) {
  Statistics s;
  s.message_count = 1;
  s.schema_count = 2;
  s.channel_count = 3;
  s.attachment_count = 0;
  s.metadata_count = 0;
  s.chunk_count = 4;
  s.message_start_time_ns = 5;
  s.message_end_time_ns = 6;
  s.channel_message_counts = {{1, 7}};
  std::string out;
  AppendStatistics(&out, s);
  // 8 + 2 + 4 * 4 + 8 + 8 + map (4 + 2 + 8) = 56
  EXPECT_BYTES(out, Bytes({0x0B, 56, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 2, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                           0, 0, 4, 0, 0, 0, 5, 0, 0, 0, 0, 0, 0, 0, 6, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 1, 0, 7, 0,
                           0, 0, 0, 0, 0, 0}));
}

TEST(McapRecords, SummaryOffsetAndDataEnd) {
  std::string out;
  AppendSummaryOffset(&out, Opcode::kChannel, 0x10, 0x20);
  AppendDataEnd(&out, 0x12345678u);
  EXPECT_BYTES(out, Bytes({0x0E, 17, 0, 0, 0, 0, 0, 0, 0, 0x04, 0x10, 0, 0, 0, 0, 0, 0, 0, 0x20, 0, 0, 0, 0, 0, 0, 0,
                           0x0F, 4, 0, 0, 0, 0, 0, 0, 0, 0x78, 0x56, 0x34, 0x12}));
}

}  // namespace
}  // namespace alphred::record
