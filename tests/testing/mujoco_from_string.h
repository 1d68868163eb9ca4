// An MJCF held in a string (a test's own minimal model) loaded through MuJoCo's virtual file
// system: no temporary file, so tests running in parallel never share one.
#pragma once

#include <string>

#include "testing/mujoco_fixture.h"

namespace alphred::testing {

// The model of `mjcf`, or null with MuJoCo's message in *error.
ModelPtr LoadModelFromString(const std::string& mjcf, std::string* error);

}  // namespace alphred::testing

namespace alphred::test {
using testing::LoadModelFromString;
}  // namespace alphred::test
