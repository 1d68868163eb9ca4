// Strict MuJoCo fixture (STYLE 14): MuJoCo errors throw, and any MuJoCo warning raised while
// a test runs fails it.
#pragma once

#include <gtest/gtest.h>

#include "sim/mujoco_errors.h"

namespace alphred::testing {

class StrictMujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim::InstallMujocoHandlers();
    warnings_at_start_ = sim::MujocoWarningCount();
  }
  void TearDown() override {
    EXPECT_EQ(sim::MujocoWarningCount(), warnings_at_start_)
        << "MuJoCo warned: " << sim::LastMujocoWarning();
  }

 private:
  int warnings_at_start_ = 0;
};

}  // namespace alphred::testing
