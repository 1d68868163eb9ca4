#include "mpc/mpc_config.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/check.h"
#include "core/config_error.h"

namespace alphred::mpc {

std::string_view ToString(MpcForm form) {
  switch (form) {
    case MpcForm::kDirect: return "direct";
    case MpcForm::kIndirect: return "indirect";
  }
  return "unknown";
}

MpcForm ParseMpcForm(std::string_view text) {
  for (MpcForm f : {MpcForm::kDirect, MpcForm::kIndirect}) {
    if (text == ToString(f)) return f;
  }
  throw ConfigError("mpc", "form", "unknown form '" + std::string(text) + "' (direct | indirect)");
}

std::string_view ToString(SwingReaction reaction) {
  switch (reaction) {
    case SwingReaction::kFootForce: return "foot_force";
    case SwingReaction::kHipWrench: return "hip_wrench";
  }
  return "unknown";
}

SwingReaction ParseSwingReaction(std::string_view text) {
  for (SwingReaction r : {SwingReaction::kFootForce, SwingReaction::kHipWrench}) {
    if (text == ToString(r)) return r;
  }
  throw ConfigError("mpc", "swing_reaction",
                    "unknown swing reaction '" + std::string(text) + "' (foot_force | hip_wrench)");
}

MpcConfig MakeMpcConfig(const RobotModel& params) {
  MpcConfig config;
  config.mass_kg = params.total_mass_kg;
  config.inertia_kgm2 = params.nominal_inertia_kgm2;
  config.body_yaw_inertia_kgm2 = params.body_yaw_inertia_kgm2;
  config.reduce_yaw_inertia = true;
  // What a swing foot drags along: the tibia (foot included) and its wings fully, the femur
  // about half (it pivots at the hip). One figure for all feet: the wings' mass is averaged
  // over the limbs (only the biped stance pair carries wings).
  double swing_mass_kg = params.tibia.mass_kg;
  if (const Wings* w = params.wings())
    for (int i = 0; i < kNumLimbs; ++i)
      if (w->On(i)) swing_mass_kg += 2.0 * w->link.mass_kg / kNumLimbs;
  config.swing_point_mass_kg = swing_mass_kg + 0.5 * params.femur.mass_kg;
  config.weights = params.mpc_weights;
  return config;
}

namespace {

[[noreturn]] void Reject(const std::string& key, double value, const std::string& rule) {
  std::ostringstream os;
  os << "value " << value << " " << rule;
  throw ConfigError("mpc", key, os.str());
}

void RequireNonNegative(const std::string& key, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) Reject(key, value, "must be finite and >= 0");
}

void RequirePositive(const std::string& key, double value) {
  if (!(std::isfinite(value) && value > 0.0)) Reject(key, value, "must be finite and > 0");
}

}  // namespace

void Validate(const MpcConfig& c) {
  // The horizon is the reader's to check, with the file's name (runtime/scenario_loader.cc
  // ReadMpc); one out of range here is a programming error.
  ALPHRED_CHECK(c.horizon >= 1 && c.horizon <= qp::kMaxHorizon, "MPC horizon outside [1, qp::kMaxHorizon]");
  RequirePositive("dt_s", c.dt_s);
  RequirePositive("mass_kg", c.mass_kg);
  for (int i = 0; i < 3; ++i) RequirePositive("inertia_kgm2", c.inertia_kgm2[i]);
  RequirePositive("body_yaw_inertia_kgm2", c.body_yaw_inertia_kgm2);
  RequirePositive("gravity_mps2", c.gravity_mps2);
  RequireNonNegative("swing_point_mass_kg", c.swing_point_mass_kg);
  RequireNonNegative("swing_prediction_delay_s", c.swing_prediction_delay_s);
  RequirePositive("mu", c.mu);
  RequireNonNegative("f_min_n", c.f_min_n);
  RequirePositive("f_max_n", c.f_max_n);
  if (c.f_min_n > c.f_max_n) Reject("f_min_n", c.f_min_n, "must not exceed f_max_n");
  for (int i = 0; i < 3; ++i) {
    RequireNonNegative("weights.theta", c.weights.theta[i]);
    RequireNonNegative("weights.position", c.weights.position[i]);
    RequireNonNegative("weights.omega", c.weights.omega[i]);
    RequireNonNegative("weights.velocity", c.weights.velocity[i]);
  }
  // The QP's input Hessian is alpha I: it must be positive definite.
  RequirePositive("weights.force", c.weights.force);
  if (!(c.yaw_blend_beta >= 0.0 && c.yaw_blend_beta < 1.0)) {
    Reject("yaw_blend_beta", c.yaw_blend_beta, "must be in [0, 1)");
  }
  RequirePositive("deadline_us", c.deadline_us);
  if (c.max_consecutive_failures < 1) {
    Reject("max_consecutive_failures", c.max_consecutive_failures, "must be >= 1");
  }
  if (c.solver.max_iterations < 1) {
    Reject("solver.max_iterations", c.solver.max_iterations, "must be >= 1");
  }
  RequirePositive("solver.tolerance", c.solver.tolerance);
}

}  // namespace alphred::mpc
