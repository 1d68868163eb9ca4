// PdStance: the position PD stance control of D 4.2, D (4.11), in torque mode, for the
// stance-owned legs (ST, ETD) of LocomotionController.
//
// Per stance-owned leg i, in the body frame B (foot-sphere centre p = p_BF(q), pd = J qd):
//  x-y  the foot follows the inverse of the desired body motion (D 4.2): a target x_ref,
//       latched at the foot when the leg becomes stance-owned, moves at
//         v_ref = -(v_d + w_d x x_ref),  v_d = (vx, vy, 0) commanded, w_d = (0, 0, yaw_rate),
//       i.e. it translates at -v_d and rotates at -yaw_rate about the body origin; it is
//       tracked with the D (4.5) stiffness, f_xy = K_p M (x_ref - p) + K_d (v_ref - pd) on x
//       and y, M = diag(H(q)) (LegDynamics::SwingScaling).
//  z    D (4.11), the change of limb length, here a force along z_B (N):
//         dz_i = k_ph (p0z_i - p_z) - k_dh pd_z + sigma_i . (K_pr psi_e + K_dr w_B)_{x,y}
//       p0z_i the nominal foot z of the mode pose, shifted by the commanded height;
//       psi_e = AttitudeError(R_WD, R_WB) (so3.h) with R_WD = Rz(yaw of R_WB): desired roll
//       and pitch zero, no yaw correction (D's s = diag(1, 1, 0)); w_B the body rate.
//  feed-forward  the weight share f_ff = m_total g_B / n_stance (g_B = GravityInBody(R_WB),
//       n_stance the number of stance-owned legs): the force the leg applies to the foot to
//       carry its share of the robot.
//  torque  tau_i = J^T (f_xy, dz_i) + J^T f_ff    (the J^T f of D (4.5); tau = J^T f means f
//       is the force the leg exerts on its foot, so -f acts on the body at the hip).
//
// Signs (dz > 0 pulls the foot up towards the body, i.e. shortens the limb; dz < 0 pushes it
// down, lengthening the limb and raising the body at that corner):
//  height  body too low: the foot sits higher in B than nominal (p_z > p0z), dz < 0 pushes
//          down. Body falling: the planted foot rises in B (pd_z > 0), so the damping term is
//          -k_dh pd_z. D writes +k_dh pd_z; with positive gains that is the unstable sign
//          unless pd_z is read as the rate of limb lengthening, so here k_dh > 0 damps.
//  roll    R_WB = Rx(phi), phi > 0 lifts the body's +y side (Rx maps +y to (0, cos, sin)), and
//          psi_e = (phi, 0, 0). To level it the +y limbs shorten (dz > 0) and the -y limbs
//          lengthen (dz < 0): sigma_i,x = sign(y of hip i). The body then feels -dz at the hip,
//          a torque y (-dz) < 0 about x: restoring.
//  pitch   R_WB = Ry(theta), theta > 0 lowers the body's +x side (Ry maps +x to (cos, 0, -sin)),
//          psi_e = (0, theta, 0). The +x limbs lengthen (push down, dz < 0), the -x limbs
//          shorten: sigma_i,y = -sign(x of hip i). Torque on the body about y: -x (-dz) < 0.
//  In general a small body rotation psi lifts the body point r by (psi x r)_z =
//  psi_x r_y - psi_y r_x; sigma_i = (sign r_y, -sign r_x) undoes it with equal gain
//  magnitudes on all limbs (D 4.2: "the same magnitude, differing in sign").
//  Rates enter like the errors (a body rolling at w_x > 0 is treated like phi > 0).
//  D (4.11) writes s (K_pr log(R_d R^T) - K_dr w): log(R_d R^T) = -R_d psi_e, so D's form is
//  -(K_pr psi_e + K_dr w) to first order, and D's per-limb sign matrices are -sigma_i.
//  For ALPHRED-2 (limb1 +x+y, limb2 -x+y, limb3 -x-y, limb4 +x-y):
//    sigma = (+1,-1), (+1,+1), (-1,+1), (-1,-1).
//
//  yaw rate (beyond D)  M_z = k_yaw (w_d - w_B_z) is applied by the stance feet: the foot at
//       p (body frame, from the body origin) adds f = -M_z (e_z x p)_xy / sum_j |p_j,xy|^2, so that
//       the body receives sum_i p_i x (-f_i) = M_z e_z. Each foot's share is cut to
//       yaw_friction_use times its push -f_z so that a touchdown's yaw jolt cannot slide the
//       feet (pd_trot_turn: yaw-rate RMSE 0.44 rad/s without this term, 0.08 with it).
//
// Position mode (D 4.2: ALPHRED-2's BEAR modules run the PD): the same law with velocity
// gains gives the foot's z velocity, dz_i (m/s), integrated into a z target; x-y keep their
// inverse-velocity target. The foot target is turned into joint targets by inverse
// kinematics, q_d = IK(x_ref), qd_d = J^-1 (v_ref_x, v_ref_y, dz_i), held by the HAL's motor
// PD at the module gains; the weight share J^T f_ff is the feed-forward torque. The z target
// is kept within max_z_lead_m of the foot, so a blocked leg does not wind up.
// Compute() allocates nothing and throws nothing.
#pragma once

