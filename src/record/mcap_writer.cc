#include "record/mcap_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#ifdef ALPHRED_HAVE_ZSTD
#include <zstd.h>
#endif

#include "record/crc32.h"

namespace alphred::record {

std::string_view to_string(McapCompression c) { return c == McapCompression::kZstd ? "zstd" : ""; }

bool ZstdAvailable() {
#ifdef ALPHRED_HAVE_ZSTD
  return true;
#else
  return false;
#endif
}

McapWriter::McapWriter(McapWriterOptions options)
    : options_(std::move(options)),
      compression_(options_.compression == McapCompression::kZstd && ZstdAvailable() ? McapCompression::kZstd
                                                                                    : McapCompression::kNone) {}

McapWriter::~McapWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_path_.c_str());
  }
}

void McapWriter::Fail(const std::string& what) {
  if (error_.empty()) error_ = tmp_path_ + ": " + what;
}

void McapWriter::Write(std::string_view bytes, bool data_section) {
  if (!file_ || !error_.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) Fail(std::strerror(errno));
  if (data_section) data_crc_ = Crc32Update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

bool McapWriter::Open(const std::string& path, std::string* error) {
  path_ = path;
  tmp_path_ = path + ".tmp";
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (!file_) {
    *error = tmp_path_ + ": cannot create: " + std::strerror(errno);
    return false;
  }
  data_crc_ = Crc32Init();
  std::string head(kMcapMagic);
  AppendHeader(&head, options_.profile, options_.library);
  Write(head, true);
  return true;
}

std::uint16_t McapWriter::AddSchema(std::string_view name, std::string_view encoding, std::string_view data) {
  schemas_.push_back({std::string(name), std::string(encoding), std::string(data)});
  const auto id = static_cast<std::uint16_t>(schemas_.size());
  AppendSchema(&chunk_, id, name, encoding, data);
  return id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, std::string_view topic,
                                     std::string_view message_encoding, const KeyValues& metadata) {
  channels_.push_back({schema_id, std::string(topic), std::string(message_encoding), metadata});
  chunk_index_entries_.emplace_back();
  channel_counts_.push_back(0);
  const auto id = static_cast<std::uint16_t>(channels_.size());
  AppendChannel(&chunk_, id, schema_id, topic, message_encoding, metadata);
  return id;
}

void McapWriter::WriteMessage(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data) {
  Channel& c = channels_.at(channel_id - 1u);
  chunk_index_entries_[channel_id - 1u].emplace_back(log_time_ns, chunk_.size());
  AppendMessage(&chunk_, channel_id, c.sequence++, log_time_ns, log_time_ns, data);
  if (!chunk_has_messages_) {
    chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
    chunk_has_messages_ = true;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  if (stats_.message_count == 0) stats_.message_start_time_ns = stats_.message_end_time_ns = log_time_ns;
  stats_.message_start_time_ns = std::min(stats_.message_start_time_ns, log_time_ns);
  stats_.message_end_time_ns = std::max(stats_.message_end_time_ns, log_time_ns);
  ++stats_.message_count;
  ++channel_counts_[channel_id - 1u];
  if (chunk_.size() >= options_.chunk_size_bytes) FlushChunk();
}

void McapWriter::FlushChunk() {
  if (chunk_.empty()) return;
  std::string compressed;
  std::string_view records = chunk_;
#ifdef ALPHRED_HAVE_ZSTD
  if (compression_ == McapCompression::kZstd) {
    compressed.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(),
                                        options_.zstd_level);
    if (ZSTD_isError(n)) {
      Fail(std::string("zstd: ") + ZSTD_getErrorName(n));
      return;
    }
    compressed.resize(n);
    records = compressed;
  }
#endif
  ChunkIndex index;
  index.message_start_time_ns = chunk_has_messages_ ? chunk_start_ns_ : 0;
  index.message_end_time_ns = chunk_has_messages_ ? chunk_end_ns_ : 0;
  index.chunk_start_offset = offset_;
  index.compression = std::string(to_string(compression_));
  index.compressed_size = records.size();
  index.uncompressed_size = chunk_.size();
  std::string record;
  AppendChunk(&record, index.message_start_time_ns, index.message_end_time_ns, chunk_.size(), Crc32(chunk_),
              index.compression, records);
  index.chunk_length = record.size();
  Write(record, true);
  // One Message Index per channel with messages in the chunk, right after it, by channel id.
  const std::uint64_t indexes_start = offset_;
  for (std::size_t c = 0; c < chunk_index_entries_.size(); ++c) {
    MessageIndexEntries& entries = chunk_index_entries_[c];
    if (entries.empty()) continue;
    index.message_index_offsets.emplace_back(static_cast<std::uint16_t>(c + 1), offset_);
    std::string mi;
    AppendMessageIndex(&mi, static_cast<std::uint16_t>(c + 1), entries);
    Write(mi, true);
    entries.clear();
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_has_messages_ = false;
}

bool McapWriter::Close(std::string* error) {
  if (!file_) {
    *error = path_ + ": not open";
    return false;
  }
  FlushChunk();
  std::string data_end;
  AppendDataEnd(&data_end, Crc32Final(data_crc_));
  Write(data_end, false);

  // Summary: groups by opcode (Schema, Channel, Chunk Index, Statistics), each located by a
  // Summary Offset record.
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::vector<std::pair<Opcode, std::pair<std::uint64_t, std::uint64_t>>> groups;   // opcode, (start, length)
  auto group = [&](Opcode op, std::size_t begin) {
    if (summary.size() > begin) groups.push_back({op, {summary_start + begin, summary.size() - begin}});
  };
  std::size_t begin = summary.size();
  for (std::size_t i = 0; i < schemas_.size(); ++i) {
    AppendSchema(&summary, static_cast<std::uint16_t>(i + 1), schemas_[i].name, schemas_[i].encoding, schemas_[i].data);
  }
  group(Opcode::kSchema, begin);
  begin = summary.size();
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Channel& c = channels_[i];
    AppendChannel(&summary, static_cast<std::uint16_t>(i + 1), c.schema_id, c.topic, c.message_encoding, c.metadata);
  }
  group(Opcode::kChannel, begin);
  begin = summary.size();
  for (const ChunkIndex& ci : chunk_indexes_) AppendChunkIndex(&summary, ci);
  group(Opcode::kChunkIndex, begin);
  begin = summary.size();
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  stats_.chunk_count = static_cast<std::uint32_t>(chunk_indexes_.size());
  stats_.channel_message_counts.clear();
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    stats_.channel_message_counts.emplace_back(static_cast<std::uint16_t>(i + 1), channel_counts_[i]);
  }
  AppendStatistics(&summary, stats_);
  group(Opcode::kStatistics, begin);

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [op, where] : groups) AppendSummaryOffset(&summary, op, where.first, where.second);

  // The summary CRC covers the summary and summary offset sections and the footer up to its
  // own crc field.
  std::string footer;
  AppendFooter(&footer, summary_start, summary_offset_start, 0);
  std::uint32_t crc = Crc32Update(Crc32Init(), summary.data(), summary.size());
  crc = Crc32Final(Crc32Update(crc, footer.data(), footer.size() - 4));
  footer.resize(footer.size() - 4);
  for (int i = 0; i < 4; ++i) footer.push_back(static_cast<char>((crc >> (8 * i)) & 0xFFu));
  Write(summary, false);
  Write(footer, false);
  Write(kMcapMagic, false);

  if (std::fflush(file_) != 0) Fail(std::strerror(errno));
  if (std::fclose(file_) != 0) Fail(std::strerror(errno));
  file_ = nullptr;
  if (error_.empty() && std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    Fail(std::string("cannot rename to ") + path_ + ": " + std::strerror(errno));
  }
  if (!error_.empty()) {
    std::remove(tmp_path_.c_str());
    *error = error_;
    return false;
  }
  return true;
}

}  // namespace alphred::record
