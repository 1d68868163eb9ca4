#include "record/json_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace alphred::record {

void JsonText::clear() {
  out_.clear();
  first_.clear();
  after_key_ = false;
}

void JsonText::Separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
  }
}

JsonText& JsonText::BeginObject() {
  Separate();
  out_ += '{';
  first_.push_back(true);
  return *this;
}
JsonText& JsonText::EndObject() {
  out_ += '}';
  first_.pop_back();
  return *this;
}
JsonText& JsonText::BeginArray() {
  Separate();
  out_ += '[';
  first_.push_back(true);
  return *this;
}
JsonText& JsonText::EndArray() {
  out_ += ']';
  first_.pop_back();
  return *this;
}

JsonText& JsonText::Key(std::string_view key) {
  String(key);
  out_ += ':';
  after_key_ = true;
  return *this;
}

JsonText& JsonText::Number(double v) {
  Separate();
  if (!std::isfinite(v)) {
    out_ += "null";
    return *this;
  }
  char buf[32];
  out_.append(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
  return *this;
}

JsonText& JsonText::Int(long long v) {
  Separate();
  char buf[24];
  out_.append(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
  return *this;
}

JsonText& JsonText::String(std::string_view s) {
  Separate();
  out_ += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out_ += '\\';
      out_ += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out_ += buf;
    } else {
      out_ += c;
    }
  }
  out_ += '"';
  return *this;
}

JsonText& JsonText::Bool(bool b) {
  Separate();
  out_ += b ? "true" : "false";
  return *this;
}

JsonText& JsonText::Xyz(std::string_view key, double x, double y, double z) {
  return Key(key).BeginObject().Field("x", x).Field("y", y).Field("z", z).EndObject();
}

JsonText& JsonText::Xyzw(std::string_view key, double x, double y, double z, double w) {
  return Key(key).BeginObject().Field("x", x).Field("y", y).Field("z", z).Field("w", w).EndObject();
}

}  // namespace alphred::record
