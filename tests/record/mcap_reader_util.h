// Running the MCAP reference reader (tests/record/mcap_reader/read_mcap.mjs, @mcap/core from
// the npm registry, installed by scripts/setup.sh) on a file, and reading what it says.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/app_test_util.h"

namespace alphred::record_test {

namespace fs = std::filesystem;
using app_test::Json;
using app_test::JsonParser;

inline const fs::path kReaderDir = fs::path(ALPHRED_SOURCE_DIR) / "tests/record/mcap_reader";

struct ReaderResult {
  int exit_status = -1;
  std::string out, err;
  Json summary;   // the reader's JSON (when exit_status is 0)
};

// Empty when the reader can run, else why not (a setup step missing: a test failure, not a
// skip, since scripts/setup.sh installs it).
inline std::string ReaderMissing() {
  if (!app_test::HaveProgram("node")) return "node is not installed (run scripts/setup.sh)";
  if (!fs::exists(kReaderDir / "node_modules/@mcap/core/package.json") || !fs::exists(kReaderDir / "node_modules/fzstd")) {
    return "the npm MCAP reader is not installed in " + kReaderDir.string() + " (run scripts/setup.sh)";
  }
  return "";
}

// `node read_mcap.mjs FILE [--dump DUMP]`; stderr goes through a file next to FILE.
inline ReaderResult ReadMcap(const fs::path& file, const fs::path& dump = {}) {
  const fs::path err = file.string() + ".reader_stderr";
  std::string cmd = "node '" + (kReaderDir / "read_mcap.mjs").string() + "' '" + file.string() + "'";
  if (!dump.empty()) cmd += " --dump '" + dump.string() + "'";
  cmd += " 2>'" + err.string() + "'";
  ReaderResult r;
  std::tie(r.exit_status, r.out) = app_test::Shell(cmd);
  r.err = app_test::ReadFile(err);
  if (r.exit_status == 0) r.summary = JsonParser::Parse(r.out);
  return r;
}

// The reader's channel entry for `topic`, or nullptr.
inline const Json* Channel(const Json& summary, const std::string& topic) {
  for (const Json& c : summary.Find("channels")->arr) {
    if (c.Find("topic")->str == topic) return &c;
  }
  return nullptr;
}

// One dumped message.
struct Dumped {
  std::string topic;
  std::uint64_t log_time_ns = 0;
  Json message;
};

inline std::vector<Dumped> ReadDump(const fs::path& dump) {
  std::vector<Dumped> out;
  std::ifstream f(dump);
  for (std::string line; std::getline(f, line);) {
    Json j = JsonParser::Parse(line);
    Dumped d;
    d.topic = j.Find("topic")->str;
    d.log_time_ns = std::stoull(j.Find("log_time_ns")->str);
    d.message = *j.Find("message");
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace alphred::record_test
