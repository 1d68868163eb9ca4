// scenarios/deliver_box4.yaml (issue 13, D 5.3) through the mode machine on the EKF: the belly
// pick-up of box 4, the rise with the box on the back, the dynamic stance, a trot carry_to 3 m
// with the learned payload in the MPC; then the same run with `mpc.payload_model: false`.
// Checked: the pick latched the box; the carry reached the EKF's target (carry_to ends ok when
// the estimate is within its 5 cm of the point; on the truth the body is within 0.10 m of it
// plus the EKF's own position error then, which the carry cannot see); the box is still on the
// back and upright, no fall (the truth); with the model on the MPC planned for robot + learned
// box (its requests' mass), off for the robot alone. Not checked here: issue 13's "the box rests
// within 10 cm of the target" (after a drop-off, on the truth). The trot's tracking while
// carrying is printed for both, from the ground truth (velocity against the controller's
// reference, height, roll and pitch) and from the estimate (ManipCarry's, also in summary.json
// tasks[i].carry).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "behavior/caster_mode.h"
#include "behavior/manip_carry.h"
#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "sim/package.h"

namespace alphred {
namespace {

struct Delivery {
  TaskRecord pick, carry;
  double mass_learned_kg = 0.0;
  double mpc_mass_kg = 0.0;         // the MPC requests' body mass while carrying (0: the config's)
  bool mpc_body_from_input = false;
  CarryTracking estimate;
  // Ground truth while the carry ran.
  int samples = 0;
  double velocity_rmse_mps = 0.0, height_mean_m = 0.0, height_rmse_m = 0.0, roll_rmse_rad = 0.0, pitch_rmse_rad = 0.0;
  double carry_miss_m = 0.0;        // truth body origin to the point at the carry's end, horizontal
  double estimate_error_m = 0.0;    // the estimate's horizontal position error then
  bool on_back = false, upright = false, latched = false, fell = false;
};

Delivery RunDelivery(bool payload_model) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/deliver_box4.yaml");
  s.mpc.payload_model = payload_model;
  Simulation sim(s);
  const Vec3 target = s.tasks[1].request.point_W_m;
  Delivery out;
  double sum_v2 = 0.0, sum_h = 0.0, sum_dh2 = 0.0, sum_r2 = 0.0, sum_p2 = 0.0;
  bool was_running = false;
  while (!sim.Done()) {
    sim.Tick();
    const ManipCarry* carry = sim.stack().carry();
    const bool running = carry && carry->count() > 0 && carry->record(carry->count() - 1).status == TaskStatus::kRunning;
    const hal::GroundTruth& x = *sim.robot_const().ground_truth();
    if (running) {
      const BodyReference& ref = sim.stack().reference();
      const Vec3 dv = x.v_WB_mps - ref.v_WB_mps;
      sum_v2 += dv.x() * dv.x() + dv.y() * dv.y();
      sum_h += x.p_WB_m.z();
      sum_dh2 += std::pow(x.p_WB_m.z() - ref.p_WB_m.z(), 2);
      const Mat3 R = x.q_WB.toRotationMatrix();
      sum_r2 += std::pow(std::atan2(R(2, 1), R(2, 2)), 2);
      sum_p2 += std::pow(std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), 2);
      ++out.samples;
      const auto& in = dynamic_cast<const MpcStance&>(
                           dynamic_cast<const LocomotionController&>(sim.stack().controller()).stance())
                           .last_input();
      out.mpc_body_from_input = in.body_from_input;
      out.mpc_mass_kg = in.body_from_input ? in.body.mass_kg : 0.0;
    }
    if (was_running && !running) {
      out.carry_miss_m = std::hypot(target.x() - x.p_WB_m.x(), target.y() - x.p_WB_m.y());
      const Vec3& p_est = sim.stack().estimate().p_WB_m;
      out.estimate_error_m = std::hypot(p_est.x() - x.p_WB_m.x(), p_est.y() - x.p_WB_m.y());
    }
    was_running = running;
  }
  if (out.samples > 0) {
    const double n = out.samples;
    out.velocity_rmse_mps = std::sqrt(sum_v2 / n);
    out.height_mean_m = sum_h / n;
    out.height_rmse_m = std::sqrt(sum_dh2 / n);
    out.roll_rmse_rad = std::sqrt(sum_r2 / n);
    out.pitch_rmse_rad = std::sqrt(sum_p2 / n);
  }
  const sim::PackageState end = sim.robot_const().PackageStates()[0];
  out.on_back = end.on_back;
  out.upright = end.upright;
  out.latched = sim.robot_const().sensors().magnet_latched;
  out.fell = sim.metrics().fell;
  const auto* caster = dynamic_cast<const CasterMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kCaster));
  EXPECT_NE(caster, nullptr);
  if (caster && caster->manipulation_tasks().count() > 0) {
    out.pick = caster->manipulation_tasks().record(0);
    out.mass_learned_kg = caster->manipulation_tasks().payload(0).mass_kg;
  }
  const ManipCarry* carry = sim.stack().carry();
  EXPECT_NE(carry, nullptr);
  if (carry && carry->count() > 0) {
    out.carry = carry->record(0);
    out.estimate = carry->tracking(0);
  }
  return out;
}

