// Issue 15 item 1: each controller runs at its documented rate (D 2.3), counted from the
// controller cycles the lockstep loop actually ran, not from the configured figure: the
// position PD and the stand controller at pd.rate_hz, the MPC locomotion controller's limbs
// every 1 kHz tick. Before the fix every controller ran 701 times a second whatever the file said.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

std::size_t ControllerCycles(const std::string& yaml) {
  static int n = 0;
  const fs::path p = fs::temp_directory_path() /
                     ("alphred_rate_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".yaml");
  std::ofstream(p, std::ios::binary) << "robot: " << ALPHRED_SOURCE_DIR << "/robots/alphred2\n" << yaml;
  Simulation sim(LoadScenario(p.string()));
  fs::remove(p);
  while (sim.time_s() < 1.0 - 1e-9) sim.Tick();
  return sim.controller_timings().count;
}

// Over the first simulated second: one cycle at t = 0, then one per period (the lockstep
// divider fires on the tick that crosses each period's boundary).
TEST(ControllerRate, StandRunsAtPdRate) {
  EXPECT_EQ(ControllerCycles("duration_s: 2\npd: {rate_hz: 100}\n"), 100u);
  EXPECT_EQ(ControllerCycles("duration_s: 2\n"), 700u);   // the default, D 2.3
}

TEST(ControllerRate, PdLocomotionRunsAtPdRate) {
  EXPECT_EQ(ControllerCycles("duration_s: 2\nmode: dynamic\ncontroller: pd\npd: {rate_hz: 500}\n"), 500u);
}

TEST(ControllerRate, MpcLocomotionRunsEveryHalTick) {
  EXPECT_EQ(ControllerCycles("duration_s: 2\nmode: dynamic\ncontroller: mpc\npd: {rate_hz: 100}\n"), 1000u);
}

}  // namespace
}  // namespace alphred
