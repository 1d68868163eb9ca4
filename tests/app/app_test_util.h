// Shared pieces of the end-to-end tests of the `alphred` binary: the one place for their
// tolerances, a scratch folder per test, running the binary with its output captured, JSON
// output as a tree and a CSV reader for log.csv.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/json.h"

namespace alphred::app_test {

namespace fs = std::filesystem;

inline const std::string kSource = ALPHRED_SOURCE_DIR;
inline const std::string kBinary = ALPHRED_BINARY;
inline const std::string kStandScenario = kSource + "/scenarios/stand.yaml";
inline const std::string kData = kSource + "/tests/app/data";
inline const std::string kRuntimeBad = kSource + "/tests/runtime/data/bad";

// ---- Tolerances (all of them, for every test in tests/app) ----------------------------------
namespace tol {
// Issue 2 acceptance for scenarios/stand.yaml: from this time to the end the base is within
// kStandHeightM of the omni stance's nominal height and roll and pitch within kStandTiltRad.
constexpr double kStandSettledAfterS = 3.0;
constexpr double kStandHeightM = 0.02;
constexpr double kStandTiltRad = 0.02;
// summary.json against log.csv of the same run: both print 9 significant digits; the
// summary's extremes come from every 1 kHz tick, the log from its own rows, so the summary's
// extremes must bound the log's up to print rounding.
constexpr double kPrintRound = 1e-7;
// The log's rows are at most this far apart in time when sampled for the summary checks.
constexpr double kSimTimeS = 1e-6;
// --video: 30 fps for the 5 s stand scenario.
constexpr int kVideoWidth = 640;
constexpr int kVideoHeight = 480;
constexpr int kVideoFrames = 150;
constexpr int kVideoFrameSlack = 2;
// The body's orange (MJCF rgba 0.85 0.55 0.15 = 217 140 38) under lighting and shading.
constexpr int kOrangeMinR = 150, kOrangeMinG = 80, kOrangeMaxG = 170, kOrangeMaxB = 90;
constexpr double kOrangeMinFraction = 0.005;   // of all pixels
// The orange cluster's centroid lies in the middle half of the image in x and in y.
constexpr double kCentreBoxFraction = 0.25;    // max |centroid - centre| / size
// `alphred report`'s Table 5.1 against the scenario files and summary.json: half a printed digit
// (sizes %.1f cm, hip yaws %.1f deg, windows and the foot %.3f m) and a little for the rounding.
constexpr double kTableCm = 0.05 + 1e-9;
constexpr double kTableDeg = 0.05 + 1e-9;
constexpr double kTableM = 0.0005 + 1e-9;
}  // namespace tol

// ---- Scratch folder -------------------------------------------------------------------------
// A fresh folder per test under the system's temporary folder, removed afterwards (kept when
// the test failed, for a look). It has a working directory for the binary (`cwd()`), and a
// folder for captured output (`io()`), so a test can check that nothing else was written.
class ScratchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "alphred_app_test_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
    fs::create_directories(cwd());
    fs::create_directories(io());
  }
  void TearDown() override {
    if (!HasFailure()) {
      std::error_code ec;
      fs::remove_all(dir_, ec);
    } else {
      std::fprintf(stderr, "(test files kept in %s)\n", dir_.c_str());
    }
  }
  fs::path cwd() const { return dir_ / "cwd"; }
  fs::path io() const { return dir_ / "io"; }
  fs::path dir_;
};

// ---- Running the binary ---------------------------------------------------------------------
struct RunResult {
  int exit_status = -1;   // -1 when the process did not exit normally (signal)
  int signal = 0;
  std::string out, err;
};

inline std::string ReadFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs `alphred ARGS...` with fork/exec in the folder `cwd`, stdin from /dev/null, stdout and
// stderr captured through files in `io` (not a terminal, so no progress bar).
inline RunResult RunAlphred(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& io) {
  const std::string out_path = (io / "stdout").string(), err_path = (io / "stderr").string();
  std::vector<std::string> argv_s = {kBinary};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 ||
        chdir(cwd.c_str()) != 0) {
      _exit(127);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) throw std::runtime_error("waitpid failed");
  RunResult r;
  if (WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = ReadFile(out_path);
  r.err = ReadFile(err_path);
  return r;
}

