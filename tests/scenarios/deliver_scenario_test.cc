// scenarios/deliver_box4.yaml (issue 13, D 5.3) through the mode machine on the EKF: the belly
// pick-up of box 4, the rise with the box on the back, the dynamic stance, a trot carry_to 3 m
// with the learned payload in the MPC, the sit back onto the belly and the drop-off (the pick in
// reverse, behavior/manip_drop.cc); then the same run with `mpc.payload_model: false`.
// Checked against the truth: the pick latched the box, the carry reached the point on the
// estimate, the drop set the box down and released it, and the box rests upright on the ground
// within 6 cm of where the drop put it (the set-down point, ManipScan::SetDownCentreB, through
// the true body pose at the drop's end; 4.0 and 4.5 cm measured with the model on and off), no fall. The "within 10 cm of the target" on
// the truth is printed, not checked: the carry steers on the EKF, whose heading drifts (docs/
// manipulation.md "The drop-off"); the drop's cycles
// allocate nothing (this binary counts allocations, tests/testing/allocation_counter.h); with the
// model on the MPC planned for robot + learned box (its requests' mass), off for the robot alone.
// The trot's tracking while carrying is printed for both, from the ground truth (velocity
// against the controller's reference, height, roll and pitch) and from the estimate
// (ManipCarry's, also in summary.json tasks[i].carry).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
#include "behavior/caster_mode.h"
#include "behavior/manip_carry.h"
#include "control/locomotion_controller.h"
#include "core/so3.h"
#include "control/mpc_stance.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "sim/package.h"

namespace alphred {
namespace {

struct Delivery {
  TaskRecord pick, carry, drop;
  double mass_learned_kg = 0.0;
  double mpc_mass_kg = 0.0;         // the MPC requests' body mass while carrying (0: the config's)
  bool mpc_body_from_input = false;
  CarryTracking estimate;
  // Ground truth while the carry ran.
  int samples = 0;
  double velocity_rmse_mps = 0.0, height_mean_m = 0.0, height_rmse_m = 0.0, roll_rmse_rad = 0.0, pitch_rmse_rad = 0.0;
  double estimate_error_m = 0.0;    // the estimate's horizontal position error at the carry's end
  double yaw_error_rad = 0.0;       // and its yaw error then
  Vec3 rest_W_m = Vec3::Zero();     // the box at the end (truth)
  double rest_miss_m = 0.0;         // its centre from the target, horizontal
  Vec3 set_down_truth_W_m = Vec3::Zero();   // the set-down point through the true body pose at the drop's end
  long drop_allocations = -1;       // from the drop's request to its end
  bool on_back = false, upright = false, latched = false, fell = false;
};

Delivery RunDelivery(bool payload_model) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/deliver_box4.yaml");
  s.mpc.payload_model = payload_model;
  Simulation sim(s);
  const Vec3 target = s.tasks[1].request.point_W_m;
  const double t_drop_s = s.tasks[2].t_s;
  const auto* caster = dynamic_cast<const CasterMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kCaster));
  EXPECT_NE(caster, nullptr);
  std::optional<alphred::testing::AllocationWindow> drop_window;
  Delivery out;
  double sum_v2 = 0.0, sum_h = 0.0, sum_dh2 = 0.0, sum_r2 = 0.0, sum_p2 = 0.0;
  bool was_running = false;
  while (!sim.Done()) {
    if (!drop_window && out.drop_allocations < 0 && sim.time_s() >= t_drop_s - 0.01) drop_window.emplace();
    sim.Tick();
    if (drop_window && caster && caster->manipulation_tasks().count() >= 2 &&
        caster->manipulation_tasks().record(1).status != TaskStatus::kRunning) {
      out.drop_allocations = drop_window->count();
      drop_window.reset();
      const hal::GroundTruth& x_end = *sim.robot_const().ground_truth();
      out.set_down_truth_W_m = x_end.p_WB_m + x_end.q_WB.toRotationMatrix() * caster->manipulation_tasks().payload(0).p_B_set_down_m;
    }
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
      const Vec3& p_est = sim.stack().estimate().p_WB_m;
      out.estimate_error_m = std::hypot(p_est.x() - x.p_WB_m.x(), p_est.y() - x.p_WB_m.y());
      out.yaw_error_rad = YawOf(sim.stack().estimate().q_WB.toRotationMatrix()) - YawOf(x.q_WB.toRotationMatrix());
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
  out.rest_W_m = end.pos_W_m;
  out.rest_miss_m = std::hypot(end.pos_W_m.x() - target.x(), end.pos_W_m.y() - target.y());
  out.on_back = end.on_back;
  out.upright = end.upright;
  out.latched = sim.robot_const().sensors().magnet_latched;
  out.fell = sim.metrics().fell;
  if (caster && caster->manipulation_tasks().count() > 0) {
    out.pick = caster->manipulation_tasks().record(0);
    out.mass_learned_kg = caster->manipulation_tasks().payload(0).mass_kg;
  }
  if (caster && caster->manipulation_tasks().count() > 1) out.drop = caster->manipulation_tasks().record(1);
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
      "deliver_box4 payload model %-3s: pick %s, carry %s (%s) t %.2f-%.2f s (the EKF's position error then %.3f m, "
      "yaw error %.4f rad); MPC body mass %.3f kg (learned box %.3f kg)\n"
      "  drop %s (%s) t %.2f-%.2f s: box at rest at (%.3f, %.3f, %.3f) m, %.3f m from the target, %.3f m from "
      "the set-down point (truth); "
      "%ld allocations from the drop's request to its end\n"
      "  truth    (%d cycles): velocity RMSE %.4f m/s, height mean %.4f m, height RMSE to the reference %.4f m, "
      "roll RMSE %.4f rad, pitch RMSE %.4f rad\n"
      "  estimate (%d cycles): velocity RMSE %.4f m/s, height mean %.4f m (std %.4f), roll RMSE %.4f rad, pitch RMSE "
      "%.4f rad, max |roll| %.4f, max |pitch| %.4f\n"
      "  end: box on the back %d, upright %d, latched %d, fell %d\n",
      label, ToString(d.pick.status), ToString(d.carry.status), d.carry.reason, d.carry.t_start_s, d.carry.t_end_s,
      d.estimate_error_m, d.yaw_error_rad, d.mpc_mass_kg, d.mass_learned_kg, ToString(d.drop.status), d.drop.reason,
      d.drop.t_start_s, d.drop.t_end_s, d.rest_W_m.x(), d.rest_W_m.y(), d.rest_W_m.z(), d.rest_miss_m,
      std::hypot(d.rest_W_m.x() - d.set_down_truth_W_m.x(), d.rest_W_m.y() - d.set_down_truth_W_m.y()),
      d.drop_allocations, d.samples, d.velocity_rmse_mps, d.height_mean_m, d.height_rmse_m,
      d.roll_rmse_rad, d.pitch_rmse_rad, d.estimate.samples, d.estimate.velocity_rmse_mps, d.estimate.height_mean_m,
      d.estimate.height_std_m, d.estimate.roll_rmse_rad, d.estimate.pitch_rmse_rad, d.estimate.max_abs_roll_rad,
      d.estimate.max_abs_pitch_rad, d.on_back, d.upright, d.latched, d.fell);
}