#include <array>
#include <string>

#include "control/locomotion_controller.h"
#include "core/yaml_reader.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"

namespace alphred {

struct PdStanceConfig {
  ModePoseId pose = ModePoseId::kDynamic;   // nominal stance giving p0z
  bool position_output = false;          // D 4.2 position mode (else torque, through D (4.5))
  double kp_height_npm = 1500.0;         // k_ph, N/m
  double kd_height_nspm = 100.0;         // k_dh, N s/m
  Vec2 kp_attitude_nprad = Vec2(300.0, 300.0);   // diag K_pr (roll, pitch), N/rad
  Vec2 kd_attitude_nsprad = Vec2(30.0, 30.0);    // diag K_dr (roll, pitch), N s/rad
  // x-y tracking of the inverse-velocity target with D (4.5): K_p (scaled by diag H), K_d.
  Vec2 kp_xy = Vec2(20000.0, 20000.0);   // N/(m kg m^2)
  Vec2 kd_xy_nspm = Vec2(60.0, 60.0);    // N s/m
  // Beyond D: yaw-rate feedback, a moment M_z = k_yaw (w_d - w_z) shared by the stance feet
  // as tangential forces (see the header comment). D turns only through the footholds'
  // rotation term; at 1 m/s the swinging legs' reaction then rocks the body's yaw.
  double kd_yaw_rate_nmsprad = 250.0;    // N m s/rad
  // ... limited so that the tangential forces stay well inside the friction cone (a touchdown
  // jolts the yaw rate; an unlimited moment would then slide the feet).
  double max_yaw_moment_nm = 40.0;
  // Position mode: D (4.11) as a z velocity (m/s) and the module PD gains.
  double kp_height_position_ps = 8.0;             // 1/s
  double kd_height_position = 0.0;                // (m/s)/(m/s)
  Vec2 kp_attitude_position_mpsprad = Vec2(0.5, 0.5);   // (m/s)/rad
  Vec2 kd_attitude_position_mprad = Vec2(0.05, 0.05);    // (m/s)/(rad/s)
  double max_z_lead_m = 0.03;
  Vec3 joint_kp_nm_per_rad = Vec3(600.0, 600.0, 600.0);   // per module: hip yaw, hip pitch, knee
  Vec3 joint_kd_nms_per_rad = Vec3(5.0, 5.0, 5.0);
  double yaw_friction_use = 0.6;         // of mu = 1 ... per foot, against its own push f_z
};

// The gains above from the scenario's `pd:` block, each non-negative and at most
// yaml::kMaxWeight (mode and position_output come from elsewhere). Reads only its own keys:
// the caller Finish()es the block it shares with them.
void ReadPdStanceGains(const YamlMap& m, PdStanceConfig* gains);

// What the last Compute() did for one leg (diagnostics and tests).
struct PdLegOutput {
  bool active = false;                 // stance-owned in the last Compute()
  Vec3 x_ref_B_m = Vec3::Zero();       // foot target (x, y tracked; z = measured)
  Vec3 v_ref_B_mps = Vec3::Zero();
  double dz_height_n = 0.0;            // k_ph (p0z - p_z) - k_dh pd_z
  double dz_attitude_n = 0.0;          // sigma_i . (K_pr psi_e + K_dr w_B)
  Vec3 f_ff_B_n = Vec3::Zero();        // weight share
  Vec3 f_B_n = Vec3::Zero();           // total force: (f_xy, dz) + f_ff
  Vec3 tau_nm = Vec3::Zero();          // J^T f_B (position mode: J^T f_ff)
  StanceJointTarget joints;            // position mode: what the module PD holds
  double z_ref_B_m = 0.0;              // position mode: integrated z target
};

class PdStance final : public StanceStrategy {
 public:
  // Copies the kinematics, dynamics and mode pose (may allocate; throws ConfigError on an
  // unknown mode).
  PdStance(const RobotModel& params, const PdStanceConfig& config);
  PdStance(RobotModel&&, const PdStanceConfig&) = delete;   // keeps a reference to the model

  const char* name() const override { return "pd"; }
  void Compute(const LocomotionState& s, std::array<Vec3, kNumLimbs>* tau_nm) override;
  bool JointTargets(int limb, StanceJointTarget* target) const override;

  // The per-limb sign pattern sigma_i (roll, pitch) documented above.
  const Vec2& attitude_signs(int limb) const { return sigma_[limb]; }
  const PdLegOutput& leg(int limb) const { return legs_[limb]; }
  const PdStanceConfig& config() const { return config_; }

 private:
  void PositionTargets(int i, const Vec3& q, const Vec3& p, const Vec3& pd, const Mat3& J,
                       const Vec2& att_velocity, double height_shift_m, double dt, PdLegOutput* leg) const;

  PdStanceConfig config_;
  LegDynamics dynamics_;
  double total_mass_kg_;
  double pose_height_m_;
  std::array<double, kNumLimbs> p0z_nominal_m_{};
  std::array<Vec2, kNumLimbs> sigma_{};
  std::array<PdLegOutput, kNumLimbs> legs_{};
  double last_t_s_ = 0.0;
  bool started_ = false;
};

}  // namespace alphred
