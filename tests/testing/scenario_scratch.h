// ScenarioScratch: a gtest fixture for scenario-loader tests. Each test gets its own scratch
// folder (removed after it); Write() puts a scenario there, a fixed head (robot, duration,
// what the tested block needs) followed by the test's own lines, and Error() returns the
// message LoadScenario refuses it with, checking that the message names the file.
// Header-only: the including test links alphred::runtime (LoadScenario).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "core/config_error.h"
#include "runtime/scenario.h"

namespace alphred::testing {

class ScenarioScratch : public ::testing::Test {
 protected:
  // The folder is <temp>/alphred_<tag>_<pid>_<test name>; every scenario starts with `head`.
  ScenarioScratch(std::string tag, std::string head) : tag_(std::move(tag)), head_(std::move(head)) {}

  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("alphred_" + tag_ + "_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // <dir>/s.yaml holding the head and then `lines`; its path.
  std::string Write(const std::string& lines) const {
    const std::filesystem::path p = dir_ / "s.yaml";
    std::ofstream(p) << head_ << lines;
    return p.string();
  }
  // The message LoadScenario throws for the scenario of `lines` (it must name the file), or
  // "" when it loads.
  std::string Error(const std::string& lines) const {
    const std::string path = Write(lines);
    try {
      LoadScenario(path);
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      return what;
    }
    return "";
  }

  std::filesystem::path dir_;

 private:
  std::string tag_;
  std::string head_;
};

}  // namespace alphred::testing
