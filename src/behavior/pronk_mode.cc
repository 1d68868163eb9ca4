#include "behavior/pronk_mode.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "behavior/behavior.h"
#include "core/config_error.h"
#include "core/so3.h"

namespace alphred {
namespace {

// Every foot of `pose` can be lifted with the CoM at the margin inside the other three (as
// the dynamic mode checks its stances).
bool QuasiStaticFeasible(const ModePose& pose, double margin_m) {
  for (int k = 0; k < kNumLimbs; ++k) {
    std::array<Vec2, 3> tri;
    int n = 0;
    for (int i = 0; i < kNumLimbs; ++i)
      if (i != k) tri[n++] = pose.foot_pos_B_m[i].head<2>();
    Vec2 target;
    if (!FootReposition::ShiftTarget(tri, Vec2::Zero(), margin_m, &target)) return false;
  }
  return true;
}

double StepToward(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

}  // namespace

const char* ToString(PronkMode::Stage stage) {
  switch (stage) {
    case PronkMode::Stage::kEnter: return "enter";
    case PronkMode::Stage::kReturn: return "return";
    case PronkMode::Stage::kSettleIn: return "settle_in";
    case PronkMode::Stage::kHopping: return "hopping";
    case PronkMode::Stage::kStopping: return "stopping";
    case PronkMode::Stage::kSettleOut: return "settle_out";
    case PronkMode::Stage::kExit: return "exit";
    case PronkMode::Stage::kExitRetry: return "exit_retry";
    case PronkMode::Stage::kDone: return "done";
    case PronkMode::Stage::kFailed: return "failed";
    case PronkMode::Stage::kSafe: return "safe";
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

PronkMode::PronkMode(const RobotModel& model, std::unique_ptr<Controller> legged, const PronkConfig& config)
    : model_(model),
      config_((Validate(config), config)),
      legged_(std::move(legged)),
      sequence_(model, config.reposition),
      omni_(model.mode_pose(ModePoseId::kOmni)),
      dynamic_(model.mode_pose(ModePoseId::kDynamic)),
      feasible_(QuasiStaticFeasible(omni_, config.reposition.margin_m) &&
                QuasiStaticFeasible(dynamic_, config.reposition.margin_m)),
      schedule_(GaitType::kStand, model.roles, config.stance_s, config.flight_s) {}

void PronkMode::Configure(const ControllerContext& context) {
  Controller::Configure(context);
  ControllerContext own = context;
  own.schedule = &schedule_;
  own.plan = nullptr;   // the pronk runs on its own straight-line reference
  legged_->Configure(own);
}

bool PronkMode::CanEnter(const ControlInput& in, const char** why) const {
  if (std::strcmp(legged_->name(), "mpc") != 0) {
    *why = "pronk: needs controller: mpc (the MPC plans the flight)";
    return false;
  }
  if (!feasible_) {
    *why = "pronk: a stance's support triangles are too small for the support margin";
    return false;
  }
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
  ground_ = context_.support && !context_.support->empty() ? context_.support->Latest().ground : GroundPlaneEstimate{};
  schedule_ = GaitSchedule(GaitType::kStand, model_.roles, config_.stance_s, config_.flight_s);
  sequence_.Enter(in, dynamic_, omni_);
  stage_ = Stage::kEnter;
  reason_ = "";
  t_stage_s_ = t_last_s_ = in.t_s;
  exit_requested_ = false;
  ramped_ = VelocityCommand{};
  active_ = true;
}

void PronkMode::ActivateInMode(const ControlInput& in) {
  reason_ = "";
  exit_requested_ = false;
  ramped_ = VelocityCommand{};
  active_ = true;
  StartHopping(in);
  if (std::strcmp(legged_->name(), "mpc") != 0) {   // no pronk without the MPC: stand, say why
    schedule_ = GaitSchedule(GaitType::kStand, model_.roles, config_.stance_s, config_.flight_s, in.t_s);
    stage_ = Stage::kSafe;
    reason_ = "pronk: needs controller: mpc (the MPC plans the flight)";
  }
}

// The dynamic stance reached: the legged controller takes the robot over, standing until the
// pronk's schedule starts settle_s from now.
void PronkMode::StartHopping(const ControlInput& in) {
  schedule_ = GaitSchedule(GaitType::kPronk, model_.roles, config_.stance_s, config_.flight_s,
                           in.t_s + config_.settle_s);
  legged_->Reset();
  legged_->Activate(in);
  stage_ = Stage::kSettleIn;
  t_stage_s_ = t_last_s_ = in.t_s;
}

void PronkMode::Deactivate() {
  legged_->Deactivate();
  active_ = false;
}

void PronkMode::Reset() {
  legged_->Reset();
  active_ = false;
  stage_ = Stage::kDone;
  reason_ = "";
  exit_requested_ = false;
}

void PronkMode::RequestExit() { exit_requested_ = true; }

bool PronkMode::Repositioning() const {
  return stage_ == Stage::kEnter || stage_ == Stage::kReturn || stage_ == Stage::kExit ||
         stage_ == Stage::kExitRetry || stage_ == Stage::kDone || stage_ == Stage::kFailed;
}

void PronkMode::Ramp(const VelocityCommand& target, double dt_s) {
  const double step = config_.max_accel_mps2 * dt_s;
  ramped_.vx_mps = StepToward(ramped_.vx_mps, target.vx_mps, step);
  ramped_.vy_mps = StepToward(ramped_.vy_mps, target.vy_mps, step);
  ramped_.yaw_rate_radps = StepToward(ramped_.yaw_rate_radps, target.yaw_rate_radps, step);
}

bool PronkMode::AllLanded() const {
  const BodyReference& r = legged_->reference();
  for (int i = 0; i < kNumLimbs; ++i)
    if (!r.contact[i]) return false;   // stance-owned (ST / ETD): the limb state machine landed it
  return true;
}

void PronkMode::ReportSupport(double t_s) {
  if (context_.support == nullptr) return;
  SupportState& m = context_.support->Loan();
  m.stance_owned = sequence_.reposition().stance();
  m.ground = ground_;
  context_.support->Publish(t_s);
}

ControlStatus PronkMode::UpdateReposition(const ControlInput& in, hal::JointCommand& out) {
  const RepositionLeg leg = sequence_.Update(in, out);
  ReportSupport(in.t_s);
  switch (leg) {
    case RepositionLeg::kEntered: StartHopping(in); break;
    case RepositionLeg::kReturn: stage_ = Stage::kReturn; break;
    case RepositionLeg::kExitRetry: stage_ = Stage::kExitRetry; break;
    case RepositionLeg::kReturned: stage_ = Stage::kFailed; break;   // in omni's stance, says why
    case RepositionLeg::kExited: stage_ = Stage::kDone; break;
    case RepositionLeg::kSafe: stage_ = Stage::kSafe; break;
    case RepositionLeg::kIdle:
    case RepositionLeg::kEnter:
    case RepositionLeg::kExit: break;
  }
  if (*sequence_.reason() != '\0') reason_ = sequence_.reason();
  return stage_ == Stage::kSafe ? ControlStatus::kSafeStand : ControlStatus::kRunning;
}

ControlStatus PronkMode::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  const double dt = std::max(0.0, in.t_s - t_last_s_);
  t_last_s_ = in.t_s;
  if (Repositioning() || (stage_ == Stage::kSafe && !legged_->active())) return UpdateReposition(in, out);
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
      bool down = true;
      for (int i = 0; i < kNumLimbs; ++i) down = down && in.contacts->contact[i];
      if (rest && down && in.t_s - t_stage_s_ >= config_.settle_s) {
        // Back to omni's stance, one foot at a time.
        legged_->Deactivate();
        ground_ = context_.support && !context_.support->empty() ? context_.support->Latest().ground
                                                                : GroundPlaneEstimate{};
        sequence_.Exit(in, omni_);
        stage_ = Stage::kExit;
        t_stage_s_ = in.t_s;
        return UpdateReposition(in, out);
      }
      break;
    }
    default:
      break;
  }
  Ramp(*target, dt);
  ControlInput inner = in;
  inner.command.velocity = ramped_;
  const ControlStatus status = legged_->Update(inner, out);
  if (status == ControlStatus::kSafeStand && stage_ != Stage::kSafe) {
    stage_ = Stage::kSafe;
    reason_ = "pronk: the MPC gave up (safe stand)";
    t_stage_s_ = in.t_s;
  }
  // kSafe keeps the robot where it is (the machine keeps a mode's own safe stand).
  return stage_ == Stage::kSafe ? ControlStatus::kSafeStand : status;
}

ModeProgress PronkMode::progress() const {
  ModeProgress p;
  switch (stage_) {
    case Stage::kEnter:
    case Stage::kSettleIn: p.phase = ModePhase::kEntering; break;
    case Stage::kHopping: p.phase = ModePhase::kActive; break;
    case Stage::kReturn:
    case Stage::kStopping:
    case Stage::kSettleOut:
    case Stage::kExit:
    case Stage::kExitRetry: p.phase = ModePhase::kExiting; break;
    case Stage::kDone: p.phase = ModePhase::kDone; break;
    case Stage::kFailed:
    case Stage::kSafe: p.phase = ModePhase::kFailed; break;
  }
  if (p.phase == ModePhase::kFailed) p.reason = reason_;
  if (Repositioning()) p.support_margin_m = sequence_.reposition().support_margin_m();
  return p;
}

void PronkMode::Expect(double t_s, ContactExpectation* out) const {
  if (Repositioning() || (stage_ == Stage::kSafe && !legged_->active())) {
    sequence_.reposition().Expect(t_s, out);
  } else {
    ExpectFromSchedule(schedule_, nullptr, model_.foot_radius_m, t_s, out);
  }
}

const BodyReference& PronkMode::reference() const {
  return Repositioning() || !legged_->active() ? sequence_.reposition().reference() : legged_->reference();
}

}  // namespace alphred
