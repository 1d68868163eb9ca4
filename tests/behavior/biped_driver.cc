#include "biped_driver.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "control/stand_controller.h"
#include "core/mailbox.h"
#include "core/so3.h"
#include "estimate/contact_stage.h"
#include "estimate/ekf_estimator.h"
#include "estimate/filter_config.h"
#include "estimate/state_estimator.h"
#include "runtime/rate_divider.h"
#include "sim/mujoco_robot.h"

namespace alphred::test {

BipedRunResult RunBiped(const RobotModel& model, const BipedRunConfig& config) {
  sim::SimConfig sc;
  sc.seed = config.seed;
  sc.ground.friction = config.friction;
  sc.start_pose = ModePoseId::kOmni;
  sim::MujocoRobot robot(model, sc);

  std::unique_ptr<StateEstimator> est;
  if (config.ekf) {
    estimate::FilterConfig filter = estimate::MakeFilterConfig(sc.sensors);
    filter.flat_ground = true;
    est = std::make_unique<estimate::EkfEstimator>(model, filter);
  } else {
    est = std::make_unique<GroundTruthEstimator>();
  }
  ContactStage stage(model, ContactStageConfig{});
  Mailbox<SupportState> support;
  StandController stand(model, ModePoseId::kOmni);
  BipedMode mode(model, config.mode);
  ControllerContext ctx;
  ctx.support = &support;
  stand.Configure(ctx);
  mode.Configure(ctx);

  const double tick = robot.tick_s();
  RateDivider est_div(400.0, tick), ctrl_div(700.0, tick);
  ContactReport contacts;
  ContactExpectation expect;
  hal::JointCommand cmd;
  BipedRunResult r;
  r.min_margin_m = r.min_margin_balance_m = std::numeric_limits<double>::infinity();
  bool in_mode = false, exit_requested = false;
  std::size_t next_push = 0, next_height = 0;
  Vec3 free_lo[kNumLimbs], free_hi[kNumLimbs];
  for (int i = 0; i < kNumLimbs; ++i) {
    free_lo[i].setConstant(1e9);
    free_hi[i].setConstant(-1e9);
  }
  double height_ref = config.mode.height_m, t_height_set = 0.0;
  const double nominal_h = model.mode_pose(ModePoseId::kOmni).base_height_m;

  auto estimate = [&] {
    EstimatorInput in;
    in.sensors = &robot.sensors();
    in.truth = robot.ground_truth();
    in.contact_probability = contacts.contact == std::array<bool, kNumLimbs>{true, true, true, true} &&
                                     support.sequence() == 0
                                 ? SwitchProbabilities(robot.sensors())
                                 : AnchorProbabilities(contacts, support.sequence() ? &support.Latest() : nullptr);
    est->Update(in);
  };
  estimate();
  for (long tick_i = 0;; ++tick_i) {
    const double t = robot.sensors().t_s;
    if (t > config.timeout_s || robot.failure() != nullptr) break;
    if (est_div.Due(tick_i)) estimate();
    if (ctrl_div.Due(tick_i)) {
      ControlInput in;
      in.t_s = t;
      in.sensors = &robot.sensors();
      in.state = &est->state();
      if (in_mode) mode.Expect(t, &expect);
      else
        for (FootExpectation& f : expect.feet) f = FootExpectation{true, INFINITY, INFINITY, false, 0.0};
      stage.Update(t, robot.sensors(), est->state(), expect, support.Latest().ground, &contacts);
      in.contacts = &contacts;
      if (!in_mode && t >= 1.0) {
        const char* why = "";
        r.can_enter = mode.CanEnter(in, &why);
        if (!r.can_enter) {
          r.reason = why;
          break;
        }
        stand.Deactivate();
        if (config.on_mode_start) config.on_mode_start();
        mode.Activate(in);
        in_mode = true;
      }
      if (in_mode) {
        mode.Update(in, cmd);
      } else {
        if (!stand.active()) stand.Activate(in);
        stand.Update(in, cmd);
      }
      robot.Write(cmd);
    }
    robot.Step();
    if (!in_mode) continue;

    const hal::GroundTruth& gt = *robot.ground_truth();
    const ModeProgress pr = mode.progress();
    const Vec3 rpy = RollPitchYaw(gt.q_WB.toRotationMatrix());
    r.max_tilt_rad = std::max({r.max_tilt_rad, std::abs(rpy.x()), std::abs(rpy.y())});
    if (gt.p_WB_m.z() < 0.5 * nominal_h || std::abs(rpy.x()) > 1.0 || std::abs(rpy.y()) > 1.0 || gt.body_contact)
      r.fell = true;
    r.max_estimate_error_m = std::max(r.max_estimate_error_m, (est->state().p_WB_m - gt.p_WB_m).norm());
    if (std::isfinite(pr.support_margin_m) && mode.phase() != BipedMode::Phase::kDone) {
      if (pr.support_margin_m < r.min_margin_m) {
        r.min_margin_phase = ToString(mode.phase());
        r.min_margin_step_limb = mode.step_limb();
        r.min_margin_to_biped = mode.stepping_to_biped();
        r.min_margin_com_error_m = (mode.com_W_m() - mode.com_ref_W_m()).head<2>().norm();
      }
      r.min_margin_m = std::min(r.min_margin_m, pr.support_margin_m);
      if (mode.phase() == BipedMode::Phase::kBalance)
        r.min_margin_balance_m = std::min(r.min_margin_balance_m, pr.support_margin_m);
    }
    if (pr.phase == ModePhase::kFailed) {
      r.failed = true;
      r.reason = pr.reason;
      break;
    }
    if (mode.phase() == BipedMode::Phase::kBalance) {
      if (!r.entered) {
        r.entered = true;
        r.t_balance_start_s = t;
        t_height_set = t;
        height_ref = mode.body_height_ref_m();
      }
      const double tb = t - r.t_balance_start_s;
      while (next_push < config.pushes.size() && tb >= config.pushes[next_push].t_after_balance_s) {
        const Vec3 dv_W = gt.q_WB.toRotationMatrix() * config.pushes[next_push].delta_v_B_mps;
        mjData* d = robot.data();
        for (int k = 0; k < 3; ++k) d->qvel[k] += dv_W[k];   // the free joint's linear velocity
        ++next_push;
      }
      while (next_height < config.heights.size() && tb >= config.heights[next_height].first) {
        mode.SetBodyHeight(config.heights[next_height].second);
        height_ref = mode.body_height_ref_m();
        t_height_set = t;
        ++next_height;
      }
      // Height held: from 6 s after a change (0.22 m at the 0.05 m/s rate limit, then the PD settles).
      if (t - t_height_set > 6.0)
        r.max_height_error_m = std::max(r.max_height_error_m, std::abs(gt.p_WB_m.z() - height_ref));
      for (int i = 0; i < kNumLimbs; ++i) {
        const Vec3 p = model.kinematics().FootPosition(i, robot.sensors().q_rad.segment<3>(3 * i));
        free_lo[i] = free_lo[i].cwiseMin(p);
        free_hi[i] = free_hi[i].cwiseMax(p);
      }
      if (tb >= config.balance_s && !exit_requested) {
        mode.RequestExit();
        exit_requested = true;
      }
    }
    if (pr.phase == ModePhase::kDone) {
      r.exited = true;
      r.t_done_s = t;
      break;
    }
  }
  if (in_mode && config.on_mode_end) config.on_mode_end();
  for (int i : {model.roles.manipulation[0], model.roles.manipulation[1]})
    if (r.entered) r.max_free_foot_travel_m = std::max(r.max_free_foot_travel_m, (free_hi[i] - free_lo[i]).maxCoeff());
  r.nonfinite_commands = robot.rejected_commands();
  return r;
}

}  // namespace alphred::test
