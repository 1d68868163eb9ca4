#include "record/mcap_records.h"


namespace alphred::record {
namespace {

void U8(std::string* out, std::uint8_t v) { out->push_back(static_cast<char>(v)); }

template <typename T>
void LittleEndian(std::string* out, T v) {
  const auto u = static_cast<std::uint64_t>(v);
  for (std::size_t i = 0; i < sizeof(T); ++i) out->push_back(static_cast<char>((u >> (8 * i)) & 0xFFu));
}
void U16(std::string* out, std::uint16_t v) { LittleEndian(out, v); }
void U32(std::string* out, std::uint32_t v) { LittleEndian(out, v); }
void U64(std::string* out, std::uint64_t v) { LittleEndian(out, v); }

void PatchU32(std::string* out, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*out)[at + i] = static_cast<char>((v >> (8 * i)) & 0xFFu);
}
void PatchU64(std::string* out, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) (*out)[at + i] = static_cast<char>((v >> (8 * i)) & 0xFFu);
}

void Str(std::string* out, std::string_view s) {
  U32(out, static_cast<std::uint32_t>(s.size()));
  out->append(s);
}

// Opens a record: opcode and a length placeholder; returns where its content starts.
std::size_t Begin(std::string* out, Opcode op) {
  U8(out, static_cast<std::uint8_t>(op));
  U64(out, 0);
  return out->size();
}
void End(std::string* out, std::size_t content_start) {
  PatchU64(out, content_start - 8, out->size() - content_start);
}

// Map / Array: a uint32 byte length of what follows; returns where the entries start.
std::size_t BeginLengthPrefixed(std::string* out) {
  U32(out, 0);
  return out->size();
}
void EndLengthPrefixed(std::string* out, std::size_t start) {
  PatchU32(out, start - 4, static_cast<std::uint32_t>(out->size() - start));
}

}  // namespace

void AppendHeader(std::string* out, std::string_view profile, std::string_view library) {
  const std::size_t c = Begin(out, Opcode::kHeader);
  Str(out, profile);
  Str(out, library);
  End(out, c);
}

void AppendFooter(std::string* out, std::uint64_t summary_start, std::uint64_t summary_offset_start,
                  std::uint32_t summary_crc) {
  const std::size_t c = Begin(out, Opcode::kFooter);
  U64(out, summary_start);
  U64(out, summary_offset_start);
  U32(out, summary_crc);
  End(out, c);
}

void AppendSchema(std::string* out, std::uint16_t id, std::string_view name, std::string_view encoding,
                  std::string_view data) {
  const std::size_t c = Begin(out, Opcode::kSchema);
  U16(out, id);
  Str(out, name);
  Str(out, encoding);
  Str(out, data);   // uint32 length-prefixed bytes: the same layout as a String
  End(out, c);
}

void AppendChannel(std::string* out, std::uint16_t id, std::uint16_t schema_id, std::string_view topic,
                   std::string_view message_encoding, const KeyValues& metadata) {
  const std::size_t c = Begin(out, Opcode::kChannel);
  U16(out, id);
  U16(out, schema_id);
  Str(out, topic);
  Str(out, message_encoding);
  const std::size_t m = BeginLengthPrefixed(out);
  for (const auto& [k, v] : metadata) {
    Str(out, k);
    Str(out, v);
  }
  EndLengthPrefixed(out, m);
  End(out, c);
}

void AppendMessage(std::string* out, std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                   std::uint64_t publish_time_ns, std::string_view data) {
  const std::size_t c = Begin(out, Opcode::kMessage);
  U16(out, channel_id);
  U32(out, sequence);
  U64(out, log_time_ns);
  U64(out, publish_time_ns);
  out->append(data);
  End(out, c);
}

void AppendChunk(std::string* out, std::uint64_t message_start_time_ns, std::uint64_t message_end_time_ns,
                 std::uint64_t uncompressed_size, std::uint32_t uncompressed_crc, std::string_view compression,
                 std::string_view records) {
  const std::size_t c = Begin(out, Opcode::kChunk);
  U64(out, message_start_time_ns);
  U64(out, message_end_time_ns);
  U64(out, uncompressed_size);
  U32(out, uncompressed_crc);
  Str(out, compression);
  U64(out, records.size());
  out->append(records);
  End(out, c);
}

void AppendMessageIndex(std::string* out, std::uint16_t channel_id, const MessageIndexEntries& entries) {
  const std::size_t c = Begin(out, Opcode::kMessageIndex);
  U16(out, channel_id);
  const std::size_t a = BeginLengthPrefixed(out);
  for (const auto& [t, offset] : entries) {
    U64(out, t);
    U64(out, offset);
  }
  EndLengthPrefixed(out, a);
  End(out, c);
}

void AppendChunkIndex(std::string* out, const ChunkIndex& index) {
  const std::size_t c = Begin(out, Opcode::kChunkIndex);
  U64(out, index.message_start_time_ns);
  U64(out, index.message_end_time_ns);
  U64(out, index.chunk_start_offset);
  U64(out, index.chunk_length);
  const std::size_t m = BeginLengthPrefixed(out);
  for (const auto& [channel, offset] : index.message_index_offsets) {
    U16(out, channel);
    U64(out, offset);
  }
  EndLengthPrefixed(out, m);
  U64(out, index.message_index_length);
  Str(out, index.compression);
  U64(out, index.compressed_size);
  U64(out, index.uncompressed_size);
  End(out, c);
}

void AppendStatistics(std::string* out, const Statistics& s) {
  const std::size_t c = Begin(out, Opcode::kStatistics);
  U64(out, s.message_count);
  U16(out, s.schema_count);
  U32(out, s.channel_count);
  U32(out, s.attachment_count);
  U32(out, s.metadata_count);
  U32(out, s.chunk_count);
  U64(out, s.message_start_time_ns);
  U64(out, s.message_end_time_ns);
  const std::size_t m = BeginLengthPrefixed(out);
  for (const auto& [channel, count] : s.channel_message_counts) {
    U16(out, channel);
    U64(out, count);
  }
  EndLengthPrefixed(out, m);
  End(out, c);
}

void AppendSummaryOffset(std::string* out, Opcode group_opcode, std::uint64_t group_start,
                         std::uint64_t group_length) {
  const std::size_t c = Begin(out, Opcode::kSummaryOffset);
  U8(out, static_cast<std::uint8_t>(group_opcode));
  U64(out, group_start);
  U64(out, group_length);
  End(out, c);
}

void AppendDataEnd(std::string* out, std::uint32_t data_section_crc) {
  const std::size_t c = Begin(out, Opcode::kDataEnd);
  U32(out, data_section_crc);
  End(out, c);
}

}  // namespace alphred::record