void ExpectDelivered(const Delivery& d) {
  EXPECT_EQ(d.pick.status, TaskStatus::kOk) << d.pick.reason;
  EXPECT_EQ(d.carry.status, TaskStatus::kOk) << d.carry.reason;
  EXPECT_GT(d.samples, 1000);
  EXPECT_EQ(d.drop.kind, TaskKind::kDrop);
  EXPECT_EQ(d.drop.status, TaskStatus::kOk) << d.drop.reason;
  // Where the drop put it, on the truth; upright on the ground (half its 14 cm height).
  EXPECT_LT(std::hypot(d.rest_W_m.x() - d.set_down_truth_W_m.x(), d.rest_W_m.y() - d.set_down_truth_W_m.y()), 0.06);
  // Issue 13's "the box rests within 10 cm of the target", on the truth (here at 1 kg, not the
  // acceptance's 2 kg: docs/manipulation.md): the carry's hold and the estimator's heading.
  EXPECT_LT(d.rest_miss_m, 0.10);
  EXPECT_NEAR(d.rest_W_m.z(), 0.07, 0.01);
  EXPECT_FALSE(d.on_back);
  EXPECT_TRUE(d.upright);
  EXPECT_FALSE(d.latched);
  EXPECT_FALSE(d.fell);
  EXPECT_EQ(d.drop_allocations, 0);
}

TEST(DeliverScenario, Box4CarriedAndDroppedWithThePayloadModelOnAndOff) {
  const Delivery on = RunDelivery(true);
  const Delivery off = RunDelivery(false);
  Print("on", on);
  Print("off", off);
  ExpectDelivered(on);
  ExpectDelivered(off);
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
