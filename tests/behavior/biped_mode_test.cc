// The biped mode on MuJoCo under the EKF (issue 12 item 4's acceptance, driven directly until
// the mode machine runs it from scenarios/biped_balance.yaml): from omni's stance into the
// biped stance on the two winged feet, 30 s of balance with the free limbs moving through
// their workspace, a lateral and a forward push of 0.3 m/s, back to omni's stance; no fall,
// and the CoM inside the support polygon (its margin > 0) at every cycle. The references
// are independent of the controller: the fall test and the tilt come from MuJoCo's state,
// the margin from SupportMargin over the contact points.
#include <gtest/gtest.h>

#include <cmath>

#include "biped_driver.h"
#include "model/robot_model.h"

namespace alphred::test {
namespace {

const RobotModel& Model() {
  static const RobotModel model = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return model;
}

BipedRunConfig Acceptance() {
  BipedRunConfig c;
  c.balance_s = 30.0;
  c.pushes = {{8.0, Vec3(0.0, 0.3, 0.0)}, {18.0, Vec3(0.3, 0.0, 0.0)}};
  return c;
}

TEST(BipedMode, BalancesThirtySecondsWithPushesAndReturnsToOmni) {
  const BipedRunResult r = RunBiped(Model(), Acceptance());
  ASSERT_TRUE(r.can_enter) << r.reason;
  EXPECT_TRUE(r.entered) << r.reason;
  EXPECT_TRUE(r.exited) << r.reason;
  EXPECT_FALSE(r.failed) << r.reason;
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.min_margin_m, 0.0);
  EXPECT_GT(r.min_margin_balance_m, 0.0);
  EXPECT_LT(r.max_tilt_rad, 0.2);
  EXPECT_EQ(r.nonfinite_commands, 0);
  // The free limbs did move through their workspace (the 8 cm amplitudes, both ways).
  EXPECT_GT(r.max_free_foot_travel_m, 0.1);
  std::printf("biped: least margin with limb %d stepping %s, CoM %.4f m from its reference\n", r.min_margin_step_limb,
              r.min_margin_to_biped ? "in" : "out", r.min_margin_com_error_m);
  std::printf("biped: balance from %.2f s, done at %.2f s, min margin %.4f m in %s (balance %.4f m), max tilt %.4f rad, "
              "max |p_WB est - truth| %.4f m\n",
              r.t_balance_start_s, r.t_done_s, r.min_margin_m, r.min_margin_phase, r.min_margin_balance_m, r.max_tilt_rad,
              r.max_estimate_error_m);
}

// Body height within the legs' range: high (issue 13's shelf) and low, held to a few mm.
TEST(BipedMode, HoldsTheBodyHeightItIsGiven) {
  BipedRunConfig c;
  c.balance_s = 22.0;
  c.mode.move_free_limbs = false;
  c.heights = {{1.0, 0.54}, {11.0, 0.32}};
  const BipedRunResult r = RunBiped(Model(), c);
  ASSERT_TRUE(r.entered) << r.reason;
  EXPECT_TRUE(r.exited) << r.reason;
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.min_margin_m, 0.0);
  EXPECT_LT(r.max_height_error_m, 0.01);
  std::printf("biped heights: max |height - reference| %.4f m\n", r.max_height_error_m);
}

}  // namespace
}  // namespace alphred::test
