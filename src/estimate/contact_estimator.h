// ContactEstimator: the probability that each foot is on the ground, fusing four sources in
// the spirit of Bledt et al. 2018, "Contact model fusion for event-based locomotion in
// unstructured terrains" (ICRA; D 6.1 names it as future work, reference [13]):
//   (a) the foot switch s (D 4.3.5: ~10 N, late, fires falsely in fast swings),
//   (b) the gait schedule: scheduled contact and the time since / until its transitions,
//   (c) the foot height h above the expected ground, from leg kinematics and the body state,
//   (d) the normal force f_n the leg exerts, from the measured joint torques.
//
// Each source gives a probability P_m(c | z_m) (Bledt's "probabilistic contact models"):
//   schedule  stance: pi = Phi(e / s_t) + Phi(r / s_t) - 1,   swing: pi = 2 - Phi(e / s_t) - Phi(r / s_t)
//             e, r the time elapsed in / remaining of the scheduled stance or swing (s); the
//             scheduled transition times are Gaussian with std s_t, so contact is 1/2 at
//             each scheduled touchdown and liftoff and certain (or excluded) in between.
//   height    P_h = 1 - Phi((h - mu_h) / s_h)        (h of the foot sphere's bottom, m)
//   force     P_f = Phi((f_n - mu_f) / s_f)          (f_n = e_z . R_WB f_B, N)
//   switch    P_s = switch_closed_p if closed, switch_open_p if open
// Fusion. Where Bledt fuses them in a linear Kalman filter on the probability, we use the
// exact two-state version of the same idea, a forward (HMM) filter on c in {0, 1}:
//   predict   p^- = (1 - lambda) p_{k-1} + lambda pi_k,   lambda = 1 - exp(-dt / tau)
//             (each dt the contact state persists, or with probability lambda is redrawn
//              from the schedule's prior: the schedule drives, the evidence holds),
//   update    logit p_k = logit p^- + kappa sum_m logit P_m,   kappa = min(1, dt / tau_e)
//             (h, f, s independent given c; each P_m is the posterior of its model under an
//             even prior, so logit P_m is its log-likelihood ratio). Samples at 1 kHz are
//             not independent (a 20 ms false pulse is one event, not twenty), so evidence
//             counts at a rate of one independent look per tau_e: the filter then behaves
//             (nearly) the same at every control rate, and a contact flips only after a
//             few milliseconds of agreeing evidence (a 4 ms skip of a sliding foot is not
//             a liftoff; the switch gets the same grace from its own delay).
//             p^- is clipped to [model_floor, 1 - model_floor], so sustained contrary
//             evidence always wins within a bounded time.
// Each model's P_m is clipped to [model_floor, 1 - model_floor]: no single source, however
// sure, outvotes the other two (a 20 ms false pulse reads "closed" as sure as a real
// touchdown does). The decision has hysteresis: contact closes above close_threshold and
// opens below open_threshold.
// Force. With the hip fixed in the body (the swing-leg model of D 4.1.2, leg_dynamics.h),
//   tau = H(q) qdd + C(q, qd) qd + G(q) - J^T f_B,   so   f_B = J^{-T} (H qdd + C qd + G - tau),
// f_B the ground's force on the foot in B. qdd is a low-passed finite difference of qd:
// without H qdd a fast swing's own inertia reads as tens of newtons (the very effect that
// closes D's switch). Near a singular J (|det J| < LegDynamics::kMinJacobianDet) the force
// model abstains (P_f = 1/2).
//
// Update() allocates nothing and throws nothing.
#pragma once

#include <array>

#include "core/types.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"