void Print(const char* label, const Delivery& d) {
  std::printf(
      "deliver_box4 payload model %-3s: pick %s, carry %s (%s) t %.2f-%.2f s, truth miss %.3f m (the EKF's position "
      "error then %.3f m); MPC body mass %.3f kg "
      "(learned box %.3f kg)\n"
      "  truth    (%d cycles): velocity RMSE %.4f m/s, height mean %.4f m, height RMSE to the reference %.4f m, "
      "roll RMSE %.4f rad, pitch RMSE %.4f rad\n"
      "  estimate (%d cycles): velocity RMSE %.4f m/s, height mean %.4f m (std %.4f), roll RMSE %.4f rad, pitch RMSE "
      "%.4f rad, max |roll| %.4f, max |pitch| %.4f\n"
      "  end: box on the back %d, upright %d, latched %d, fell %d\n",
      label, ToString(d.pick.status), ToString(d.carry.status), d.carry.reason, d.carry.t_start_s, d.carry.t_end_s,
      d.carry_miss_m, d.estimate_error_m, d.mpc_mass_kg, d.mass_learned_kg, d.samples, d.velocity_rmse_mps, d.height_mean_m, d.height_rmse_m,
      d.roll_rmse_rad, d.pitch_rmse_rad, d.estimate.samples, d.estimate.velocity_rmse_mps, d.estimate.height_mean_m,
      d.estimate.height_std_m, d.estimate.roll_rmse_rad, d.estimate.pitch_rmse_rad, d.estimate.max_abs_roll_rad,
      d.estimate.max_abs_pitch_rad, d.on_back, d.upright, d.latched, d.fell);
}

// The carry to the EKF's target, the box held: the carry steers on the EKF, whose yaw drifts
// ~0.1 rad over the 50 s pick (unobservable from the legs), so the truth's miss is bounded by
// 0.10 m plus the estimate's own position error at the carry's end, and no more.
void ExpectCarriedToTheEkfsTarget(const Delivery& d) {
  EXPECT_EQ(d.pick.status, TaskStatus::kOk) << d.pick.reason;
  EXPECT_EQ(d.carry.status, TaskStatus::kOk) << d.carry.reason;
  EXPECT_LT(d.carry_miss_m, 0.10 + d.estimate_error_m);
  EXPECT_LT(d.estimate_error_m, 0.4);
  EXPECT_GT(d.samples, 1000);
  EXPECT_TRUE(d.on_back);
  EXPECT_TRUE(d.upright);
  EXPECT_TRUE(d.latched);
  EXPECT_FALSE(d.fell);
}

TEST(DeliverScenario, Box4CarriedToTheEkfsTargetWithThePayloadModelOnAndOff) {
  const Delivery on = RunDelivery(true);
  const Delivery off = RunDelivery(false);
  Print("on", on);
  Print("off", off);
  ExpectCarriedToTheEkfsTarget(on);
  ExpectCarriedToTheEkfsTarget(off);
  // On: the MPC's requests carry robot + the learned box (not the truth), off: the robot alone.
  const RobotModel robot = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  const double robot_kg = mpc::RobotSrbParams(mpc::MakeMpcConfig(robot)).mass_kg;
  EXPECT_TRUE(on.mpc_body_from_input);
  EXPECT_NEAR(on.mpc_mass_kg, robot_kg + on.mass_learned_kg, 1e-9);
  EXPECT_NEAR(on.mass_learned_kg, 1.0, 0.15);
  EXPECT_FALSE(off.mpc_body_from_input);
}

}  // namespace
}  // namespace alphred
