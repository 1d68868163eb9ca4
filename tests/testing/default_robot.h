// The default robot (robots/alphred2) for tests that need one, loaded once: the classes under
// test keep references to it.
#pragma once

#include <string>

#include "model/robot_model.h"

namespace alphred::testing {

inline const RobotModel& DefaultRobot() {
  static const RobotModel model = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  return model;
}

}  // namespace alphred::testing
