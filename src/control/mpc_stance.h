// MpcStance: stance forces from the convex MPC of D 4.3 (mpc/), turned into joint torques
// tau = -J^T R_WB^T f (D 4.3) for the stance-owned legs.
//
// At mpc_rate_hz it builds the MPC input from the locomotion state: the estimate as x0, the
// straight-line reference with yaw-rate blending (D (4.64)), the contact pattern per stage
// (the limb state machines now, the gait schedule after), footholds (the measured foot for
// legs standing now, the footstep plan's for later touchdowns), and, with swing dynamics,
// the predicted swing-leg forces from the planned swing trajectories through the leg
// dynamics (D (4.26)-(4.28)), and posts it to the MPC unit (control/mpc_unit.h, its own
// loop behind a mailbox). Every cycle it plays the latest solution's forces stage by stage.
#pragma once

#include <memory>

#include <cstdint>

#include "control/locomotion_controller.h"
#include "control/mpc_messages.h"
#include "gait/gait_schedule.h"
#include "model/leg_dynamics.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"

namespace alphred {

class MpcStance final : public StanceStrategy {
 public:
  // Requests at rate_hz through `port` (request and solution mailboxes, both required).
  MpcStance(const RobotModel& params, const mpc::MpcConfig& config, double rate_hz, double swing_height_m,
            const MpcPort& port);

  const char* name() const override { return "mpc"; }
  void Compute(const LocomotionState& s, std::array<Vec3, kNumLimbs>* tau_nm) override;
  int solver_failures() const override { return static_cast<int>(last_result().total_failures); }
  const TimingBuffer* solve_timings() const override { return port_.timings; }
  bool wants_safe_stand() const override {
    return port_.solution->sequence() > cleared_sequence_ && last_result().safety == mpc::SafetyState::kSafeStand;
  }
  // Leaves a safe stand: the next request clears the solver's latch, a solution from before
  // no longer counts, and the next cycle requests at once.
  void Reset() override;

  // The rigid body the MPC plans for from the next request on: e.g. the robot with a package
  // on its back (task/payload.h builds it, D 5.2.4). Its mass and inertia travel in the
  // request (MpcInput::body, so an MPC in another process gets them too) and its CoM offset
  // moves x0 and the reference from the body origin to the combined CoM. False (and the
  // previous body kept) when !mpc::IsValidSrbBody(body). No allocation: callable between
  // any two cycles.
  bool SetBody(const mpc::SrbBody& body);
  // Back to the robot alone (the config's body, CoM at the body origin).
  void ClearBody() { has_body_ = false; }
  // The body set by SetBody, or nullptr for the robot alone.
  const mpc::SrbBody* body() const { return has_body_ ? &body_ : nullptr; }

  // The last input handed to the MPC (for recording benchmark inputs).
  const mpc::MpcInput& last_input() const { return port_.request->Latest().input; }
  const mpc::MpcResult& last_result() const { return port_.solution->Latest().result; }

 private:
  void BuildInput(const LocomotionState& s, mpc::MpcInput* input);
  // Moves x0 and x_ref to the set body's CoM and puts its mass and inertia in the request.
  void ApplyBody(const LocomotionState& s, mpc::MpcInput* input) const;
  bool DesiredContact(int leg, double t_s, const LocomotionState& s, int stage) const;

  mpc::MpcConfig config_;
  LegDynamics dynamics_;
  MpcPort port_;
  GaitPrediction prediction_;
  double period_s_;
  double swing_height_m_;
  double next_solve_s_ = -1.0;
  bool reset_pending_ = false;
  std::uint64_t cleared_sequence_ = 0;
  bool has_body_ = false;
  mpc::SrbBody body_;
};

}  // namespace alphred
