// TripodHarness: the tripod mode on MuJoCo without the rest of the stack (tests only): the
// MujocoRobot in its arena, the EKF (or ground truth), the contact stage and the mode, each
// at its rate on the 1 kHz HAL clock (estimator 400 Hz, controller 700 Hz, as the lockstep
// driver runs them), with task requests from a list. It scores from MuJoCo's ground truth:
// the tasks by eval/task_scorer.h (press force, strike speed and peak force), and over the
// whole run every stance foot's slip and the roll and pitch. ALPHRED_TRIPOD_TRACE=N prints the state every N ticks.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "behavior/tripod_mode.h"
#include "estimate/contact_stage.h"
#include "estimate/ekf_estimator.h"
#include "estimate/filter_config.h"
#include "estimate/state_estimator.h"
#include "eval/task_scorer.h"
#include "model/robot_model.h"
#include "runtime/rate_divider.h"
#include "sim/mujoco_robot.h"

namespace alphred::testing {

struct TimedTask {
  double t_s = 0.0;
  TaskRequest request;
};

struct TripodScore {
  // Press (over each press's hold, duration_s from when the force reached force_n).
  double press_rmse_frac = 0.0;     // RMSE of (f_measured - F) / F, the worst press
  double press_mean_n = 0.0;        // mean measured push over the hold, last press
  int press_samples = 0;
  // Over the tripod: every stance foot's largest horizontal excursion from where it stood.
  double max_slip_m = 0.0;
  double max_abs_roll_rad = 0.0, max_abs_pitch_rad = 0.0;
  // Strike: foot speed along the direction at the first touch (truth), peak contact force.
  double strike_speed_mps = 0.0;
  double strike_peak_force_n = 0.0;
  bool nonfinite_command = false;
};

class TripodHarness {
 public:
  TripodHarness(const RobotModel& model, sim::SimConfig sim_config, bool ekf = true, TripodConfig config = {})
      : model_(model), robot_(model, sim_config), stage_(model, ContactStageConfig{}), mode_(model, config) {
    if (ekf) {
      estimate::FilterConfig f = estimate::MakeFilterConfig(sim_config.sensors);
      f.flat_ground = sim_config.terrain.empty();
      estimator_ = std::make_unique<estimate::EkfEstimator>(model, f);
    } else {
      estimator_ = std::make_unique<GroundTruthEstimator>();
    }
    ControllerContext context;
    context.support = &support_;
    mode_.Configure(context);
    UpdateEstimator();
  }

  void Run(double until_s, const std::vector<TimedTask>& tasks) {
    const RateDivider est(400.0, 0.001), ctrl(700.0, 0.001);
    while (robot_.sensors().t_s < until_s - 1e-9) {
      const double t = robot_.sensors().t_s;
      while (next_task_ < tasks.size() && tasks[next_task_].t_s <= t + 1e-12) {
        command_.task = tasks[next_task_].request;
        command_.task.index = static_cast<int>(next_task_);
        ++next_task_;
      }
      if (est.Due(tick_)) UpdateEstimator();
      if (ctrl.Due(tick_)) {
        ContactExpectation expect;
        mode_.Expect(t, &expect);
        stage_.Update(t, robot_.sensors(), estimator_->state(), expect,
                      support_.empty() ? GroundPlaneEstimate{} : support_.Latest().ground, &contacts_);
        ControlInput in;
        in.t_s = t;
        in.sensors = &robot_.sensors();
        in.state = &estimator_->state();
        in.contacts = &contacts_;
        in.command = command_;
        if (!mode_.active()) mode_.ActivateInMode(in);
        status_ = mode_.Update(in, command_out_);
        if (!(command_out_.tau_ff_nm.allFinite() && command_out_.q_des_rad.allFinite() &&
              command_out_.kp_nm_per_rad.allFinite() && command_out_.kd_nms_per_rad.allFinite()))
          score_.nonfinite_command = true;
        robot_.Write(command_out_);
      }
      robot_.Step();
      ++tick_;
      Score();
      if (trace_ && tick_ % trace_ == 0) Trace();
    }
  }

  const TripodMode& mode() const { return mode_; }
  ControlStatus status() const { return status_; }
  const TripodScore& score() const { return score_; }
  sim::MujocoRobot& robot() { return robot_; }
  const StateEstimator& estimator() const { return *estimator_; }

