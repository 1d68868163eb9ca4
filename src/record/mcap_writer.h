// A chunked, indexed MCAP file writer (MCAP format specification, major version 0):
//   magic, Header, Data section [Chunk (Schema, Channel, Message records), Message Index per
//   channel of the chunk]..., Data End (data-section CRC32), Summary section [Schema...,
//   Channel..., Chunk Index..., Statistics], Summary Offset section (one per group), Footer
//   (summary CRC32), magic.
// Chunks are closed once their records reach chunk_size_bytes, and compressed with zstd when
// libzstd was found at configure time (else stored uncompressed: compression ""). Every CRC
// field is filled (crc32.h). The file is written to PATH.tmp and renamed over PATH by Close(),
// so a reader never sees half a file. Offline code (after a run): it allocates and does I/O.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "record/mcap_records.h"

namespace alphred::record {

enum class McapCompression { kNone, kZstd };
std::string_view to_string(McapCompression c);   // "" or "zstd": the Chunk record's field
// True when this build links libzstd (ALPHRED_HAVE_ZSTD).
bool ZstdAvailable();

struct McapWriterOptions {
  // kZstd falls back to kNone in a build without libzstd (see McapWriter::compression()).
  McapCompression compression = McapCompression::kZstd;
  // A chunk is closed when its uncompressed records reach this size. Larger chunks compress
  // better; readers decompress a whole chunk to reach one message.
  std::size_t chunk_size_bytes = 1u << 20;
  // libzstd's fastest regular level: on run.mcap's JSON chunks it took 4 % of the CPU of
  // `perf record alphred run scenarios/mpc_trot.yaml` against 7 % for level 3, and made a
  // smaller file (7.1 vs 7.9 MB).
  int zstd_level = 1;
  std::string profile;         // "": no well-known profile (ours is JSON + JSON Schema)
  std::string library = "alphred";
};

class McapWriter {
 public:
  explicit McapWriter(McapWriterOptions options = {});
  ~McapWriter();   // a file not closed is abandoned: its temporary is removed
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Starts PATH (written as PATH.tmp). False with `error` set when the file cannot be created.
  bool Open(const std::string& path, std::string* error);
  // Registers a schema (ids 1, 2, ...); its record goes into the current chunk and the summary.
  std::uint16_t AddSchema(std::string_view name, std::string_view encoding, std::string_view data);
  // Registers a channel on `schema_id` (ids 1, 2, ...), likewise.
  std::uint16_t AddChannel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                           const KeyValues& metadata = {});
  // One message; publish_time = log_time, sequence = the channel's message count so far.
  void WriteMessage(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data);
  // Writes the last chunk, the Data End, the summary and the footer, then renames the file
  // into place. False with `error` set on an I/O failure (the temporary is removed).
  bool Close(std::string* error);

  // The compression chunks are written with (kNone when zstd was asked for but is missing).
  McapCompression compression() const { return compression_; }
  std::uint64_t message_count() const { return stats_.message_count; }

 private:
  struct Channel {
    std::uint16_t schema_id;
    std::string topic, message_encoding;
    KeyValues metadata;
    std::uint32_t sequence = 0;
  };
  struct Schema {
    std::string name, encoding, data;
  };
  void Write(std::string_view bytes, bool data_section);
  void FlushChunk();
  void Fail(const std::string& what);

  McapWriterOptions options_;
  McapCompression compression_;
  std::string path_, tmp_path_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;               // bytes written so far
  std::uint32_t data_crc_ = 0;             // running CRC32 state of the data section
  std::string error_;                      // first I/O error

  std::vector<Schema> schemas_;            // id - 1
  std::vector<Channel> channels_;          // id - 1
  std::string chunk_;                      // uncompressed records of the open chunk
  std::vector<MessageIndexEntries> chunk_index_entries_;   // per channel (id - 1)
  bool chunk_has_messages_ = false;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics stats_;
  std::vector<std::uint64_t> channel_counts_;   // per channel (id - 1)
};

}  // namespace alphred::record
