// McapWriter (record/mcap_writer.h) read back by the MCAP reference reader from npm
// (@mcap/core: indexed and linear reads, every CRC), uncompressed and zstd: the messages
// come back as written, the chunk and message indexes lead to them, the Statistics record
// counts them; a flipped byte in a chunk or in the summary is caught by the reader's CRC
// checks (so the CRCs are the spec's, and the check is live).
#include "record/mcap_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "record/json_text.h"
#include "record/mcap_reader_util.h"

namespace alphred::record_test {
namespace {

using record::McapCompression;
using record::McapWriter;
using record::McapWriterOptions;

class McapWriterReadBack : public app_test::ScratchTest, public ::testing::WithParamInterface<McapCompression> {};

constexpr int kMessages = 1500;

double Value(int i, int channel) { return std::sin(0.37 * i + channel) * std::pow(10.0, (i % 7) - 3); }

// Three channels on two schemas; channel c gets message i at t = 1 ms * i + c ns, so the
// chunks interleave channels; 2 kB chunks make dozens of them.
fs::path WriteTestFile(const fs::path& dir, McapCompression compression, std::string* error) {
  McapWriterOptions o;
  o.compression = compression;
  o.chunk_size_bytes = 2048;
  McapWriter w(o);
  const fs::path path = dir / "test.mcap";
  if (!w.Open(path.string(), error)) return {};
  const auto s1 = w.AddSchema("test.A", "jsonschema", R"({"type": "object"})");
  const auto s2 = w.AddSchema("test.B", "jsonschema", R"({"type": "object", "properties": {}})");
  const std::uint16_t ch[3] = {w.AddChannel(s1, "/a", "json"), w.AddChannel(s1, "/b", "json", {{"k", "v"}}),
                               w.AddChannel(s2, "/c", "json")};
  record::JsonText j;
  for (int i = 0; i < kMessages; ++i) {
    for (int c = 0; c < 3; ++c) {
      if (c == 2 && i % 3) continue;   // /c at a third of the rate
      j.clear();
      j.BeginObject().FieldInt("i", i).Field("v", Value(i, c)).FieldString("s", "\"quoted\"").EndObject();
      w.WriteMessage(ch[c], 1000000ull * i + c, j.str());
    }
  }
  if (!w.Close(error)) return {};
  return path;
}

TEST_P(McapWriterReadBack, ReferenceReaderGetsEveryMessageBack) {
  if (GetParam() == McapCompression::kZstd && !record::ZstdAvailable()) GTEST_SKIP() << "built without libzstd";
  const std::string missing = ReaderMissing();
  ASSERT_TRUE(missing.empty()) << missing;
  std::string error;
  const fs::path file = WriteTestFile(dir_, GetParam(), &error);
  ASSERT_FALSE(file.empty()) << error;
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const ReaderResult r = ReadMcap(file, dir_ / "dump.jsonl");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json& s = r.summary;
  EXPECT_EQ(s.Find("library")->str, "alphred");
  EXPECT_GT(s.Find("chunks")->num, 10);
  ASSERT_EQ(s.Find("compressions")->arr.size(), 1u);
  EXPECT_EQ(s.Find("compressions")->arr[0].str, std::string(record::to_string(GetParam())));
  EXPECT_EQ(Channel(s, "/a")->Find("count")->num, kMessages);
  EXPECT_EQ(Channel(s, "/b")->Find("count")->num, kMessages);
  EXPECT_EQ(Channel(s, "/c")->Find("count")->num, kMessages / 3);
  EXPECT_EQ(Channel(s, "/c")->Find("schema_name")->str, "test.B");
  EXPECT_EQ(Channel(s, "/a")->Find("schema_encoding")->str, "jsonschema");
  EXPECT_EQ(Channel(s, "/a")->Find("message_encoding")->str, "json");

  // Every message comes back with its time and value, bit for bit.
  const std::vector<Dumped> dump = ReadDump(dir_ / "dump.jsonl");
  ASSERT_EQ(dump.size(), static_cast<std::size_t>(2 * kMessages + kMessages / 3));
  std::array<int, 3> next_i{0, 0, 0};
  for (const Dumped& d : dump) {
    const int c = d.topic == "/a" ? 0 : d.topic == "/b" ? 1 : 2;
    const int i = static_cast<int>(d.message.Find("i")->num);
    EXPECT_EQ(i, next_i[c]) << d.topic;
    next_i[c] = i + (c == 2 ? 3 : 1);
    EXPECT_EQ(d.log_time_ns, 1000000ull * i + c);
    EXPECT_EQ(d.message.Find("v")->num, Value(i, c)) << d.topic << " " << i;
    EXPECT_EQ(d.message.Find("s")->str, "\"quoted\"");
  }
}

INSTANTIATE_TEST_SUITE_P(Compression, McapWriterReadBack,
                         ::testing::Values(McapCompression::kNone, McapCompression::kZstd),
                         [](const auto& info) { return info.param == McapCompression::kZstd ? "zstd" : "none"; });

class McapWriterCorruption : public app_test::ScratchTest {
 protected:
  // The file's bytes with byte `at` flipped, written to dir_/NAME.
  fs::path Flip(const fs::path& file, std::size_t at, const char* name) {
    std::string bytes = app_test::ReadFile(file);
    bytes.at(at) = static_cast<char>(bytes.at(at) ^ 0x20);
    const fs::path out = dir_ / name;
    std::ofstream(out, std::ios::binary) << bytes;
    return out;
  }
};

TEST_F(McapWriterCorruption, ReaderCatchesAFlippedByteThroughTheCrcs) {
  const std::string missing = ReaderMissing();
  ASSERT_TRUE(missing.empty()) << missing;
  std::string error;
  const fs::path file = WriteTestFile(dir_, McapCompression::kNone, &error);
  ASSERT_FALSE(file.empty()) << error;
  ASSERT_EQ(ReadMcap(file).exit_status, 0);
  const std::string bytes = app_test::ReadFile(file);
  // Inside a message's JSON in an uncompressed chunk: the chunk CRC no longer matches.
  const std::size_t in_chunk = bytes.find("quoted", bytes.size() / 3);
  ASSERT_NE(in_chunk, std::string::npos);
  const ReaderResult chunk = ReadMcap(Flip(file, in_chunk + 2, "chunk.mcap"));
  EXPECT_EQ(chunk.exit_status, 1);
  EXPECT_NE(chunk.err.find("CRC"), std::string::npos) << chunk.err;
  // Inside the summary (the last Schema record's name there): the summary CRC no longer matches.
  const std::size_t in_summary = bytes.rfind("test.B");
  const ReaderResult summary = ReadMcap(Flip(file, in_summary + 1, "summary.mcap"));
  EXPECT_EQ(summary.exit_status, 1);
  EXPECT_NE(summary.err.find("CRC"), std::string::npos) << summary.err;
}

TEST_F(McapWriterCorruption, EmptyFileIsValid) {
  const std::string missing = ReaderMissing();
  ASSERT_TRUE(missing.empty()) << missing;
  McapWriter w;
  std::string error;
  ASSERT_TRUE(w.Open((dir_ / "empty.mcap").string(), &error)) << error;
  ASSERT_TRUE(w.Close(&error)) << error;
  const ReaderResult r = ReadMcap(dir_ / "empty.mcap");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.summary.Find("message_count")->num, 0);
  EXPECT_EQ(r.summary.Find("chunks")->num, 0);
}

TEST_F(McapWriterCorruption, UnwritableFolderIsAnErrorNamingTheFile) {
  McapWriter w;
  std::string error;
  EXPECT_FALSE(w.Open((dir_ / "no_such_folder" / "x.mcap").string(), &error));
  EXPECT_NE(error.find("no_such_folder/x.mcap.tmp"), std::string::npos) << error;
}

}  // namespace
}  // namespace alphred::record_test
