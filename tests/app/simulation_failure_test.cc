// A blow-up ends the run as a simulation failure (issue 15 item 2): exit status 1, the reason
// on stdout, and a summary.json that says so — never "no fall" with exit 0. The reference is
// the physics: a 5 kN upward push for a second throws the 17.5 kg robot far past the arena's
// 100 m ceiling (a = 5000 / 17.5 - 9.81 = 276 m/s^2, so 100 m after about 0.85 s).
#include <nlohmann/json.hpp>

#include "app_test_util.h"

namespace alphred::app_test {
namespace {

using SimulationFailure = ScratchTest;

TEST_F(SimulationFailure, ABodyThrownOutOfTheArenaEndsTheRunWithExit1) {
  const fs::path scenario = cwd() / "thrown.yaml";
  std::ofstream(scenario) << "robot: " << kSource << "/robots/alphred2\nduration_s: 3\n"
                          << "disturbances: [{t: 0.5, type: push, force: [0, 0, 5000], duration_s: 1.0}]\n";
  const RunResult r = RunAlphred({"run", scenario.string(), "--out", "out"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 1) << Describe(r);
  EXPECT_NE(r.out.find("SIMULATION FAILED"), std::string::npos) << Describe(r);
  const nlohmann::json s = nlohmann::json::parse(ReadFile(cwd() / "out" / "summary.json"));
  EXPECT_TRUE(s.at("simulation_failed").get<bool>());
  EXPECT_NE(s.at("simulation_failure").get<std::string>().find("left the arena"), std::string::npos);
  // The run stopped at the failure, not at duration_s: 0.5 s + about 0.85 s of flight.
  EXPECT_GT(s.at("sim_time_s").get<double>(), 1.2);
  EXPECT_LT(s.at("sim_time_s").get<double>(), 1.6);
}

// A state estimate gone non-finite (issue 15 item 9) ends the run the same way: the fault
// `nan stream: estimate` makes the estimate published at t = 1.0 s NaN; the run must stop at
// that estimate (the 400 Hz estimator's next update after 1.0 s), not carry on or score it.
TEST_F(SimulationFailure, ANonFiniteEstimateEndsTheRunWithExit1) {
  const fs::path scenario = cwd() / "nan_estimate.yaml";
  std::ofstream(scenario) << "robot: " << kSource << "/robots/alphred2\nduration_s: 3\n"
                          << "faults: [{type: nan, stream: estimate, t: 1.0}]\n";
  const RunResult r = RunAlphred({"run", scenario.string(), "--out", "out"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 1) << Describe(r);
  EXPECT_NE(r.out.find("SIMULATION FAILED"), std::string::npos) << Describe(r);
  const nlohmann::json s = nlohmann::json::parse(ReadFile(cwd() / "out" / "summary.json"));
  EXPECT_TRUE(s.at("simulation_failed").get<bool>());
  EXPECT_EQ(s.at("simulation_failure").get<std::string>(), "the state estimate became non-finite");
  EXPECT_GE(s.at("sim_time_s").get<double>(), 1.0 - 1e-9);
  EXPECT_LE(s.at("sim_time_s").get<double>(), 1.0 + 1.0 / 400 + 1e-3);
}

TEST_F(SimulationFailure, AnOrdinaryRunReportsNoFailure) {
  const fs::path scenario = cwd() / "still.yaml";
  std::ofstream(scenario) << "robot: " << kSource << "/robots/alphred2\nduration_s: 0.2\n";
  const RunResult r = RunAlphred({"run", scenario.string(), "--out", "out"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  const nlohmann::json s = nlohmann::json::parse(ReadFile(cwd() / "out" / "summary.json"));
  EXPECT_FALSE(s.at("simulation_failed").get<bool>());
  EXPECT_EQ(s.at("simulation_failure").get<std::string>(), "");
}

}  // namespace
}  // namespace alphred::app_test
