// MpcStance: stance forces from the convex MPC of D 4.3 (mpc/), turned into joint torques
// tau = -J^T R_WB^T f (D 4.3) for the stance-owned legs.
//
// At mpc_rate_hz it builds the MPC input from the locomotion state: the estimate as x0, the
// straight-line reference with yaw-rate blending (D (4.64)), the contact pattern per stage
// (the limb state machines now, the gait schedule after), footholds (the measured foot for
// legs standing now, the footstep plan's for later touchdowns), and, with swing dynamics,
// the predicted swing-leg forces from the planned swing trajectories through the leg
// dynamics (D (4.26)-(4.28)). Between solves it plays the plan's forces stage by stage.
#pragma once

#include <memory>

#include "control/locomotion_controller.h"
#include "gait/gait_schedule.h"
#include "model/leg_dynamics.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "mpc/mpc_solver.h"

namespace alphred {

class MpcStance final : public StanceStrategy {
 public:
  // `expected_solves` sizes the timing buffer. gait_start_s: all feet stand before it.
  MpcStance(const RobotModel& params, const mpc::MpcConfig& config, double rate_hz,
            double swing_height_m, double gait_start_s, double expected_solves);

  const char* name() const override { return "mpc"; }
  void Compute(const LocomotionState& s, std::array<Vec3, kNumLimbs>* tau_nm) override;
  int solver_failures() const override { return static_cast<int>(result_.total_failures); }
  const TimingBuffer* solve_timings() const override { return &timings_; }
  bool wants_safe_stand() const override { return result_.safety == mpc::SafetyState::kSafeStand; }

  // The last input handed to the MPC (for recording benchmark inputs).
  const mpc::MpcInput& last_input() const { return *input_; }
  const mpc::MpcResult& last_result() const { return result_; }

 private:
  void BuildInput(const LocomotionState& s);
  bool DesiredContact(int leg, double t_s, const LocomotionState& s, int stage) const;

  mpc::MpcConfig config_;
  LegDynamics dynamics_;
  std::unique_ptr<mpc::Mpc> mpc_;
  std::unique_ptr<mpc::MpcInput> input_;
  mpc::MpcResult result_;
  GaitPrediction prediction_;
  TimingBuffer timings_;
  double period_s_;
  double swing_height_m_;
  double gait_start_s_;
  double next_solve_s_ = -1.0;
  double solved_at_s_ = 0.0;
};

}  // namespace alphred
