// The MPC's input and its transcription into the stagewise QP of qp/stagewise_qp.h
// (direct form, D (4.56)-(4.62)); the indirect form D (4.47)-(4.55) condenses that QP.
//
// Stage k (0 <= k < N) is the interval [t_k, t_k + dt): forces u_k of the feet in stance
// at stage k, held over it, take x_k to x_{k+1}:
//   x_{k+1} = A_d x_k + B_d,k u_k + b_k                                         (D (4.34))
// with A_d the exact discretization of A_c(psi_bar) (psi_bar = mean planned yaw over
// x_ref[1..N], D 4.3.3), B_d,k from the footholds at stage k relative to the planned CoM
// (the estimate at k = 0, x_ref[k] after: D 4.3.3), and b_k the swing-leg affine term
// (D (4.28); zero with swing_dynamics off).
//
// Cost (derived here; D (4.52), (4.55) print R where Q belongs). D (4.57) with L, P = alpha I:
//   J = sum_{k=0}^{N-1} (x_{k+1} - r_{k+1})' L (x_{k+1} - r_{k+1}) + alpha |u_k|^2.
// x_0 is fixed, so its term is a constant and dropped; the last stage's u has no state to
// act on, so it is not a variable either (D's z includes u_N, which then only pays alpha).
// Halving J (the minimizer is unchanged) gives the QP's 1/2-form per stage:
//   Q_{k+1} = L,  q_{k+1} = -L r_{k+1},  R_k = alpha I,  r_k = 0.
// Condensed (D (4.47)-(4.55)): X = A_qp x0 + B_qp z + c_aff, so
//   H = B_qp' Q B_qp + R,   g = B_qp' Q (A_qp x0 + c_aff - X_ref)              (D (4.54)-(4.55))
// with Q = blockdiag(L) (D writes R in (4.55)); qp::Condense forms exactly this.
//
// Constraints per stance foot i at stage k (world frame, flat ground):
//   f_min <= f_z <= f_max as bounds (lbu/ubu); friction pyramid D (4.36) as 4 rows of D_k:
//    f_x - mu f_z <= 0,  -f_x - mu f_z <= 0,  f_y - mu f_z <= 0,  -f_y - mu f_z <= 0.
#pragma once

#include <array>

#include "core/types.h"
#include "core/velocity_command.h"
#include "mpc/mpc_config.h"
#include "mpc/srb_model.h"
#include "qp/stagewise_qp.h"

namespace alphred::mpc {

inline constexpr int kMaxHorizon = qp::kMaxHorizon;

struct MpcInput {
  StateVec x0 = StateVec::Zero();   // current state estimate, layout of srb_model.h
  // Reference x_ref[k], k = 1..N (x_ref[0] is not used). See BuildReference().
  std::array<StateVec, kMaxHorizon + 1> x_ref{};
  // contact[k][i]: foot i is in stance during stage k.
  std::array<ContactArray, kMaxHorizon> contact{};
  // p_WF[k][i]: foot i's planned position at stage k (the foothold while in stance), m.
  std::array<LimbArray3, kMaxHorizon> p_WF{};
  // swing[k][i]: predicted swing-leg effect (used only where contact[k][i] is false and
  // config.swing_dynamics is on; entries with valid == false add nothing).
  std::array<std::array<SwingLegPrediction, kNumLimbs>, kMaxHorizon> swing{};
  // The rigid body for this request. false (the default): the config's, the robot alone
  // (RobotSrbParams). true: `body`, e.g. the robot with a package on its back (D 5.2.4: the
  // learned mass and inertia "passed to the locomotion controller"), set between solves
  // without rebuilding the MPC; x0 and x_ref then hold that body's CoM (control/mpc_stance.h).
  bool body_from_input = false;
  SrbParams body;
};

// What the reference is built from (D 4.3.5: the reference comes from velocities only): the
// user's velocity and the terrain-following targets.
struct ReferenceCommand {
  VelocityCommand velocity;   // heading frame (the body's yaw only)
  double height_m = 0.4;      // desired CoM height, world z (ground under the body + height)
  // Terrain following: the body's roll and pitch, and the ground's slope (dz/dx, dz/dy,
  // world), along which the reference height rises or falls over the horizon.
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  Vec2 ground_slope_W = Vec2::Zero();
};

// Fills input->x_ref[1..N] from the command, the state x0 and the planar start position
// start_xy_W (the planner's anchor; x0's own x, y for pure velocity tracking):
//   yaw rate  psi'_k = (1 - beta^k) psi'_user + beta^k psi'_actual           (D (4.64))
//   yaw       psi_k  = psi_{k-1} + dt psi'_k,   psi_0 = x0 yaw
//   v_k = Rz(psi_k) (vx, vy, 0),  p_k = p_{k-1} + dt v_k,  p_0 = (start_xy, height)
//   Theta_k = (0, 0, psi_k), w_k = (0, 0, psi'_k), z_k = height, g = gravity.
// Also sets input->x0 = x0. No allocation.
void BuildReference(const MpcConfig& config, const StateVec& x0, const ReferenceCommand& command,
                    const Vec2& start_xy_W, MpcInput* input);

// psi_bar: the mean of x_ref[1..N]'s yaw (D 4.3.3).
double AverageReferenceYaw(const MpcInput& input, int horizon);

// True when every number the MPC reads for `horizon` stages is finite (and, with
// body_from_input, the body has a positive mass and diagonal moments).
bool IsFinite(const MpcInput& input, int horizon);

// The robot alone as the MPC models it: config.mass_kg, diag(Ixx, Iyy, EffectiveYawInertia()).
SrbParams RobotSrbParams(const MpcConfig& config);
// The body a request is formulated with: input.body when input.body_from_input, else the
// robot's (RobotSrbParams).
SrbParams RequestSrbParams(const MpcConfig& config, const MpcInput& input);

// The direct-form QP D (4.56)-(4.62) as described above, into `qp` (sizes, every stage).
// No allocation. `input` must be finite (IsFinite).
void FormulateDirect(const MpcConfig& config, const MpcInput& input, qp::StagewiseQp* qp);

}  // namespace alphred::mpc
