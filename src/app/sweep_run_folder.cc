#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/sweep_executor.h"

namespace alphred::app {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  if (ok) *ok = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool SummaryComplete(const std::string& run_dir) {
  bool ok = false;
  const std::string text = ReadText((fs::path(run_dir) / kRunSummary).string(), &ok);
  if (!ok) return false;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  return j.is_object() && j.contains("fell") && j["fell"].is_boolean();
}

int ReadExitStatus(const std::string& run_dir) {
  bool ok = false;
  const std::string text = ReadText((fs::path(run_dir) / kRunExitStatus).string(), &ok);
  if (!ok) return -1;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || v < 0 || v > 255) return -1;
  for (; *end; ++end)
    if (*end != '\n' && *end != ' ') return -1;
  return static_cast<int>(v);
}


}  // namespace alphred::app