 private:
  void UpdateEstimator() {
    EstimatorInput in;
    in.sensors = &robot_.sensors();
    in.truth = robot_.ground_truth();
    in.contact_probability =
        support_.empty() ? SwitchProbabilities(robot_.sensors()) : AnchorProbabilities(contacts_, &support_.Latest());
    estimator_->Update(in);
  }

  void Score() {
    const hal::GroundTruth& g = *robot_.ground_truth();
    const int f = mode_.free_limb();
    const Mat3 R = g.q_WB.toRotationMatrix();
    const double roll = std::atan2(R(2, 1), R(2, 2)), pitch = std::asin(-std::clamp(R(2, 0), -1.0, 1.0));
    score_.max_abs_roll_rad = std::max(score_.max_abs_roll_rad, std::abs(roll));
    score_.max_abs_pitch_rad = std::max(score_.max_abs_pitch_rad, std::abs(pitch));

    if (!started_) {
      for (int i = 0; i < kNumLimbs; ++i) foot0_[i] = g.p_WF_m[i];
      started_ = true;
    }
    for (int i = 0; i < kNumLimbs; ++i)
      if (i != f) score_.max_slip_m = std::max(score_.max_slip_m, (g.p_WF_m[i] - foot0_[i]).head<2>().norm());
    tasks_.Add(mode_.task_activity(), g, 0.001);
    // The worst press and the last strike the scorer saw.
    for (int k = 0; k < mode_.task_count(); ++k) {
      const TaskTruth& t = tasks_.truth(k);
      if (t.press_samples > 0) {
        score_.press_samples = static_cast<int>(t.press_samples);
        score_.press_mean_n = t.press_force_mean_n;
        score_.press_rmse_frac = std::max(score_.press_rmse_frac, t.press_force_rmse_frac);
      }
      if (std::isfinite(t.strike_speed_mps)) {
        score_.strike_speed_mps = t.strike_speed_mps;
        score_.strike_peak_force_n = t.strike_peak_force_n;
      }
    }
  }

  void Trace() const {
    const hal::GroundTruth& g = *robot_.ground_truth();
    const BodyState& e = estimator_->state();
    const Mat3 R = g.q_WB.toRotationMatrix();
    const int f = mode_.free_limb();
    std::printf("t %.3f st %-8s main %d z %.3f (est %.3f) xy %.3f %.3f (est %.3f %.3f) roll %.3f pitch %.3f margin %.3f "
                "free %.3f %.3f %.3f f_free %.1f %.1f %.1f cmd %.1f\n",
                g.t_s, ToString(mode_.task_stage()), static_cast<int>(mode_.progress().phase), g.p_WB_m.z(),
                e.p_WB_m.z(), g.p_WB_m.x(), g.p_WB_m.y(), e.p_WB_m.x(), e.p_WB_m.y(), std::atan2(R(2, 1), R(2, 2)),
                std::asin(-std::clamp(R(2, 0), -1.0, 1.0)), mode_.progress().support_margin_m, g.p_WF_m[f].x(),
                g.p_WF_m[f].y(), g.p_WF_m[f].z(), g.f_WF_n[f].x(), g.f_WF_n[f].y(), g.f_WF_n[f].z(),
                mode_.commanded_force_n());
    for (int i = 0; i < kNumLimbs; ++i)
      std::printf("  foot %d d %.4f %.4f f %.1f %.1f %.1f\n", i, g.p_WF_m[i].x() - foot0_[i].x(),
                  g.p_WF_m[i].y() - foot0_[i].y(), g.f_WF_n[i].x(), g.f_WF_n[i].y(), g.f_WF_n[i].z());
  }

  long trace_ = std::getenv("ALPHRED_TRIPOD_TRACE") ? std::atol(std::getenv("ALPHRED_TRIPOD_TRACE")) : 0;
  const RobotModel& model_;
  sim::MujocoRobot robot_;
  std::unique_ptr<StateEstimator> estimator_;
  ContactStage stage_;
  TripodMode mode_;
  Mailbox<SupportState> support_;
  ContactReport contacts_;
  ControlCommand command_;
  hal::JointCommand command_out_;
  ControlStatus status_ = ControlStatus::kInactive;
  std::size_t next_task_ = 0;
  long tick_ = 0;
  TripodScore score_;
  bool started_ = false;
  LimbArray3 foot0_{};
  TaskScorer tasks_;
};

}  // namespace alphred::testing