namespace alphred {

struct ContactEstimatorConfig {
  // Schedule: std of the scheduled transition times. About the switch delay plus the
  // touchdown timing error of a swing (10-30 ms in trots).
  double phase_sigma_s = 0.025;
  // Persistence: how fast the filter forgets towards the schedule's prior without evidence.
  // Shorter follows the schedule more; longer trusts the last decision more.
  double persistence_tau_s = 0.01;
  // Evidence rate: one independent look at the measurements per evidence_tau_s (see above).
  // Longer is steadier and slower to flip.
  double evidence_tau_s = 0.003;
  // Height of the foot sphere's bottom above the expected ground at which contact is even
  // odds, and its spread (estimation error, foot compression, the 1.5 cm hold depth).
  double height_mu_m = 0.02;
  double height_sigma_m = 0.01;
  // Normal force at even odds and its spread. Above the switch's 10 N: a loaded stance foot
  // carries m g / 2 ~ 85 N in a trot, a swing foot's estimate stays within ~10 N of zero.
  double force_mu_n = 20.0;
  double force_sigma_n = 8.0;
  // Switch: P(c | closed) and P(c | open). 0.9 / 0.1: it is right nine times out of ten.
  double switch_closed_p = 0.9;
  double switch_open_p = 0.1;
  // Clip on each model's probability (bounds its log-likelihood ratio to +-3.9).
  double model_floor = 0.02;
  // Decision hysteresis on the fused probability.
  double close_threshold = 0.6;
  double open_threshold = 0.4;
  // Low-pass time constant of the joint accelerations from differentiated qd, s. Short: a
  // foot that bounces off under a stance torque accelerates within milliseconds, and a
  // lagging qdd reads as a ground force that is no longer there. Raise it for noisy qd.
  double accel_filter_tau_s = 0.001;
};

// One foot's inputs in one cycle. Frames per docs/notation.md.
struct FootContactInput {
  bool switch_closed = false;
  bool scheduled_stance = true;          // C_i(t) of the gait schedule, D (3.2)
  double elapsed_s = 0.0;                // since the scheduled stance / swing began (may be +inf)
  double remaining_s = 0.0;              // until it ends (may be +inf: standing)
  Vec3 q_rad = Vec3::Zero();             // joints (hip yaw, hip pitch, knee)
  Vec3 qd_radps = Vec3::Zero();
  Vec3 tau_nm = Vec3::Zero();            // measured joint torques, joint side
  double wing_rad = 0.0;
  double ground_z_W_m = 0.0;             // expected ground under this foot, world z
};

struct ContactEstimatorInput {
  double t_s = 0.0;
  Vec3 p_WB_m = Vec3::Zero();
  Mat3 R_WB = Mat3::Identity();
  std::array<FootContactInput, kNumLimbs> feet{};
};

struct FootContactEstimate {
  double probability = 1.0;   // fused P(contact), [0, 1]
  bool contact = true;        // decision with hysteresis
  // The models' own probabilities and what they measured, for logs and tests.
  double p_schedule = 1.0, p_height = 0.5, p_force = 0.5, p_switch = 0.5;
  double height_m = 0.0;      // foot sphere's bottom above the expected ground
  double force_n = 0.0;       // f_n, the ground's normal force on the foot (world z)
};

using ContactEstimates = std::array<FootContactEstimate, kNumLimbs>;

class ContactEstimator {
 public:
  // Throws std::invalid_argument naming the field for an inconsistent config.
  explicit ContactEstimator(const RobotModel& params, const ContactEstimatorConfig& config = {});
  ContactEstimator(RobotModel&&, const ContactEstimatorConfig& = {}) = delete;   // keeps a reference to the model

  // Starts every foot at certainty in `contact` (probability 1 - model_floor or model_floor).
  void Reset(const std::array<bool, kNumLimbs>& contact);
  const ContactEstimates& Update(const ContactEstimatorInput& in);

  const ContactEstimates& estimates() const { return est_; }
  const ContactEstimatorConfig& config() const { return config_; }

  // The models, exposed for tests (the formulas of the header comment).
  double ScheduleProbability(bool scheduled_stance, double elapsed_s, double remaining_s) const;
  double HeightProbability(double height_m) const;
  double ForceProbability(double force_n) const;
  // f_B = J^{-T} (H qdd + C qd + G - tau); false when J is singular.
  bool GroundForce(int limb, const FootContactInput& foot, const Vec3& qdd, const Vec3& g_B, Vec3* f_B) const;

 private:
  double Clip(double p) const;

  ContactEstimatorConfig config_;
  LegDynamics dynamics_;
  double foot_radius_m_ = 0.0;
  ContactEstimates est_{};
  std::array<Vec3, kNumLimbs> qd_prev_{}, qdd_{};
  double t_prev_s_ = 0.0;
  bool has_prev_ = false;
};

}  // namespace alphred
