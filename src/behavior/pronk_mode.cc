#include "behavior/pronk_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/config_error.h"
#include "core/so3.h"

namespace alphred {
namespace {

LocomotionConfig PronkLocomotionConfig(const PronkConfig& c) {
  LocomotionConfig loco;
  loco.mode = "dynamic";   // pronking starts from the dynamic stance (runtime ModePoseName)
  loco.gait = GaitType::kPronk;
  loco.stance_s = c.stance_s;
  loco.swing_s = c.flight_s;
  return loco;
}

double StepToward(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

}  // namespace

const char* ToString(PronkMode::Stage stage) {
  switch (stage) {
    case PronkMode::Stage::kSettleIn: return "settle_in";
    case PronkMode::Stage::kHopping: return "hopping";
    case PronkMode::Stage::kStopping: return "stopping";
    case PronkMode::Stage::kSettleOut: return "settle_out";
    case PronkMode::Stage::kDone: return "done";
    case PronkMode::Stage::kFailed: return "failed";
  }
  return "?";
}

void Validate(const PronkConfig& c) {
  auto positive = [](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw ConfigError("pronk", key, "must be a finite value > 0, got " + std::to_string(v));
  };
  positive(c.stance_s, "stance_s");
  positive(c.flight_s, "flight_s");
  positive(c.max_accel_mps2, "max_accel_mps2");
  positive(c.rest_speed_mps, "rest_speed_mps");
  positive(c.rest_yaw_rate_radps, "rest_yaw_rate_radps");
  positive(c.max_stop_wait_s, "max_stop_wait_s");
  if (!(c.settle_s >= 0.0) || !std::isfinite(c.settle_s))
    throw ConfigError("pronk", "settle_s", "must be a finite time >= 0 s, got " + std::to_string(c.settle_s));
}

PronkMode::PronkMode(const RobotModel& model, const PronkConfig& config, std::unique_ptr<StanceStrategy> stance)
    : model_(model),
      config_((Validate(config), config)),
      schedule_(GaitType::kPronk, model.roles, config.stance_s, config.flight_s),
      locomotion_(model, PronkLocomotionConfig(config), std::move(stance)) {}

void PronkMode::Configure(const ControllerContext& context) {
  Controller::Configure(context);
  ControllerContext own = context;
  own.schedule = &schedule_;
  own.plan = nullptr;   // the pronk runs on its own straight-line reference
  locomotion_.Configure(own);
}

bool PronkMode::CanEnter(const ControlInput& in, const char** why) const {
  const Vec3 rpy = RollPitchYaw(in.state->q_WB.toRotationMatrix());
  if (std::abs(rpy.x()) > kMaxEntryTilt_rad || std::abs(rpy.y()) > kMaxEntryTilt_rad) {
    *why = "pronk: the body is not level (|roll| or |pitch| above 0.1 rad)";
    return false;
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!in.contacts->contact[i]) {
      *why = "pronk: a foot is not on the ground";
      return false;
    }
  }
  *why = "";
  return true;
}

void PronkMode::Activate(const ControlInput& in) {
  // The pronk's phase origin: the first hop's stance begins after the settle.
  schedule_ = GaitSchedule(GaitType::kPronk, model_.roles, config_.stance_s, config_.flight_s,
                           in.t_s + config_.settle_s);
  locomotion_.Reset();
  locomotion_.Activate(in);
  stage_ = Stage::kSettleIn;
  reason_ = "";
  t_stage_s_ = t_last_s_ = in.t_s;
  exit_requested_ = false;
  ramped_ = VelocityCommand{};
  active_ = true;
}

void PronkMode::Deactivate() {
  locomotion_.Deactivate();
  active_ = false;
}

void PronkMode::Reset() {
  locomotion_.Reset();
  active_ = false;
  stage_ = Stage::kDone;
  reason_ = "";
  exit_requested_ = false;
}

void PronkMode::RequestExit() { exit_requested_ = true; }

void PronkMode::Ramp(const VelocityCommand& target, double dt_s) {
  const double step = config_.max_accel_mps2 * dt_s;
  ramped_.vx_mps = StepToward(ramped_.vx_mps, target.vx_mps, step);
  ramped_.vy_mps = StepToward(ramped_.vy_mps, target.vy_mps, step);
  ramped_.yaw_rate_radps = StepToward(ramped_.yaw_rate_radps, target.yaw_rate_radps, step);
}

bool PronkMode::AllLanded() const {
  const BodyReference& r = locomotion_.reference();
  for (int i = 0; i < kNumLimbs; ++i)
    if (!r.contact[i]) return false;   // stance-owned (ST / ETD): the limb state machine landed it
  return true;
}

ControlStatus PronkMode::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  const double dt = std::max(0.0, in.t_s - t_last_s_);
  t_last_s_ = in.t_s;
  const VelocityCommand zero{};
  const VelocityCommand* target = &zero;
  switch (stage_) {
    case Stage::kSettleIn:
      if (in.t_s + 1e-9 >= schedule_.start_s()) {
        stage_ = Stage::kHopping;
        t_stage_s_ = in.t_s;
      }
      break;
    case Stage::kHopping:
      target = &in.command.velocity;
      if (exit_requested_) {
        stage_ = Stage::kStopping;
        t_stage_s_ = in.t_s;
        target = &zero;
      }
      break;
    case Stage::kStopping: {
      const bool still = ramped_.vx_mps == 0.0 && ramped_.vy_mps == 0.0 && ramped_.yaw_rate_radps == 0.0;
      const LegPhase p = schedule_.Phase(0, in.t_s);   // every leg shares the pronk's phase
      const bool mid_stance = p.in_stance && p.elapsed_s >= 0.5 * config_.stance_s;
      const bool landed = AllLanded() || in.t_s - t_stage_s_ > config_.max_stop_wait_s;
      if (still && mid_stance && landed) {
        // Mid-stance, the body near the bottom of its dip and moving little: stand from here.
        schedule_ = GaitSchedule(GaitType::kStand, model_.roles, config_.stance_s, config_.flight_s, in.t_s);
        stage_ = Stage::kSettleOut;
        t_stage_s_ = in.t_s;
      }
      break;
    }
    case Stage::kSettleOut: {
      const BodyState& x = *in.state;
      const bool rest = x.v_WB_mps.head<2>().norm() < config_.rest_speed_mps &&
                        std::abs(x.w_B_radps.z()) < config_.rest_yaw_rate_radps;
      if (rest && in.t_s - t_stage_s_ >= config_.settle_s) {
        stage_ = Stage::kDone;
        t_stage_s_ = in.t_s;
      }
      break;
    }
    case Stage::kDone:
    case Stage::kFailed:
      break;
  }
  Ramp(*target, dt);
  ControlInput inner = in;
  inner.command.velocity = ramped_;
  const ControlStatus status = locomotion_.Update(inner, out);
  if (status == ControlStatus::kSafeStand && stage_ != Stage::kFailed) {
    stage_ = Stage::kFailed;
    reason_ = "pronk: the MPC gave up (safe stand)";
    t_stage_s_ = in.t_s;
  }
  return status;
}

ModeProgress PronkMode::progress() const {
  ModeProgress p;
  switch (stage_) {
    case Stage::kSettleIn: p.phase = ModePhase::kEntering; break;
    case Stage::kHopping: p.phase = ModePhase::kActive; break;
    case Stage::kStopping:
    case Stage::kSettleOut: p.phase = ModePhase::kExiting; break;
    case Stage::kDone: p.phase = ModePhase::kDone; break;
    case Stage::kFailed: p.phase = ModePhase::kFailed; break;
  }
  p.reason = reason_;
  return p;
}

void PronkMode::Expect(double t_s, ContactExpectation* out) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLimbs; ++i) {
    FootExpectation& f = out->feet[i];
    const bool standing = t_s < schedule_.start_s() || schedule_.gait() == GaitType::kStand;
    const LegPhase phase = schedule_.Phase(i, t_s);
    f.scheduled_stance = standing || phase.in_stance;
    f.elapsed_s = standing ? kInf : phase.elapsed_s;
    f.remaining_s = standing ? kInf : phase.remaining_s;
    f.ground_from_plan = false;
    f.ground_z_W_m = 0.0;
  }
}

}  // namespace alphred
