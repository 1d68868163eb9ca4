#include "control/mpc_stance.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "control/hop_reference.h"
#include "control/swing_trajectory.h"
#include "core/check.h"
#include "core/so3.h"
#include "mpc/stance_torques.h"

namespace alphred {

MpcStance::MpcStance(const RobotModel& params, const mpc::MpcConfig& config, double rate_hz, double swing_height_m,
                     const MpcPort& port)
    : config_(config), dynamics_(params), port_(port), period_s_(1.0 / rate_hz), swing_height_m_(swing_height_m) {
  ALPHRED_CHECK(port.request != nullptr && port.solution != nullptr, "MpcStance needs the request and solution mailboxes");
}

void MpcStance::Reset() {
  next_solve_s_ = -1.0;
  reset_pending_ = true;
  cleared_sequence_ = port_.solution->sequence();
}

bool MpcStance::SetBody(const mpc::SrbBody& body) {
  if (!mpc::IsValidSrbBody(body)) return false;
  body_ = body;
  has_body_ = true;
  return true;
}

bool MpcStance::DesiredContact(int leg, double t_s, const LocomotionState& s, int stage) const {
  if (stage == 0) return s.limb[leg]->output().stance_owned;
  if (t_s < s.schedule->start_s() || t_s + 1e-9 >= s.stand_from_s[leg]) return true;
  return prediction_.contact(stage, leg);
}

void MpcStance::BuildInput(const LocomotionState& s, mpc::MpcInput* input) {
  mpc::MpcInput& in = *input;
  mpc::StateVec x0 = mpc::StateVec::Zero();
  x0.segment<3>(mpc::kTheta) = RollPitchYaw(s.R_WB);
  x0.segment<3>(mpc::kPos) = s.p_WB_m;
  x0.segment<3>(mpc::kOmega) = s.R_WB * s.w_B_radps;
  x0.segment<3>(mpc::kVel) = s.v_WB_mps;
  x0[mpc::kGrav] = config_.gravity_mps2;
  mpc::ReferenceCommand cmd;
  cmd.velocity = s.command;
  cmd.height_m = s.ground_z_W_m + s.height_des_m;
  cmd.roll_rad = s.roll_des_rad;
  cmd.pitch_rad = s.pitch_des_rad;
  cmd.ground_slope_W = s.ground_slope_W;
  mpc::BuildReference(config_, x0, cmd, s.p_des_W_m.head<2>(), &in);
  // Tracking a trajectory plan (D 3.4): its CoM samples over the horizon, in x-y.
  if (s.tracker) {
    for (int k = 1; k <= config_.horizon; ++k) {
      const PlanReference r = s.tracker->Sample(s.t_s + k * config_.dt_s);
      in.x_ref[k].segment<2>(mpc::kPos) = r.p_W_m.head<2>();
      in.x_ref[k].segment<2>(mpc::kVel) = r.v_W_mps.head<2>();
    }
  }

  const int N = config_.horizon;
  // The pronk's flight stages have no force (every foot in swing): its reference is the
  // hop the schedule implies (control/hop_reference.h), a ballistic arc over each flight.
  if (s.schedule->gait() == GaitType::kPronk) {
    for (int k = 1; k <= N; ++k) {
      const double t_k = s.t_s + k * config_.dt_s;
      bool hopping = t_k >= s.schedule->start_s();
      for (int i = 0; i < kNumLimbs; ++i) hopping = hopping && t_k + 1e-9 < s.stand_from_s[i];
      if (!hopping) continue;
      const HopVertical h = HopVerticalAt(s.schedule->Phase(0, t_k), s.schedule->stance_s(), s.schedule->swing_s(),
                                          config_.gravity_mps2);
      in.x_ref[k][mpc::kPos + 2] += h.dz_m;
      in.x_ref[k][mpc::kVel + 2] = h.vz_mps;
    }
  }
  s.schedule->Predict(s.t_s, config_.dt_s, N, &prediction_);
  const LegKinematics& kin = dynamics_.kinematics();
  for (int k = 0; k < N; ++k) {
    const double t_k = s.t_s + k * config_.dt_s;
    const Vec3 p_C = k == 0 ? s.p_WB_m : Vec3(in.x_ref[k].segment<3>(mpc::kPos));
    const Vec3 v_C = k == 0 ? s.v_WB_mps : Vec3(in.x_ref[k].segment<3>(mpc::kVel));
    const Mat3 R_k = k == 0 ? s.R_WB : RotationFromRollPitchYaw(0, 0, in.x_ref[k][mpc::kTheta + 2]);
    for (int i = 0; i < kNumLimbs; ++i) {
      const LimbStateMachine& limb = *s.limb[i];
      const LegFootsteps& steps = s.plan->legs[i];
      const bool standing_now = limb.output().stance_owned;
      mpc::SwingLegPrediction& swing = in.swing[k][i];
      swing = mpc::SwingLegPrediction{};
      in.contact[k][i] = DesiredContact(i, t_k, s, k);
      // When does this leg next lift off, and which foothold is it on at t_k?
      const double t_liftoff = standing_now ? s.t_s + std::max(0.0, s.phase[i].time_to_liftoff_s) : s.t_s;
      if (in.contact[k][i]) {
        Vec3 p = s.p_WF_m[i];
        if (!(standing_now && (t_k < t_liftoff || t_k < s.schedule->start_s()))) {
          for (int j = 0; j < steps.num_steps; ++j) {
            if (t_k + 1e-9 >= steps.steps[j].t_touchdown_s) p = steps.steps[j].p_W_m;
          }
        }
        in.p_WF[k][i] = p;
        continue;
      }
      // Swing at stage k: on the current swing (LO/SW...) or the next one planned.
      SwingTrajectory traj;
      double t_lo;
      if (!standing_now) {
        traj = limb.swing();
        t_lo = s.t_s - limb.output().swing_phase * traj.duration_s;
      } else {
        traj.p_initial_m = s.p_WF_m[i];
        traj.p_final_m = steps.num_steps > 0 ? steps.steps[0].p_W_m : s.p_WF_m[i];
        traj.duration_s = s.schedule->swing_s();
        traj.step_height_m = swing_height_m_;
        t_lo = t_liftoff;
      }
      const double tau = std::clamp(t_k - config_.swing_prediction_delay_s - t_lo, 0.0, traj.duration_s);
      const SwingSample sample = traj.Evaluate(tau);
      in.p_WF[k][i] = sample.p_m;
      if (!config_.swing_dynamics) continue;
      // Joint-space prediction on the planned body pose (D (4.26)-(4.28)).
      const Vec3 p_BF = R_k.transpose() * (sample.p_m - p_C);
      Vec3 q;
      kin.InverseKinematics(i, p_BF, &q);   // nearest pose when out of reach
      const Mat3 J = kin.Jacobian(i, q);
      const Vec3 v_B = R_k.transpose() * (sample.v_mps - v_C);
      const Vec3 qd = J.partialPivLu().solve(v_B);
      swing = mpc::PredictSwingLeg(dynamics_, i, q, qd, R_k.transpose() * sample.a_mps2, R_k, sample.p_m,
                                   config_.swing_point_mass_kg, config_.swing_reaction);
    }
  }
  // The request buffer is reused (a mailbox's loan): say each time which body it is for.
  in.body_from_input = false;
  if (has_body_) ApplyBody(s, &in);
}

void MpcStance::ApplyBody(const LocomotionState& s, mpc::MpcInput* input) const {
  mpc::MpcInput& in = *input;
  in.body_from_input = true;
  in.body = body_.params;
  // The MPC's state is the CoM's: the body origin's pose carried to p_BC (the feet's lever
  // arms d_i = p_WF - p_WC follow). v_C = v_B + w x (R c), with the reference's own rates.
  const Vec3& c_B = body_.p_BC_m;
  const Vec3 c_W0 = s.R_WB * c_B;
  in.x0.segment<3>(mpc::kPos) += c_W0;
  in.x0.segment<3>(mpc::kVel) += Vec3(in.x0.segment<3>(mpc::kOmega)).cross(c_W0);
  for (int k = 1; k <= config_.horizon; ++k) {
    mpc::StateVec& r = in.x_ref[k];
    const Vec3 c_W = mpc::RotationFromEuler(r.segment<3>(mpc::kTheta)) * c_B;
    r.segment<3>(mpc::kPos) += c_W;
    r.segment<3>(mpc::kVel) += Vec3(r.segment<3>(mpc::kOmega)).cross(c_W);
  }
}

void MpcStance::Compute(const LocomotionState& s, std::array<Vec3, kNumLimbs>* tau_nm) {
  if (s.t_s >= next_solve_s_ - 1e-9) {
    MpcRequest& request = port_.request->Loan();
    BuildInput(s, &request.input);
    request.t_s = s.t_s;
    request.reset_safety = reset_pending_;
    reset_pending_ = false;
    port_.request->Publish(s.t_s);
    if (port_.trigger) port_.trigger->RequestPosted();
    next_solve_s_ = (next_solve_s_ < 0 ? s.t_s : next_solve_s_) + period_s_;
    if (next_solve_s_ < s.t_s) next_solve_s_ = s.t_s + period_s_;
  }
  // Play the latest solution: the forces of the stage that contains now (none yet: no force).
  const MpcSolution& solution = port_.solution->Latest();
  const mpc::MpcResult& result = solution.result;
  const int stage =
      std::clamp(static_cast<int>((s.t_s - solution.t_request_s) / config_.dt_s), 0, std::max(result.horizon - 1, 0));
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!s.limb[i]->output().stance_owned) continue;
    const Vec3& f = result.has_forces ? result.f_pred[stage][i] : result.f_W[i];
    (*tau_nm)[i] = mpc::StanceJointTorques(dynamics_.kinematics(), i, s.q[i], s.R_WB, f);
  }
}

}  // namespace alphred
