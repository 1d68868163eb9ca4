// A small lockstep driver for the biped mode against MuJoCo directly (until the mode machine
// drives it from a scenario): MujocoRobot (1 kHz), the EKF (400 Hz), the contact stage and
// the mode (700 Hz, as runtime/stack.cc runs controllers). The first second stands in omni's
// stance under the stand controller so the estimator settles; then the mode enters, balances
// for balance_s with its free limbs moving, takes the pushes (body velocity impulses, as the
// scenario's `disturbances: impulse`, timed from the start of the balance), and exits.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "behavior/biped_mode.h"
#include "model/robot_model.h"

namespace alphred::test {

struct BipedPush {
  double t_after_balance_s = 0.0;
  Vec3 delta_v_B_mps = Vec3::Zero();   // body frame at the push (x forward, y left)
};

struct BipedRunConfig {
  unsigned seed = 1;
  double friction = 1.0;
  bool ekf = true;               // false: ground truth
  double balance_s = 30.0;
  std::vector<BipedPush> pushes;
  std::vector<std::pair<double, double>> heights;   // (t after balance start, height), SetBodyHeight
  BipedConfig mode;
  double timeout_s = 90.0;
  // Called once when the mode activates and once when it is done or has failed (the
  // allocation test counts between them: every tick of the mode, physics included).
  std::function<void()> on_mode_start, on_mode_end;
};

struct BipedRunResult {
  bool can_enter = false;
  bool entered = false;           // reached the balance
  bool exited = false;            // back in omni's stance: kDone
  bool failed = false;            // the mode reported kFailed
  std::string reason;
  bool fell = false;              // base below half its height, |roll| or |pitch| > 1 rad, body contact
  double min_margin_m = 0.0;      // over the whole mode (entry, balance, exit)
  double min_margin_balance_m = 0.0;
  const char* min_margin_phase = "";   // ToString(BipedMode::Phase) where min_margin_m was
  int min_margin_step_limb = -1;       // and the stepping foot then, and which way
  bool min_margin_to_biped = true;
  double min_margin_com_error_m = 0.0; // |CoM - its reference| (xy) then
  double max_tilt_rad = 0.0;      // max |roll|, |pitch| in the mode
  double max_height_error_m = 0.0;   // |body height - reference|, last 2 s of each held height
  double t_balance_start_s = 0.0, t_done_s = 0.0;
  int nonfinite_commands = 0;     // commands the HAL rejected
  double max_free_foot_travel_m = 0.0;   // free feet's span of motion in B during the balance
  double max_estimate_error_m = 0.0;     // |p_WB estimate - truth| in the mode
};

BipedRunResult RunBiped(const RobotModel& model, const BipedRunConfig& config);

}  // namespace alphred::test
