#include "behavior/dynamic_mode.h"

#include <limits>

#include "behavior/behavior.h"

namespace alphred {
namespace {

// Every foot of `pose` can be lifted with the CoM at the margin inside the other three.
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

}  // namespace

DynamicMode::DynamicMode(const RobotModel& model, std::unique_ptr<Controller> legged, const DynamicModeConfig& config)
    : model_(model),
      config_(config),
      legged_(std::move(legged)),
      sequence_(model, config.reposition),
      omni_(model.mode_pose(ModePoseId::kOmni)),
      dynamic_(model.mode_pose(ModePoseId::kDynamic)),
      feasible_(QuasiStaticFeasible(omni_, config.reposition.margin_m) &&
                QuasiStaticFeasible(dynamic_, config.reposition.margin_m)) {}

void DynamicMode::Configure(const ControllerContext& context) {
  Controller::Configure(context);
  legged_->Configure(context);
}

bool DynamicMode::CanEnter(const ControlInput& /*in*/, const char** why) const {
  if (!feasible_) {
    *why = "a stance's support triangles are too small for the support margin";
    return false;
  }
  return true;
}

void DynamicMode::Activate(const ControlInput& in) {
  ground_ = context_.support && !context_.support->empty() ? context_.support->Latest().ground : GroundPlaneEstimate{};
  sequence_.Enter(in, dynamic_, omni_);
  stage_ = Stage::kEnter;
  exit_requested_ = false;
  reason_ = "";
  active_ = true;
}

void DynamicMode::ActivateInMode(const ControlInput& in) {
  stage_ = Stage::kActive;
  exit_requested_ = false;
  reason_ = "";
  legged_->Activate(in);
  active_ = true;
}

void DynamicMode::RequestExit() {
  exit_requested_ = true;
  if (stage_ == Stage::kActive) {
    stage_ = Stage::kWaitRest;
    rest_since_s_ = -1.0;
  }
}

void DynamicMode::Deactivate() {
  legged_->Deactivate();
  active_ = false;
}

void DynamicMode::Reset() {
  legged_->Reset();
  stage_ = Stage::kDone;
  active_ = false;
}

void DynamicMode::ReportSupport(double t_s) {
  if (context_.support == nullptr) return;
  SupportState& m = context_.support->Loan();
  m.stance_owned = sequence_.reposition().stance();
  m.ground = ground_;
  context_.support->Publish(t_s);
}

ControlStatus DynamicMode::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  if (stage_ == Stage::kActive) return legged_->Update(in, out);
  if (stage_ == Stage::kWaitRest) {
    const ControlStatus status = legged_->Update(in, out);
    bool down = true;
    for (int i = 0; i < kNumLimbs; ++i) down = down && in.contacts->contact[i];
    const bool rest = in.state->v_WB_mps.norm() < config_.rest_speed_mps &&
                      in.state->w_B_radps.norm() < config_.rest_yaw_rate_radps;
    if (!(down && rest)) {
      rest_since_s_ = -1.0;
    } else if (rest_since_s_ < 0.0) {
      rest_since_s_ = in.t_s;
    } else if (in.t_s - rest_since_s_ >= config_.rest_hold_s) {
      legged_->Deactivate();
      ground_ = context_.support && !context_.support->empty() ? context_.support->Latest().ground : GroundPlaneEstimate{};
      sequence_.Exit(in, omni_);
      stage_ = Stage::kExit;
    }
    return status;
  }
  const RepositionLeg leg = sequence_.Update(in, out);
  ReportSupport(in.t_s);
  switch (leg) {
    case RepositionLeg::kEntered:
      stage_ = Stage::kActive;
      legged_->Activate(in);
      if (exit_requested_) RequestExit();
      break;
    case RepositionLeg::kReturn: stage_ = Stage::kReturn; break;
    case RepositionLeg::kExitRetry: stage_ = Stage::kExitRetry; break;
    case RepositionLeg::kReturned: stage_ = Stage::kFailed; break;   // in omni's stance, says why
    case RepositionLeg::kExited: stage_ = Stage::kDone; break;
    case RepositionLeg::kSafe: stage_ = Stage::kSafe; break;
    case RepositionLeg::kIdle:
    case RepositionLeg::kEnter:
    case RepositionLeg::kExit: break;
  }
  reason_ = sequence_.reason();
  return stage_ == Stage::kSafe ? ControlStatus::kSafeStand : ControlStatus::kRunning;
}

ModeProgress DynamicMode::progress() const {
  ModeProgress p;
  switch (stage_) {
    case Stage::kEnter: p.phase = ModePhase::kEntering; break;
    case Stage::kActive: p.phase = ModePhase::kActive; break;
    case Stage::kReturn:
    case Stage::kWaitRest:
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

void DynamicMode::Expect(double t_s, ContactExpectation* out) const {
  if (Repositioning()) {
    sequence_.reposition().Expect(t_s, out);
  } else {
    ExpectFromSchedule(*context_.schedule, nullptr, model_.foot_radius_m, t_s, out);
  }
}

const BodyReference& DynamicMode::reference() const {
  return Repositioning() ? sequence_.reposition().reference() : legged_->reference();
}

}  // namespace alphred
