#include "core/json.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "core/config_error.h"

namespace alphred {

Json ParseJson(const std::string& text, const std::string& file) {
  // One set of keys per open object: nlohmann itself would keep the last of two equal keys.
  std::vector<std::set<std::string>> keys;
  const Json::parser_callback_t reject_duplicates = [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    else if (event == Json::parse_event_t::object_end) keys.pop_back();
    else if (event == Json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
      throw ConfigError(file, parsed.get<std::string>(), "appears twice");
    return true;
  };
  try {
    return Json::parse(text, reject_duplicates);
  } catch (const Json::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 12: ...".
    const std::string what = e.what();
    const std::size_t tag_end = what.find("] ");
    throw ConfigError(file, "", "not valid JSON: " + (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
  }
}

Json ReadJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseJson(buffer.str(), path);
}

std::string DescribeJson(const Json& v) {
  if (v.is_array()) return "a list";
  if (v.is_object()) return "an object";
  if (v.is_string()) return "the string '" + v.get<std::string>() + "'";
  return v.dump();   // null, true, false, a number
}

double JsonNumber(const Json& v, const std::string& file, const std::string& path) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) throw ConfigError(file, path, "expected a number, got " + DescribeJson(v));
  return v.get<double>();
}

std::vector<double> JsonNumbers(const Json& v, const std::string& file, const std::string& path,
                                std::size_t length) {
  if (!v.is_array() || v.size() != length) {
    throw ConfigError(file, path, "expected a list of " + std::to_string(length) + " numbers, got " +
                                      (v.is_array() ? std::to_string(v.size()) + " entries" : DescribeJson(v)));
  }
  std::vector<double> out(length);
  for (std::size_t i = 0; i < length; ++i) out[i] = JsonNumber(v[i], file, path + "[" + std::to_string(i) + "]");
  return out;
}

JsonObjectReader::JsonObjectReader(const Json& object, const std::string& file, std::string path)
    : object_(object), file_(file), path_(std::move(path)) {
  if (!object_.is_object()) throw ConfigError(file_, path_, "expected an object, got " + DescribeJson(object_));
}

void JsonObjectReader::Fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(file_, Path(key), problem);
}

std::string JsonObjectReader::Path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

const Json& JsonObjectReader::Get(const std::string& key) {
  read_.insert(key);
  const auto it = object_.find(key);
  if (it == object_.end()) Fail(key, "missing");
  return *it;
}

double JsonObjectReader::Number(const std::string& key) { return JsonNumber(Get(key), file_, Path(key)); }

int JsonObjectReader::Int(const std::string& key) {
  const Json& v = Get(key);
  const double d = v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
  if (!(std::abs(d) < 1e9) || d != std::floor(d)) Fail(key, "expected an integer, got " + DescribeJson(v));
  return static_cast<int>(d);
}

bool JsonObjectReader::Bool(const std::string& key) {
  const Json& v = Get(key);
  if (!v.is_boolean()) Fail(key, "expected true or false, got " + DescribeJson(v));
  return v.get<bool>();
}

std::string JsonObjectReader::String(const std::string& key) {
  const Json& v = Get(key);
  if (!v.is_string()) Fail(key, "expected a string, got " + DescribeJson(v));
  return v.get<std::string>();
}

const Json& JsonObjectReader::Array(const std::string& key) {
  const Json& v = Get(key);
  if (!v.is_array()) Fail(key, "expected a list, got " + DescribeJson(v));
  return v;
}

std::vector<double> JsonObjectReader::Numbers(const std::string& key, std::size_t length) {
  return JsonNumbers(Get(key), file_, Path(key), length);
}

void JsonObjectReader::Finish() const {
  for (const auto& [key, value] : object_.items()) {
    if (read_.count(key) == 0) Fail(key, "unknown field");
  }
}

}  // namespace alphred
