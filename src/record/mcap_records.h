// Byte layouts of the MCAP records (MCAP format specification, major version 0: "\x89MCAP0\r\n"),
// each appended to a byte string as <opcode: uint8><content length: uint64><content>.
// Integers are little-endian; String = uint32 byte length + UTF-8 bytes; Bytes with a
// uint32 or uint64 length prefix where the spec says so; Map and Array = uint32 byte length
// of the serialized entries + the entries; Timestamp = uint64 nanoseconds.
// Written here because Debian 12 ships no MCAP library; only what a writer needs.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace alphred::record {

inline constexpr std::string_view kMcapMagic{"\x89MCAP0\r\n", 8};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

using KeyValues = std::vector<std::pair<std::string, std::string>>;   // Map<string, string>, in order
using MessageIndexEntries = std::vector<std::pair<std::uint64_t, std::uint64_t>>;   // (log_time, offset)

// Header: profile ("" or a well-known profile), library (the writer's name).
void AppendHeader(std::string* out, std::string_view profile, std::string_view library);
// Footer: summary_start and summary_offset_start (0 when absent), summary_crc over the summary
// section and this record up to the crc field (0: not available).
void AppendFooter(std::string* out, std::uint64_t summary_start, std::uint64_t summary_offset_start,
                  std::uint32_t summary_crc);
// Schema: id != 0, name, encoding (e.g. "jsonschema"), data (the schema text).
void AppendSchema(std::string* out, std::uint16_t id, std::string_view name, std::string_view encoding,
                  std::string_view data);
// Channel: id, schema_id (0: none), topic, message_encoding (e.g. "json"), metadata.
void AppendChannel(std::string* out, std::uint16_t id, std::uint16_t schema_id, std::string_view topic,
                   std::string_view message_encoding, const KeyValues& metadata);
// Message: channel_id, sequence, log_time and publish_time in ns, data (rest of the record).
void AppendMessage(std::string* out, std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                   std::uint64_t publish_time_ns, std::string_view data);
// Chunk: start / end log_time of its messages (0 when none), uncompressed size and CRC of the
// records, compression ("" or "zstd"), the (compressed) records with a uint64 length prefix.
void AppendChunk(std::string* out, std::uint64_t message_start_time_ns, std::uint64_t message_end_time_ns,
                 std::uint64_t uncompressed_size, std::uint32_t uncompressed_crc, std::string_view compression,
                 std::string_view records);
// Message Index: channel_id, (log_time, offset into the uncompressed chunk records) per message.
void AppendMessageIndex(std::string* out, std::uint16_t channel_id, const MessageIndexEntries& entries);

struct ChunkIndex {
  std::uint64_t message_start_time_ns = 0, message_end_time_ns = 0;
  std::uint64_t chunk_start_offset = 0;   // of the Chunk record, from the start of the file
  std::uint64_t chunk_length = 0;         // of the Chunk record, opcode and length included
  std::vector<std::pair<std::uint16_t, std::uint64_t>> message_index_offsets;   // channel -> file offset
  std::uint64_t message_index_length = 0; // all Message Index records after the chunk
  std::string compression;
  std::uint64_t compressed_size = 0, uncompressed_size = 0;   // of the chunk's records field
};
void AppendChunkIndex(std::string* out, const ChunkIndex& index);

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t message_start_time_ns = 0, message_end_time_ns = 0;
  std::vector<std::pair<std::uint16_t, std::uint64_t>> channel_message_counts;
};
void AppendStatistics(std::string* out, const Statistics& stats);

// Summary Offset: where the summary's group of records with `group_opcode` lies.
void AppendSummaryOffset(std::string* out, Opcode group_opcode, std::uint64_t group_start,
                         std::uint64_t group_length);
// Data End: CRC32 of the data section (from the file's first byte, magic and header included,
// up to this record; 0: not available).
void AppendDataEnd(std::string* out, std::uint32_t data_section_crc);

}  // namespace alphred::record
