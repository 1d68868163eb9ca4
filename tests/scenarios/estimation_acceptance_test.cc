// Issue 5 acceptance: the 0.4 m/s MPC trot (scenarios/mpc_trot.yaml, 20 s) on the EKF with the
// sensors' noise on: velocity RMSE <= 0.05 m/s, roll / pitch RMSE <= 0.01 rad, horizontal drift
// <= 3 % of the distance travelled, no fall, velocity tracking within issue 3's 0.05 m/s. The
// UKF runs the same scenario beside it (scenarios/mpc_trot_ukf.yaml) under the same bounds,
// and so does the EKF on low friction (scenarios/mpc_trot_low_friction.yaml, mu = 0.3, where
// feet slip): the estimate recovers from the slips and the robot does not fall.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

void ExpectEstimationAcceptance(const std::string& name, const char* estimator) {
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
  while (!sim.Done()) sim.Tick();
  const RunMetrics m = sim.metrics();
  const EstimationMetrics e = sim.estimation_metrics();
  std::printf("%s (%s): velocity RMSE %.4f m/s, roll/pitch RMSE %.5f rad, drift %.2f %% of %.2f m, yaw drift %.4f rad, "
              "NEES %.1f (9 dof); tracking RMSE %.4f m/s\n",
              name.c_str(), sim.estimator().name(), e.velocity_rmse_mps, e.roll_pitch_rmse_rad,
              100 * e.position_drift_per_m, m.distance_m, e.yaw_drift_rad, e.nees_mean, m.velocity_tracking_rmse_mps);
  EXPECT_STREQ(sim.estimator().name(), estimator);
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.sim_time_s, 20.0, 1e-6);
  EXPECT_LE(e.velocity_rmse_mps, 0.05);
  EXPECT_LE(e.roll_pitch_rmse_rad, 0.01);
  EXPECT_LE(e.position_drift_per_m, 0.03);
  EXPECT_GT(m.distance_m, 6.0);   // it did travel (0.4 m/s for 19 s)
  EXPECT_LE(m.velocity_tracking_rmse_mps, 0.05);
}

TEST(EstimationAcceptance, MpcTrotOnTheEkf) { ExpectEstimationAcceptance("mpc_trot", "ekf"); }
TEST(EstimationAcceptance, MpcTrotOnTheUkf) { ExpectEstimationAcceptance("mpc_trot_ukf", "ukf"); }
TEST(EstimationAcceptance, MpcTrotOnLowFriction) { ExpectEstimationAcceptance("mpc_trot_low_friction", "ekf"); }

}  // namespace
}  // namespace alphred
