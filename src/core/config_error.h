// ConfigError: bad configuration or input at the edges (scenario, robot parameters, CLI).
// what() is one line, "FILE: KEY: PROBLEM", so the user can fix the file without a debugger.
#pragma once

#include <stdexcept>
#include <string>

namespace alphred {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& problem)
      : std::runtime_error(file + ": " + (key.empty() ? "" : key + ": ") + problem),
        file_(file), key_(key), problem_(problem) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, key_, problem_;
};

}  // namespace alphred
