#include "mpc/mpc_problem.h"

#include <cmath>

#include "mpc/discretization.h"

namespace alphred::mpc {

void BuildReference(const MpcConfig& config, const StateVec& x0, const ReferenceCommand& command,
                    const Vec2& start_xy_W, MpcInput* input) {
  input->x0 = x0;
  const double dt = config.dt_s;
  const double beta = config.yaw_blend_beta;
  const double yaw_rate_actual = x0[kOmega + 2];
  double yaw = x0[kTheta + 2];
  Vec3 p(start_xy_W.x(), start_xy_W.y(), command.height_m);
  double beta_k = 1.0;
  for (int k = 1; k <= config.horizon; ++k) {
    beta_k *= beta;
    // D (4.64): the reference yaw rate moves from the measured one to the user's over a few
    // steps, the damping the yaw axis lacks (D 4.3.5).
    const double yaw_rate = (1.0 - beta_k) * command.velocity.yaw_rate_radps + beta_k * yaw_rate_actual;
    yaw += dt * yaw_rate;
    const Vec3 v = RotZ(yaw) * Vec3(command.velocity.vx_mps, command.velocity.vy_mps, 0.0);
    p += dt * v;
    p.z() = command.height_m + command.ground_slope_W.dot(p.head<2>() - start_xy_W);
    StateVec& r = input->x_ref[k];
    r.setZero();
    r[kTheta + 0] = command.roll_rad;
    r[kTheta + 1] = command.pitch_rad;
    r[kTheta + 2] = yaw;
    r.segment<3>(kPos) = p;
    r[kOmega + 2] = yaw_rate;
    r.segment<3>(kVel) = v;
    r[kGrav] = config.gravity_mps2;
  }
}

double AverageReferenceYaw(const MpcInput& input, int horizon) {
  double sum = 0.0;
  for (int k = 1; k <= horizon; ++k) sum += input.x_ref[k][kTheta + 2];
  return sum / horizon;
}

bool IsFinite(const MpcInput& input, int horizon) {
  if (!input.x0.allFinite()) return false;
  if (input.body_from_input) {
    const SrbParams& b = input.body;
    // Not a full positive-definiteness check (that is the setter's, SetBody), but what keeps
    // the formulation finite: 1/m and the diagonal of I_B.
    if (!(std::isfinite(b.mass_kg) && b.mass_kg > 0.0 && b.inertia_kgm2.allFinite() &&
          (b.inertia_kgm2.array() > 0.0).all() && b.inertia_products_kgm2.allFinite()))
      return false;
  }
  for (int k = 1; k <= horizon; ++k) {
    if (!input.x_ref[k].allFinite()) return false;
  }
  for (int k = 0; k < horizon; ++k) {
    for (int i = 0; i < kNumLimbs; ++i) {
      if (!input.p_WF[k][i].allFinite()) return false;
      const SwingLegPrediction& s = input.swing[k][i];
      if (s.valid && !(s.p_WF.allFinite() && s.f_W.allFinite() && s.m_W.allFinite())) return false;
    }
  }
  return true;
}

SrbParams RobotSrbParams(const MpcConfig& config) {
  SrbParams srb;
  srb.mass_kg = config.mass_kg;
  srb.inertia_kgm2 = Vec3(config.inertia_kgm2.x(), config.inertia_kgm2.y(),
                          config.EffectiveYawInertia());
  srb.gravity_mps2 = config.gravity_mps2;
  return srb;
}

SrbParams RequestSrbParams(const MpcConfig& config, const MpcInput& input) {
  if (!input.body_from_input) return RobotSrbParams(config);
  SrbParams srb = input.body;
  srb.gravity_mps2 = config.gravity_mps2;   // gravity is the world's, not the payload's
  return srb;
}

void FormulateDirect(const MpcConfig& config, const MpcInput& input, qp::StagewiseQp* qp) {
  const int N = config.horizon;
  const double dt = config.dt_s;
  qp->Resize(kNx, N);
  qp->x0 = input.x0;

  const SrbParams srb = RequestSrbParams(config, input);
  const SrbLinearization lin = Linearize(srb, AverageReferenceYaw(input, N));
  const StateMat A_d = DiscreteA(lin, dt);   // D (4.33): the same for every stage

  StateVec L;   // D (4.57)'s L diagonal, Table 4.1
  L << config.weights.theta, config.weights.position, config.weights.omega,
      config.weights.velocity, 0.0;

  InputMat B_c, B_d;
  for (int k = 0; k < N; ++k) {
    const ContactArray& stance = input.contact[k];
    const int n_stance = StanceCount(stance);
    qp->ResizeStage(k, 3 * n_stance, 4 * n_stance);
    qp::QpStage& s = qp->stages[k];
    // D 4.3.3: the first step uses the measured CoM (exact for the step that is applied),
    // later steps the planned one.
    const Vec3 p_WC = k == 0 ? Vec3(input.x0.segment<3>(kPos))
                             : Vec3(input.x_ref[k].segment<3>(kPos));
    s.A = A_d;
    ContinuousB(lin, p_WC, stance, input.p_WF[k], &B_c);
    DiscreteB(lin, B_c, dt, &B_d);
    s.B = B_d;
    if (config.swing_dynamics && n_stance < kNumLimbs) {
      s.b = DiscreteAffine(lin, SwingAffineTerm(lin, p_WC, stance, input.swing[k]), dt);
    }
    s.Q.diagonal() = L;
    s.q = -L.cwiseProduct(input.x_ref[k + 1]);
    s.R.diagonal().setConstant(config.weights.force);
    if (config.swing_dynamics && config.swing_force_reference && n_stance < kNumLimbs) {
      // alpha |f - f_sw|^2 = alpha |f|^2 - 2 alpha f_sw' f + const (srb_model.h).
      s.r = -config.weights.force * SwingCancellingForces(p_WC, stance, input.p_WF[k], input.swing[k]);
    }
    for (int j = 0; j < n_stance; ++j) {
      const int c = 3 * j;
      s.lbu[c + 2] = config.f_min_n;
      s.ubu[c + 2] = config.f_max_n;
      // D (4.36), rows 4j .. 4j+3; d = 0.
      s.D(4 * j + 0, c + 0) = 1.0;
      s.D(4 * j + 1, c + 0) = -1.0;
      s.D(4 * j + 2, c + 1) = 1.0;
      s.D(4 * j + 3, c + 1) = -1.0;
      for (int r = 0; r < 4; ++r) s.D(4 * j + r, c + 2) = -config.mu;
    }
  }
}

}  // namespace alphred::mpc