inline std::string Describe(const RunResult& r) {
  return "exit status " + std::to_string(r.exit_status) +
         (r.signal ? " (signal " + std::to_string(r.signal) + ")" : "") + "\n--- stdout:\n" + r.out +
         "--- stderr:\n" + r.err;
}

// Output of a shell command (for ffprobe / ffmpeg), with its exit status.
inline std::pair<int, std::string> Shell(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(command.c_str(), "r"), pclose);
  if (!p) return {-1, ""};
  std::string s;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p.get())) > 0) s.append(buf, n);
  const int status = pclose(p.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s};
}

inline bool HaveProgram(const std::string& name) {
  return Shell("command -v " + name + " >/dev/null 2>&1").first == 0;
}

// ---- JSON -----------------------------------------------------------------------------------
// summary.json and bench output as a plain tree, read by nlohmann-json through core's strict
// ParseJson (malformed text, trailing garbage and duplicate keys throw).
struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool b = false;
  double num = 0.0;
  std::string str;
  std::vector<Json> arr;
  std::vector<std::pair<std::string, Json>> obj;   // in file order

  bool is_null() const { return type == Type::kNull; }
  bool is_number() const { return type == Type::kNumber; }
  bool is_object() const { return type == Type::kObject; }
  bool is_array() const { return type == Type::kArray; }
  bool is_bool() const { return type == Type::kBool; }
  bool is_string() const { return type == Type::kString; }
  // The member `key` of an object, or nullptr.
  const Json* Find(const std::string& key) const {
    for (const auto& [k, v] : obj) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

class JsonParser {
 public:
  static Json Parse(const std::string& text) { return From(alphred::ParseJson(text, "JSON text")); }

 private:
  static Json From(const nlohmann::ordered_json& j) {
    Json v;
    if (j.is_boolean()) {
      v.type = Json::Type::kBool;
      v.b = j.get<bool>();
    } else if (j.is_number()) {
      v.type = Json::Type::kNumber;
      v.num = j.get<double>();
    } else if (j.is_string()) {
      v.type = Json::Type::kString;
      v.str = j.get<std::string>();
    } else if (j.is_array()) {
      v.type = Json::Type::kArray;
      for (const auto& e : j) v.arr.push_back(From(e));
    } else if (j.is_object()) {
      v.type = Json::Type::kObject;
      for (const auto& [k, e] : j.items()) v.obj.emplace_back(k, From(e));
    }
    return v;
  }
};

// ---- log.csv --------------------------------------------------------------------------------
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // Index of a column; throws when absent.
  std::size_t Col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error("log.csv has no column '" + name + "'");
  }
};

// Reads a numeric CSV with one header row. Throws on a row of the wrong width or a cell that
// is not a number.
inline Csv ReadCsv(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot open " + path.string());
  Csv csv;
  std::string line;
  if (!std::getline(f, line)) throw std::runtime_error(path.string() + ": empty");
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) csv.header.push_back(cell);
  for (std::size_t n = 2; std::getline(f, line); ++n) {
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') {
        throw std::runtime_error(path.string() + ":" + std::to_string(n) + ": not a number: '" + cell + "'");
      }
      row.push_back(v);
    }
    if (row.size() != csv.header.size()) {
      throw std::runtime_error(path.string() + ":" + std::to_string(n) + ": " + std::to_string(row.size()) +
                               " cells, header has " + std::to_string(csv.header.size()));
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

inline bool FolderMissingOrEmpty(const fs::path& p) {
  return !fs::exists(p) || (fs::is_directory(p) && fs::is_empty(p));
}

// Number of lines in `s` (a final line without '\n' counts too).
inline int LineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  if (!s.empty() && s.back() != '\n') ++n;
  return n;
}

}  // namespace alphred::app_test
