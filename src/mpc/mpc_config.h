// Typed configuration of the convex MPC (D 4.3). The robot's numbers (mass, inertia, the
// weights of D Table 4.1) come from the robot model: MakeMpcConfig(model).
//
// Units are SI; forces in N, weights dimensionless multipliers of squared state errors in
// the state's own units (rad, m, rad/s, m/s). Validate() throws ConfigError naming the key.
#pragma once

#include <string_view>

#include "core/types.h"
#include "model/robot_model.h"
#include "qp/qp_types.h"

namespace alphred::mpc {

// kDirect: the sparse stagewise QP D (4.56)-(4.62), states and forces as variables, solved by
// the stagewise backend (Riccati interior point by default).
// kIndirect: the condensed QP D (4.47)-(4.55), forces only, solved by our dense solver.
enum class MpcForm { kDirect, kIndirect };
std::string_view ToString(MpcForm form);
// Accepts "direct", "indirect"; throws ConfigError(file "mpc", key "form") otherwise.
MpcForm ParseMpcForm(std::string_view text);

// How a swing leg's predicted motion acts on the body (srb_model.h, PredictSwingLeg):
// kFootForce: the equivalent foot force -J^-T (tau_ff - G) at the foot, exact for a point
// mass at the foot on massless links (the default since issue 3); kHipWrench: the limb's
// momentum rates by RNEA, at the hip (exact for the fixed-base limb of D 4.1.2, checked
// against MuJoCo).
enum class SwingReaction { kFootForce, kHipWrench };
std::string_view ToString(SwingReaction reaction);
// Accepts "foot_force", "hip_wrench"; throws ConfigError(file "mpc", key "swing_reaction").
SwingReaction ParseSwingReaction(std::string_view text);

// The state weight diagonal L and force weight alpha of D (4.57) (model/robot_parts.h): the
// robot's tuning, robot.yaml `mpc_weights`.
using MpcWeights = alphred::MpcWeights;

struct MpcConfig {
  // Horizon N (1 .. qp::kMaxHorizon) and step dt (s). N dt should span about one gait
  // cycle (D: 10-15 steps); 10 x 0.03 s = 0.3 s covers a 0.25 s / 0.25 s trot's next
  // touchdown.
  int horizon = 10;
  double dt_s = 0.03;
  MpcForm form = MpcForm::kDirect;
  // The direct form's stagewise backend: kActiveSet (ours, the default: exact, warm-started
  // active set with the interior point as fallback), kRiccati (ours, the interior point
  // alone), kDense (condenses inside the backend), kIpopt (reference; allocates, for tests and benchmarks only). The
  // indirect form always condenses here and solves with our dense solver, as D 4.3.4.1.
  qp::QpBackendKind backend = qp::QpBackendKind::kActiveSet;
  qp::QpSolverOptions solver;

  // Include the predicted swing-leg forces and moments D (4.26)-(4.28).
  bool swing_dynamics = true;
  // Its reaction on the body (see SwingReaction; docs/performance.md "1 kHz tracking").
  SwingReaction swing_reaction = SwingReaction::kFootForce;
  // The swing motion predicted for stage k is the planned one at t_k - this delay instead
  // of t_k (control/mpc_stance.cc). 0: as planned. A diagnostic of the yaw-rate gap at high
  // MPC rates (docs/performance.md "fourth pass"): not a tuned default.
  double swing_prediction_delay_s = 0.0;
  // Charge the forces' weight alpha on their deviation from the stance forces that cancel
  // the predicted swing wrench (mpc/srb_model.h SwingCancellingForces) rather than on the
  // forces themselves, so the MPC undoes the swing instead of trading it against force
  // (issue 17; docs/performance.md "fifth pass"). false: D (4.57)'s alpha |f|^2. Off by
  // default: it triples the constrained QPs of the recorded trot and leaves an unexplained
  // 6 % weight deficit standing before a gait (the same section).
  bool swing_force_reference = false;
  // Point mass (kg) carried by a swing foot when no joint-space prediction is given (the
  // fallback of srb_model.h): tibia with the wings plus half the femur (MakeMpcConfig).
  double swing_point_mass_kg = 0.0;

  // Single rigid body: the robot's mass and inertia (MakeMpcConfig; 0 until set, which
  // Validate rejects).
  double mass_kg = 0.0;
  Vec3 inertia_kgm2 = Vec3::Zero();   // body-frame principal moments
  // D 4.3.5: the yaw inertia of the whole robot overstates what a pure yaw moves when the
  // feet are down (only the body turns). With this on, I_zz is replaced by
  // (inertia_kgm2.z + body_yaw_inertia_kgm2) / 2. D Table 4.1's I_zz is already reduced from
  // D (4.63)'s, so leave it off with the Table's numbers, on with D (4.63)'s (MakeMpcConfig).
  bool reduce_yaw_inertia = false;
  double body_yaw_inertia_kgm2 = 0.0;
  double gravity_mps2 = kGravity;

  // Contact (D 4.3.4): friction pyramid D (4.36) and normal force bounds for stance feet.
  double mu = 0.4;
  double f_min_n = 10.0;    // keeps stance feet loaded (contact switches trigger at ~10 N)
  double f_max_n = 200.0;

  MpcWeights weights;   // the robot's (MakeMpcConfig); all zero until set
  // D (4.64): yaw-rate blending factor beta in [0, 1); larger is gentler.
  double yaw_blend_beta = 0.7;

  // Failure handling (issue 3 item 7).
  // A formulate + solve longer than this (us) is treated as a failure: a late answer is
  // not used. 4000 us is one 250 Hz period.
  double deadline_us = 4000.0;
  // Consecutive failures after which SafetyState::kSafeStand is raised (and latched).
  int max_consecutive_failures = 5;

  // Yaw inertia that enters the model (see reduce_yaw_inertia).
  double EffectiveYawInertia() const {
    return reduce_yaw_inertia ? 0.5 * (inertia_kgm2.z() + body_yaw_inertia_kgm2)
                              : inertia_kgm2.z();
  }
};

// The defaults above with the robot's own mass, D (4.63) nominal inertia with the reduced
// yaw inertia of D 4.3.5, its MPC weights (D Table 4.1 for ALPHRED-2) and the swing point
// mass from its link masses.
MpcConfig MakeMpcConfig(const RobotModel& params);

// Throws ConfigError(file "mpc", key) naming the offending key and value; the horizon, which
// the scenario reader range-checks with its file's name, only by ALPHRED_CHECK (InvariantError).
void Validate(const MpcConfig& config);

}  // namespace alphred::mpc
