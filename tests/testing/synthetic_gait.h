// Synthetic MPC inputs: a contact schedule, Raibert footholds and swing-foot predictions
// built from the commanded velocity alone. The MPC benchmark (mpc_bench) and the
// closed-loop tests use it until MuJoCo-recorded inputs exist; it is not the gait/plan
// modules' planner, just enough of one to exercise every term of the MPC.
//
// Trot: the robot's diagonal pairs (LimbRoles::TrotPairs) half a cycle apart, stance_s / swing_s.
// Footholds (Raibert, D (3.3) without the capture-point switch): at touchdown time t_td,
//   p_F = p_C(t_td) + Rz(psi(t_td)) r_i + (T_st / 2) v_cmd_W + k_v (v - v_cmd_W),
// r_i the dynamic-mode nominal foot offset, p_C and psi extrapolated from the state with
// the command, k_v = sqrt(h / g). Swing feet move on a cycloid in x-y and a raised cosine
// in z, whose accelerations give the swing predictions of srb_model.h: with a LegDynamics
// pointer by IK and D (4.10) (PredictSwingLeg), without it as a point mass.
#pragma once

#include <array>
#include <string_view>

#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"

namespace alphred::mpc {

enum class SyntheticGaitKind { kStand, kTrot };
std::string_view ToString(SyntheticGaitKind kind);
// Accepts "stand", "trot"; throws ConfigError(file "synthetic_gait", key "kind") otherwise.
SyntheticGaitKind ParseSyntheticGaitKind(std::string_view text);

struct SyntheticGaitParams {
  SyntheticGaitKind kind = SyntheticGaitKind::kTrot;
  double stance_s = 0.25;
  double swing_s = 0.25;
  double swing_height_m = 0.08;
};

class SyntheticGait {
 public:
  // `dynamics` (may be null, must outlive this) selects joint-space swing predictions.
  SyntheticGait(const RobotModel& robot, const MpcConfig& config, const SyntheticGaitParams& gait,
                const LegDynamics* dynamics);

  // Stance state of foot `limb` at time t (s).
  bool InStance(int limb, double t) const;

  // The MPC input for time t and state x0: BuildReference (start at x0's x, y), contacts at
  // t + k dt, footholds and swing predictions. Remembers each stance foot's foothold from
  // its touchdown on, so call it with increasing t. No allocation.
  void Fill(double t, const StateVec& x0, const ReferenceCommand& command, MpcInput* input);

 private:
  // Gait phase in [0, 1) of `limb` at t and the index of its cycle.
  double Phase(int limb, double t, long* cycle) const;
  Vec3 Foothold(int limb, double t_td, double t, const StateVec& x0, const Vec3& v_cmd_W,
                const ReferenceCommand& command) const;
  // Swing foot position and acceleration at time t between liftoff at t_lo from p0 and
  // touchdown at p1.
  void SwingFoot(const Vec3& p0, const Vec3& p1, double tau, Vec3* p, Vec3* v, Vec3* a) const;

  MpcConfig config_;
  SyntheticGaitParams gait_;
  const LegDynamics* dynamics_;
  std::array<Vec2, kNumLimbs> nominal_xy_B_{};
  double foot_z_m_ = 0.0;
  std::array<double, kNumLimbs> offset_{};
  std::array<bool, kNumLimbs> initialized_{};
  std::array<long, kNumLimbs> stance_cycle_{};
  LimbArray3 stance_foothold_ = ZeroLimbArray3();    // foothold of the current / last stance
};

}  // namespace alphred::mpc
