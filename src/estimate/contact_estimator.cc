#include "estimate/contact_estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace alphred {
namespace {

// Standard normal CDF; Phi(+inf) = 1.
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double Logit(double p) { return std::log(p / (1.0 - p)); }

void Require(bool ok, const char* field, const std::string& problem) {
  if (!ok) throw std::invalid_argument(std::string("ContactEstimatorConfig.") + field + ": " + problem);
}

}  // namespace

ContactEstimator::ContactEstimator(const RobotModel& params, const ContactEstimatorConfig& config)
    : config_(config), dynamics_(params), foot_radius_m_(params.foot_radius_m) {
  const ContactEstimatorConfig& c = config_;
  Require(c.phase_sigma_s > 0, "phase_sigma_s", "must be positive");
  Require(c.persistence_tau_s > 0, "persistence_tau_s", "must be positive");
  Require(c.evidence_tau_s > 0, "evidence_tau_s", "must be positive");
  Require(c.height_sigma_m > 0, "height_sigma_m", "must be positive");
  Require(c.force_sigma_n > 0, "force_sigma_n", "must be positive");
  Require(c.model_floor > 0 && c.model_floor < 0.5, "model_floor", "must be in (0, 0.5)");
  Require(c.switch_closed_p > 0 && c.switch_closed_p < 1, "switch_closed_p", "must be in (0, 1)");
  Require(c.switch_open_p > 0 && c.switch_open_p < 1, "switch_open_p", "must be in (0, 1)");
  Require(c.open_threshold > 0 && c.open_threshold <= c.close_threshold && c.close_threshold < 1,
          "close_threshold", "need 0 < open_threshold <= close_threshold < 1");
  Require(c.accel_filter_tau_s >= 0, "accel_filter_tau_s", "must not be negative");
  Reset({true, true, true, true});
}

void ContactEstimator::Reset(const std::array<bool, kNumLimbs>& contact) {
  for (int i = 0; i < kNumLimbs; ++i) {
    est_[i] = FootContactEstimate{};
    est_[i].contact = contact[i];
    est_[i].probability = contact[i] ? 1.0 - config_.model_floor : config_.model_floor;
    qd_prev_[i].setZero();
    qdd_[i].setZero();
  }
  has_prev_ = false;
}

double ContactEstimator::Clip(double p) const {
  return std::clamp(p, config_.model_floor, 1.0 - config_.model_floor);
}

double ContactEstimator::ScheduleProbability(bool scheduled_stance, double elapsed_s, double remaining_s) const {
  const double s = config_.phase_sigma_s;
  // Phi(e/s) is the probability that the phase's starting transition has happened by now,
  // Phi(r/s) that its ending one has not (Bledt 2018's Gaussian phase model).
  const double a = Phi(std::max(elapsed_s, 0.0) / s), b = Phi(std::max(remaining_s, 0.0) / s);
  const double p = scheduled_stance ? a + b - 1.0 : 2.0 - a - b;
  return Clip(p);
}

double ContactEstimator::HeightProbability(double height_m) const {
  return Clip(1.0 - Phi((height_m - config_.height_mu_m) / config_.height_sigma_m));
}

double ContactEstimator::ForceProbability(double force_n) const {
  return Clip(Phi((force_n - config_.force_mu_n) / config_.force_sigma_n));
}

bool ContactEstimator::GroundForce(int limb, const FootContactInput& foot, const Vec3& qdd, const Vec3& g_B,
                                   Vec3* f_B) const {
  const Mat3 J = dynamics_.kinematics().Jacobian(limb, foot.q_rad);
  if (std::abs(J.determinant()) < LegDynamics::kMinJacobianDet) return false;
  const LegDynamicsTerms t = dynamics_.Terms(limb, foot.q_rad, foot.qd_radps, g_B, foot.wing_rad);
  const Vec3 residual = t.H * qdd + t.Cqd + t.G - foot.tau_nm;
  *f_B = J.transpose().inverse() * residual;
  return true;
}

const ContactEstimates& ContactEstimator::Update(const ContactEstimatorInput& in) {
  const double dt = has_prev_ ? std::max(0.0, in.t_s - t_prev_s_) : 0.0;
  const double lambda = 1.0 - std::exp(-dt / config_.persistence_tau_s);
  const double alpha = dt > 0 ? dt / (config_.accel_filter_tau_s + dt) : 0.0;
  const double kappa = std::min(1.0, dt / config_.evidence_tau_s);
  const Vec3 g_B = GravityInBody(in.R_WB);
  const LegKinematics& kin = dynamics_.kinematics();
  for (int i = 0; i < kNumLimbs; ++i) {
    const FootContactInput& f = in.feet[i];
    FootContactEstimate& e = est_[i];
    // qdd from differentiated qd, low-passed (first order, time constant accel_filter_tau_s).
    if (dt > 0) qdd_[i] += alpha * ((f.qd_radps - qd_prev_[i]) / dt - qdd_[i]);
    qd_prev_[i] = f.qd_radps;

    e.p_schedule = ScheduleProbability(f.scheduled_stance, f.elapsed_s, f.remaining_s);
    const Vec3 p_WF = in.p_WB_m + in.R_WB * kin.FootPosition(i, f.q_rad);
    e.height_m = p_WF.z() - foot_radius_m_ - f.ground_z_W_m;
    e.p_height = HeightProbability(e.height_m);
    Vec3 f_B;
    if (GroundForce(i, f, qdd_[i], g_B, &f_B)) {
      e.force_n = (in.R_WB * f_B).z();
      e.p_force = ForceProbability(e.force_n);
    } else {
      e.force_n = 0.0;
      e.p_force = 0.5;   // abstains
    }
    e.p_switch = f.switch_closed ? config_.switch_closed_p : config_.switch_open_p;

    // Forward filter: predict by persistence and the schedule's prior, then add the
    // models' log-likelihood ratios (see the header).
    const double prior = Clip((1.0 - lambda) * e.probability + lambda * e.p_schedule);
    const double evidence = Logit(e.p_height) + Logit(e.p_force) + Logit(e.p_switch);
    const double log_odds = Logit(prior) + kappa * evidence;
    e.probability = 1.0 / (1.0 + std::exp(-log_odds));
    if (e.contact && e.probability < config_.open_threshold) e.contact = false;
    if (!e.contact && e.probability > config_.close_threshold) e.contact = true;
  }
  t_prev_s_ = in.t_s;
  has_prev_ = true;
  return est_;
}

}  // namespace alphred
