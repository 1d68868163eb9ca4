// Compact JSON text for MCAP messages ("json" message encoding): objects, arrays, numbers in
// the shortest form that reads back the same double (std::to_chars), non-finite numbers as
// null (JSON has none), escaped strings. One message is built at a time; clear() reuses the
// buffer. Offline code, not for the control cycle.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace alphred::record {

class JsonText {
 public:
  JsonText& BeginObject();
  JsonText& EndObject();
  JsonText& BeginArray();
  JsonText& EndArray();
  JsonText& Key(std::string_view key);
  JsonText& Number(double v);
  JsonText& Int(long long v);
  JsonText& String(std::string_view s);
  JsonText& Bool(bool b);
  // Key + value shorthands.
  JsonText& Field(std::string_view key, double v) { return Key(key).Number(v); }
  JsonText& FieldInt(std::string_view key, long long v) { return Key(key).Int(v); }
  JsonText& FieldString(std::string_view key, std::string_view s) { return Key(key).String(s); }
  JsonText& FieldBool(std::string_view key, bool b) { return Key(key).Bool(b); }
  // {"x": x, "y": y, "z": z} (and "w" when given): the Foxglove Vector3 / Quaternion layout.
  JsonText& Xyz(std::string_view key, double x, double y, double z);
  JsonText& Xyzw(std::string_view key, double x, double y, double z, double w);

  const std::string& str() const { return out_; }
  void clear();

 private:
  void Separate();
  std::string out_;
  std::vector<bool> first_;   // per open container: nothing written yet
  bool after_key_ = false;
};

}  // namespace alphred::record
