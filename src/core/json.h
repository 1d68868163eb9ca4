// JSON in and out through nlohmann-json (Debian's nlohmann-json3-dev): summary.json, plan
// files, `alphred bench --json`. Writing is nlohmann's (`Json::dump`; a non-finite number is
// written as null). Ours is only a thin strict layer for reading files back: nlohmann keeps
// the last of two equal keys and converts between types on request, and a file of ours with
// a duplicated, misspelled or mistyped field must be refused with the file and the field
// named (STYLE.md 8), as the scenario loader does for YAML.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace alphred {

// Objects keep their members in insertion order: files read top-down as they were written.
using Json = nlohmann::ordered_json;

// Parses `text`, the content of `file` (named in errors). Throws ConfigError(file, "",
// "not valid JSON: ...") for bad syntax and ConfigError(file, KEY, "appears twice") for a key
// given twice in one object.
Json ParseJson(const std::string& text, const std::string& file);

// ParseJson of the file's content; ConfigError(path, "", "cannot open file") when unreadable.
Json ReadJsonFile(const std::string& path);

// "a list", "an object", "the string 'x'", "true", "3.5", "null": for error messages.
std::string DescribeJson(const Json& v);

// A number at `path` of `file`; null reads as NaN (JSON has no infinity or NaN, and our
// writers spell a non-finite number null). Anything else throws ConfigError(file, path, ...).
double JsonNumber(const Json& v, const std::string& file, const std::string& path);

// A list of exactly `length` numbers (JsonNumber each).
std::vector<double> JsonNumbers(const Json& v, const std::string& file, const std::string& path,
                                std::size_t length);

// One JSON object read strictly: members are read by name with their type checked, and
// Finish() rejects every member that was not read. Errors are ConfigError(file, "<path>.<key>",
// problem), e.g. "plans/plan_003.json: feet[2].steps[0].alpha: expected a number, got a list".
class JsonObjectReader {
 public:
  // `path` is where the object sits in the file ("" for the top level, "feet[2]", ...).
  JsonObjectReader(const Json& object, const std::string& file, std::string path);
  JsonObjectReader(Json&& object, const std::string& file, std::string path) = delete;   // it keeps a reference

  const Json& Get(const std::string& key);   // the member; "missing" when absent
  double Number(const std::string& key);     // JsonNumber
  int Int(const std::string& key);           // a whole number below 1e9 in magnitude
  bool Bool(const std::string& key);
  std::string String(const std::string& key);
  const Json& Array(const std::string& key);
  std::vector<double> Numbers(const std::string& key, std::size_t length);
  // Throws for the first member no getter asked for ("unknown field").
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;
  // The member's path in the file: path.key, or key at the top level.
  std::string Path(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  const Json& object_;
  std::string file_, path_;
  std::set<std::string> read_;
};

}  // namespace alphred
