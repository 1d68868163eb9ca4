// A minimal streaming JSON writer for summary.json and `--json` outputs: objects, arrays,
// numbers (non-finite numbers become null), strings (escaped), booleans.
#pragma once

#include <string>
#include <vector>

namespace alphred {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(const std::string& key);
  JsonWriter& Number(double v);
  JsonWriter& Int(long long v);
  JsonWriter& String(const std::string& s);
  JsonWriter& Bool(bool b);
  JsonWriter& Null();
  const std::string& str() const { return out_; }

 private:
  void Separate();
  void Indent();
  void Quote(const std::string& s);
  std::string out_;
  std::vector<bool> first_;   // per open container: no element written yet
  bool after_key_ = false;
};

// Writes `text` to `path` atomically: a temporary file in the same folder, then rename, so a
// reader never sees half a file. Returns false (and leaves no temporary) on failure.
bool WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace alphred
