#include "behavior/tripod_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/ramp.h"
#include "core/so3.h"

namespace alphred {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool IsTripodTask(TaskKind k) { return k == TaskKind::kPress || k == TaskKind::kStrike; }

TripodPlacementConfig WithComMargin(TripodPlacementConfig c, double min_margin_m) {
  c.min_com_margin_m = min_margin_m;   // the turned pose passes CanEnter's test of the model pose
  return c;
}

}  // namespace

const char* ToString(TripodTaskStage s) {
  switch (s) {
    case TripodTaskStage::kIdle: return "idle";
    case TripodTaskStage::kReach: return "reach";
    case TripodTaskStage::kSeek: return "seek";
    case TripodTaskStage::kRamp: return "ramp";
    case TripodTaskStage::kPress: return "press";
    case TripodTaskStage::kRelease: return "release";
    case TripodTaskStage::kRetract: return "retract";
    case TripodTaskStage::kWindup: return "windup";
    case TripodTaskStage::kStrike: return "strike";
    case TripodTaskStage::kRecoil: return "recoil";
    case TripodTaskStage::kReturn: return "return";
  }
  return "idle";
}

TripodMode::TripodMode(const RobotModel& model, const TripodConfig& config, const KnownTerrain& terrain)
    : model_(model),
      kin_(model.kinematics()),
      config_(config),
      pose_(model.mode_pose(ModePoseId::kTripod)),
      placed_(pose_),
      scratch_(pose_),
      terrain_(terrain),
      placement_(model, WithComMargin(config.placement, config.min_margin_m)),
      placement_result_{},
      omni_(model.mode_pose(ModePoseId::kOmni)),
      com_(model),
      qp_(config.forces),
      free_(model),
      dynamics_(model),
      sequence_(model, config.reposition) {
  for (int i = 0; i < kNumLimbs; ++i)
    if (!pose_.stance[i]) free_limb_ = i;
  int n_stance = 0;
  for (bool st : pose_.stance) n_stance += st ? 1 : 0;
  ALPHRED_CHECK(n_stance == 3 && free_limb_ >= 0, "the tripod pose must stand on three feet");
  placement_result_.pose_B_m = pose_.foot_pos_B_m;
  inertia_B_ = model.nominal_inertia_kgm2.asDiagonal();
}

bool TripodMode::CanEnter(const ControlInput& in, const char** why) const {
  const BodyState& x = *in.state;
  const Vec3 rpy = RollPitchYaw(x.q_WB.toRotationMatrix());
  if (std::abs(rpy.x()) > 0.1 || std::abs(rpy.y()) > 0.1) {
    *why = "body not level (|roll| or |pitch| above 0.1 rad)";
    return false;
  }
  // The triangle must hold the CoM where the pose puts it: every stance foot of the pose
  // reachable from the body, the pose's CoM inside its triangle.
  JointVector q = JointVector::Zero();
  SupportPoints tri;
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 qi;
    if (kin_.InverseKinematics(i, pose_.foot_pos_B_m[i], &qi) != IkStatus::kOk) {
      *why = "the tripod pose is out of the legs' reach";
      return false;
    }
    q.segment<3>(3 * i) = qi;
    if (pose_.stance[i]) tri.Add(pose_.foot_pos_B_m[i].head<2>());
  }
  if (SupportMargin(tri, com_.InBody(q).head<2>()) <= config_.min_margin_m) {
    *why = "the tripod pose's CoM lies outside its triangle";
    return false;
  }
  if (!terrain_.empty()) {
    if (!placement_.Place(in, pose_, sequence_.reposition(), terrain_, &scratch_).ok) {
      *why = "the tripod pose's legs cannot keep clear of the known terrain (turned up to max_turn_rad either way)";
      return false;
    }
  }
  *why = "";
  return true;
}

void TripodMode::Activate(const ControlInput& in) {
  active_ = true;
  current_ = -1;
  next_queued_ = record_count_;   // tasks of an earlier visit are settled
  exit_requested_ = false;
  reason_ = "";
  stage_ = TripodTaskStage::kIdle;
  force_cmd_n_ = 0.0;
  ground_ = context_.support && !context_.support->empty() ? context_.support->Latest().ground : GroundPlaneEstimate{};
  placement_result_ = placement_.Place(in, pose_, sequence_.reposition(), terrain_, &placed_);
  sequence_.Enter(in, placed_, omni_);
  stage_main_ = Stage::kEnter;
}

void TripodMode::ActivateInMode(const ControlInput& in) {
  active_ = true;
  current_ = -1;
  next_queued_ = record_count_;
  exit_requested_ = false;
  reason_ = "";
  placed_.foot_pos_B_m = pose_.foot_pos_B_m;   // the start pose is the model's
  placement_result_ = TripodPlacementResult{};
  placement_result_.pose_B_m = pose_.foot_pos_B_m;
  BeginHold(in);
}

bool TripodMode::Repositioning() const {
  return stage_main_ == Stage::kEnter || stage_main_ == Stage::kReturn || stage_main_ == Stage::kExit ||
         stage_main_ == Stage::kExitRetry || stage_main_ == Stage::kSafeRepo || stage_main_ == Stage::kDone ||
         stage_main_ == Stage::kFailed;
}

const BodyReference& TripodMode::reference() const { return Repositioning() ? sequence_.reposition().reference() : reference_; }

void TripodMode::ReportSupport(double t_s, const std::array<bool, kNumLimbs>& stance, const GroundPlaneEstimate& ground) {
  if (context_.support == nullptr) return;
  SupportState& m = context_.support->Loan();
  m.stance_owned = stance;
  m.ground = ground;
  context_.support->Publish(t_s);
}

void TripodMode::RefuseQueued(const char* reason, double t_s) {
  for (int k = next_queued_; k < record_count_; ++k) {
    if (records_[k].status != TaskStatus::kQueued) continue;
    records_[k].status = TaskStatus::kRefused;
    records_[k].reason = reason;
    records_[k].t_end_s = t_s;
  }
  next_queued_ = record_count_;
}

void TripodMode::BeginHold(const ControlInput& in) {
  const BodyState& x = *in.state;
  const Mat3 R = x.q_WB.toRotationMatrix();
  yaw_rad_ = YawOf(R);
  double z_feet = 0.0;
  int n = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    stance_[i] = pose_.stance[i];
    if (!stance_[i]) continue;
    z_feet += pose_.foot_pos_B_m[i].z();
    ++n;
  }
  height_m_ = -z_feet / n;   // the pose's body height above its feet's centres
  stage_main_ = Stage::kHold;
  stage_ = TripodTaskStage::kIdle;
  force_cmd_n_ = 0.0;
  press_limit_n_ = 1e9;
  t_last_s_ = in.t_s;
  // Until the first balance cycle measures it: the entry's last (NaN when starting in mode).
  margin_m_ = sequence_.reposition().support_margin_m();
}

void TripodMode::RequestExit() { exit_requested_ = true; }

ModeProgress TripodMode::progress() const {
  ModeProgress p;
  switch (stage_main_) {
    case Stage::kIdle:
    case Stage::kDone: p.phase = ModePhase::kDone; break;
    case Stage::kEnter: p.phase = ModePhase::kEntering; break;
    case Stage::kHold: p.phase = ModePhase::kActive; break;
    case Stage::kReturn:
    case Stage::kExit:
    case Stage::kExitRetry: p.phase = ModePhase::kExiting; break;
    case Stage::kFailed:
    case Stage::kSafe:
    case Stage::kSafeRepo: p.phase = ModePhase::kFailed; break;
  }
  if (p.phase == ModePhase::kFailed) p.reason = reason_;
  p.support_margin_m = Repositioning() ? sequence_.reposition().support_margin_m() : margin_m_;
  return p;
}

void TripodMode::Reset() {
  active_ = false;
  stage_main_ = Stage::kIdle;
  stage_ = TripodTaskStage::kIdle;
  force_cmd_n_ = 0.0;
}

void TripodMode::Fail(const char* why, double t_s) {
  if (stage_main_ == Stage::kSafe) return;
  stage_main_ = Stage::kSafe;
  if (current_ >= 0) FinishTask(TaskStatus::kFailed, why, t_s);
  RefuseQueued("the tripod failed before the task ran", t_s);
  stage_ = TripodTaskStage::kIdle;
  force_cmd_n_ = 0.0;
  reason_ = why;
  t_stage_s_ = t_s;
}

void TripodMode::TakeTask(const ControlInput& in) {
  const TaskRequest& r = in.command.task;
  if (r.kind == TaskKind::kNone || r.index == last_request_index_) return;
  last_request_index_ = r.index;
  if (record_count_ >= kMaxTaskRecords) return;   // the record is full: further tasks are not kept
  TaskRecord& rec = records_[record_count_];
  requests_[record_count_] = r;
  ++record_count_;
  rec = TaskRecord{};
  rec.index = r.index;
  rec.kind = r.kind;
  rec.t_request_s = in.t_s;
  rec.t_start_s = in.t_s;
  rec.force_n = r.force_n;
  rec.speed_mps = r.speed_mps;
  if (!IsTripodTask(r.kind)) {
    rec.status = TaskStatus::kRefused;
    rec.reason = "not a tripod task (press | strike)";
    rec.t_end_s = in.t_s;
  } else if (r.limb != free_limb_) {
    rec.status = TaskStatus::kRefused;
    rec.reason = "the limb is a stance limb of the tripod, not its free limb";
    rec.t_end_s = in.t_s;
  }
}

void TripodMode::StartNextTask(double t_s) {
  while (next_queued_ < record_count_ && records_[next_queued_].status != TaskStatus::kQueued) ++next_queued_;
  if (next_queued_ >= record_count_) return;
  current_ = next_queued_++;
  TaskRecord& rec = records_[current_];
  const TaskRequest& r = requests_[current_];
  rec.status = TaskStatus::kRunning;
  rec.t_start_s = t_s;
  abort_reason_ = nullptr;
  point_W_ = r.point_W_m;
  dir_W_ = r.direction_W;
  stage_ = r.kind == TaskKind::kPress ? TripodTaskStage::kReach : TripodTaskStage::kWindup;
  t_stage_s_ = t_s;
  move_T_s_ = -1.0;   // the move starts on the next cycle, from where the foot is then
}

void TripodMode::FinishTask(TaskStatus status, const char* reason, double t_s) {
  if (current_ < 0) return;
  records_[current_].status = status;
  records_[current_].reason = reason;
  records_[current_].t_end_s = t_s;
  current_ = -1;
}

void TripodMode::StartMove(const Vec3& from_W, const Vec3& to_W, double t_s) {
  move_from_W_ = from_W;
  move_to_W_ = to_W;
  move_t0_s_ = t_s;
  move_T_s_ = std::max(0.4, 1.5 * (to_W - from_W).norm() / config_.free_move_speed_mps);
}

SwingSample TripodMode::MoveSample(double t_s) const {
  // p = p0 + d (1 - cos(pi s)) / 2, s = (t - t0) / T.
  SwingSample out;
  const double s = std::clamp((t_s - move_t0_s_) / move_T_s_, 0.0, 1.0);
  const Vec3 d = move_to_W_ - move_from_W_;
  out.p_m = move_from_W_ + d * CosineRamp(s);
  if (s > 0.0 && s < 1.0) {
    out.v_mps = d * (0.5 * kPi / move_T_s_ * std::sin(kPi * s));
    out.a_mps2 = d * (0.5 * kPi * kPi / (move_T_s_ * move_T_s_) * std::cos(kPi * s));
  }
  return out;
}

bool TripodMode::TaskTarget(const ControlInput& in, const Vec3& p_WF, const Vec3& free_pose_W, SwingSample* target,
                            bool* force_axis) {
  const double t = in.t_s;
  const bool touching = in.sensors->contact[free_limb_];
  *force_axis = false;
  const TaskRequest* r = current_ >= 0 ? &requests_[current_] : nullptr;
  auto next = [&](TripodTaskStage s) {
    stage_ = s;
    t_stage_s_ = t;
  };
  const bool move_done = move_T_s_ > 0.0 && t - move_t0_s_ >= move_T_s_;
  switch (stage_) {
    case TripodTaskStage::kIdle: return false;
    case TripodTaskStage::kReach:
    case TripodTaskStage::kWindup: {
      if (move_T_s_ < 0.0) {
        // The direction: as asked, else horizontal from the CoM to the point.
        if (!(dir_W_.squaredNorm() > 1e-12)) dir_W_ = Vec3(point_W_.x() - p_WF.x(), point_W_.y() - p_WF.y(), 0.0);
        if (!(dir_W_.squaredNorm() > 1e-12)) dir_W_ = Vec3::UnitX();
        dir_W_.normalize();
        // The point is on the surface: the foot-sphere centre stops a radius before it.
        point_W_ = requests_[current_].point_W_m - model_.foot_radius_m * dir_W_;
        const double back = stage_ == TripodTaskStage::kReach ? config_.standoff_m : config_.windup_m;
        StartMove(p_WF, point_W_ - back * dir_W_, t);
      }
      *target = MoveSample(t);
      // The strike waits 0.2 s at the wind-up point for the limb to settle.
      const double settle = stage_ == TripodTaskStage::kWindup ? 0.2 : 0.0;
      if (t - move_t0_s_ >= move_T_s_ + settle) {
        seek_s0_ = stage_ == TripodTaskStage::kReach ? -config_.standoff_m : -config_.windup_m;
        next(stage_ == TripodTaskStage::kReach ? TripodTaskStage::kSeek : TripodTaskStage::kStrike);
      }
      return true;
    }
    case TripodTaskStage::kSeek:
    case TripodTaskStage::kStrike: {
      const double tau = t - t_stage_s_;
      double s = 0.0, v = 0.0, a = 0.0;
      if (stage_ == TripodTaskStage::kSeek) {
        v = config_.approach_speed_mps;
        s = seek_s0_ + v * tau;
      } else {
        // Accelerate to v_ref over 60 % of the wind-up, then hold v_ref through the plate.
        const double v_ref = config_.strike_overspeed * r->speed_mps;
        const double acc = v_ref * v_ref / (1.2 * config_.windup_m);
        const double t_acc = v_ref / acc;
        if (tau < t_acc) {
          a = acc;
          v = acc * tau;
          s = seek_s0_ + 0.5 * acc * tau * tau;
        } else {
          v = v_ref;
          s = seek_s0_ + 0.5 * acc * t_acc * t_acc + v_ref * (tau - t_acc);
        }
      }
      target->p_m = point_W_ + s * dir_W_;
      target->v_mps = v * dir_W_;
      target->a_mps2 = a * dir_W_;
      const double lag = (target->p_m - p_WF).dot(dir_W_);
      const double lag_limit = stage_ == TripodTaskStage::kSeek ? config_.blocked_lag_m : 3.0 * config_.blocked_lag_m;
      if (touching || (s > 0.0 && lag > lag_limit)) {
        contact_W_ = p_WF;
        records_[current_].t_contact_s = t;
        if (stage_ == TripodTaskStage::kSeek) {
          next(TripodTaskStage::kRamp);
        } else {
          next(TripodTaskStage::kRecoil);
        }
        target->p_m = p_WF;
        target->v_mps.setZero();
        target->a_mps2.setZero();
      } else if (s > config_.search_m) {
        FinishTask(TaskStatus::kFailed, "no surface within search_m past the point", t);
        StartMove(p_WF, free_pose_W, t);
        next(TripodTaskStage::kReturn);
      }
      return true;
    }
    case TripodTaskStage::kRamp:
    case TripodTaskStage::kPress:
    case TripodTaskStage::kRelease: {
      const double tau = t - t_stage_s_;
      const double F = r->force_n;
      if (stage_ == TripodTaskStage::kRamp) {
        force_cmd_n_ = F * CosineRamp(tau / config_.force_ramp_s);
        if (tau >= config_.force_ramp_s) {
          records_[current_].t_hold_start_s = t;
          next(TripodTaskStage::kPress);
        }
      } else if (stage_ == TripodTaskStage::kPress) {
        force_cmd_n_ = F;
        if (tau >= r->duration_s) {
          release_from_n_ = F;
          next(TripodTaskStage::kRelease);
        }
      } else {
        force_cmd_n_ = release_from_n_ * (1.0 - CosineRamp(tau / config_.force_ramp_s));
        if (tau >= config_.force_ramp_s) {
          force_cmd_n_ = 0.0;
          StartMove(p_WF, contact_W_ - config_.standoff_m * dir_W_, t);
          next(TripodTaskStage::kRetract);
        }
      }
      target->p_m = contact_W_;
      target->v_mps.setZero();
      target->a_mps2.setZero();
      *force_axis = stage_ != TripodTaskStage::kRetract;
      if (!*force_axis) *target = MoveSample(t);
      return true;
    }
    case TripodTaskStage::kRecoil: {
      target->p_m = contact_W_ - 0.03 * dir_W_;
      target->v_mps.setZero();
      target->a_mps2.setZero();
      if (t - t_stage_s_ >= config_.recoil_s) {
        StartMove(p_WF, free_pose_W, t);
        next(TripodTaskStage::kReturn);
      }
      return true;
    }
    case TripodTaskStage::kRetract: {
      *target = MoveSample(t);
      if (move_done) {
        StartMove(p_WF, free_pose_W, t);
        next(TripodTaskStage::kReturn);
      }
      return true;
    }
    case TripodTaskStage::kReturn: {
      *target = MoveSample(t);
      if (move_done) {
        if (current_ >= 0 && !abort_reason_ && records_[current_].cut_s > config_.max_cut_s)
          abort_reason_ = "the stance's friction could not balance force_n: the press was cut";
        if (current_ >= 0) FinishTask(abort_reason_ ? TaskStatus::kFailed : TaskStatus::kOk, abort_reason_ ? abort_reason_ : "", t);
        abort_reason_ = nullptr;
        next(TripodTaskStage::kIdle);
        return false;
      }
      return true;
    }
  }
  return false;
}

ControlStatus TripodMode::Update(const ControlInput& in, hal::JointCommand& out) {
  if (!active_) return ControlStatus::kInactive;
  TakeTask(in);
  if (stage_main_ == Stage::kHold && exit_requested_ && stage_ == TripodTaskStage::kIdle && current_ < 0) {
    // Leave: the free foot down first, then the feet back to omni's stance (the reposition).
    RefuseQueued("the mode was left before the task ran", in.t_s);
    ground_ = context_.support && !context_.support->empty() ? context_.support->Latest().ground : GroundPlaneEstimate{};
    sequence_.Exit(in, omni_);
    stage_main_ = Stage::kExit;
  }
  if (stage_main_ == Stage::kHold || stage_main_ == Stage::kSafe) return UpdateHold(in, out);
  return UpdateRepositioning(in, out);
}

ControlStatus TripodMode::UpdateRepositioning(const ControlInput& in, hal::JointCommand& out) {
  const RepositionLeg leg = sequence_.Update(in, out);
  ReportSupport(in.t_s, sequence_.reposition().stance(), ground_);
  switch (leg) {
    case RepositionLeg::kEntered: BeginHold(in); break;   // the free limb is up where the pose holds it
    case RepositionLeg::kReturn: stage_main_ = Stage::kReturn; break;
    case RepositionLeg::kExitRetry: stage_main_ = Stage::kExitRetry; break;
    case RepositionLeg::kReturned: stage_main_ = Stage::kFailed; break;   // in omni's stance, says why
    case RepositionLeg::kExited: stage_main_ = Stage::kDone; break;
    case RepositionLeg::kSafe: stage_main_ = Stage::kSafeRepo; break;
    case RepositionLeg::kIdle:
    case RepositionLeg::kEnter:
    case RepositionLeg::kExit: break;
  }
  if (*sequence_.reason() != '\0') reason_ = sequence_.reason();
  if (stage_main_ == Stage::kSafeRepo) {
    RefuseQueued("the tripod failed before the task ran", in.t_s);
    return ControlStatus::kSafeStand;
  }
  return ControlStatus::kRunning;
}

ControlStatus TripodMode::UpdateHold(const ControlInput& in, hal::JointCommand& out) {
  const double t = in.t_s;
  const hal::SensorFrame& s = *in.sensors;
  const BodyState& x = *in.state;
  const Mat3 R = x.q_WB.toRotationMatrix();
  const Vec3 g_B = GravityInBody(R);
  const double m = model_.total_mass_kg;

  if (stage_main_ == Stage::kHold && stage_ == TripodTaskStage::kIdle && current_ < 0 && !exit_requested_)
    StartNextTask(t);

  // Where everything is, from the estimate and the leg kinematics.
  const Vec3 p_WC = x.p_WB_m + R * com_.InBody(s.q_rad);
  LimbArray3 p_WF{};
  for (int i = 0; i < kNumLimbs; ++i) p_WF[i] = x.p_WB_m + R * kin_.FootPosition(i, s.q_rad.segment<3>(3 * i));
  const Vec3 free_pose_W = x.p_WB_m + R * placement_result_.pose_B_m[free_limb_];

  // Safe stand: the free foot goes straight down; once its switch closes it stands too.
  if (stage_main_ == Stage::kSafe && !stance_[free_limb_] && s.contact[free_limb_]) stance_[free_limb_] = true;

  // Checks (the tripod upright, the CoM over its support).
  const Vec3 rpy = RollPitchYaw(R);
  SupportPoints support;
  Vec3 centroid = Vec3::Zero();
  int n_stance = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!stance_[i]) continue;
    support.Add(p_WF[i].head<2>());
    centroid += p_WF[i];
    ++n_stance;
  }
  centroid /= n_stance;
  margin_m_ = SupportMargin(support, p_WC.head<2>());
  if (stage_main_ == Stage::kHold) {
    if (std::abs(rpy.x()) > config_.max_tilt_rad || std::abs(rpy.y()) > config_.max_tilt_rad)
      Fail("the tripod tilted beyond max_tilt_rad", t);
    else if (margin_m_ < config_.min_margin_m)
      Fail("the CoM left the tripod's triangle", t);
  }
  // Leaving with a task running: it is cut short (the force ramps down, the limb returns).
  if (stage_main_ == Stage::kHold && exit_requested_ && current_ >= 0 && !abort_reason_) {
    abort_reason_ = "the mode was left";
    if (stage_ == TripodTaskStage::kRamp || stage_ == TripodTaskStage::kPress) {
      release_from_n_ = force_cmd_n_;
      stage_ = TripodTaskStage::kRelease;
      t_stage_s_ = t;
    } else if (stage_ != TripodTaskStage::kRelease && stage_ != TripodTaskStage::kRetract &&
               stage_ != TripodTaskStage::kReturn) {
      StartMove(p_WF[free_limb_], free_pose_W, t);
      stage_ = TripodTaskStage::kReturn;
      t_stage_s_ = t;
    }
  }

  // A press the stance cannot hold is released.
  const double com_error_m = (centroid.head<2>() - p_WC.head<2>()).norm();
  if (stage_main_ == Stage::kHold && com_error_m > config_.max_com_error_m &&
      (stage_ == TripodTaskStage::kRamp || stage_ == TripodTaskStage::kPress)) {
    records_[current_].reason = "the stance could not hold the reaction (CoM pushed off the triangle)";
    abort_reason_ = records_[current_].reason;
    stage_ = TripodTaskStage::kRelease;
    t_stage_s_ = t;
    release_from_n_ = force_cmd_n_;
  }

  // The free limb's target.
  FreeLimbTarget free_target;
  bool force_axis = false;
  SwingSample target_W;
  bool world_target = false;
  if (stage_main_ == Stage::kHold) {
    world_target = TaskTarget(in, p_WF[free_limb_], free_pose_W, &target_W, &force_axis);
  } else if (stage_main_ == Stage::kSafe && !stance_[free_limb_]) {
    // Straight down at 0.15 m/s from where the foot was when the mode failed.
    // 2 cm below where the foot is: it descends until the ground stops it.
    world_target = true;
    target_W.p_m = p_WF[free_limb_] - Vec3(0.0, 0.0, 0.02);
  }
  if (!force_axis) force_cmd_n_ = 0.0;
  if (world_target) {
    free_target.position = FootTargetInBody(target_W, x.p_WB_m, R, x.v_WB_mps, x.w_B_radps);
  } else {
    free_target.position.p_m = placement_result_.pose_B_m[free_limb_];
  }
  free_target.force_axis = force_axis;
  free_target.n_B = R.transpose() * dir_W_;
  free_target.force_n = force_cmd_n_;

  // Balance: the wrench on the robot about its CoM that the stance feet must supply.
  const Vec3 c_des(centroid.x(), centroid.y(), 0.0);
  const double z_des = centroid.z() + height_m_;
  Vec3 a_des;
  a_des.x() = config_.kp_com_ps2.x() * (c_des.x() - p_WC.x()) - config_.kd_com_ps.x() * x.v_WB_mps.x();
  a_des.y() = config_.kp_com_ps2.y() * (c_des.y() - p_WC.y()) - config_.kd_com_ps.y() * x.v_WB_mps.y();
  a_des.z() = config_.kp_com_ps2.z() * (z_des - x.p_WB_m.z()) - config_.kd_com_ps.z() * x.v_WB_mps.z();
  const double a_xy = a_des.head<2>().norm();
  if (a_xy > config_.max_accel_xy_mps2) a_des.head<2>() *= config_.max_accel_xy_mps2 / a_xy;
  // The press as far as the stance balanced it last cycle.
  const double dt = std::clamp(t - t_last_s_, 0.0, 0.01);
  t_last_s_ = t;
  press_limit_n_ = std::min(1e9, press_limit_n_ + config_.cut_recovery_nps * dt);
  if (force_axis) {
    if (force_cmd_n_ > press_limit_n_) force_cmd_n_ = std::max(0.0, press_limit_n_);
    if (stage_ == TripodTaskStage::kPress && current_ >= 0 && force_cmd_n_ < 0.9 * requests_[current_].force_n)
      records_[current_].cut_s += dt;
    free_target.force_n = force_cmd_n_;
  }
  Vec3 F = m * (a_des + Vec3(0.0, 0.0, kGravity));
  const Mat3 R_des = RotationFromRollPitchYaw(0.0, 0.0, yaw_rad_);
  Vec3 T = R * So3PdTorque(R, x.w_B_radps, R_des, Vec3::Zero(), config_.kp_attitude_ps2 * inertia_B_,
                           config_.kd_attitude_ps * inertia_B_);
  if (force_axis && !stance_[free_limb_]) {
    // The surface pushes the free foot back with -F_cmd dir: a known external force on the robot.
    const Vec3 f_ext = -force_cmd_n_ * dir_W_;
    F -= f_ext;
    T -= (p_WF[free_limb_] - p_WC).cross(f_ext);
  }
  Vec6 w;
  w << F, T;
  std::array<StanceFoot, kNumLimbs> feet{};
  for (int i = 0; i < kNumLimbs; ++i) {
    feet[i].stance = stance_[i];
    feet[i].r_W_m = p_WF[i] - p_WC;
    feet[i].fz_min_n = config_.forces.fz_min_n;
    feet[i].fz_max_n = config_.forces.fz_max_n;
  }
  const StanceForceResult forces = qp_.Solve(feet, w);
  if (force_axis && !stance_[free_limb_]) {
    // What the feet fell short of along the press: the press is cut by it next cycle.
    const double shortfall = -forces.wrench_error.head<3>().dot(dir_W_);
    if (shortfall > 1.0) press_limit_n_ = std::max(0.0, force_cmd_n_ - shortfall - 2.0);
  } else {
    press_limit_n_ = 1e9;
  }

  // Joint torques: stance legs push the ground with -f (tau = -J^T R^T f + G), the free limb
  // runs the hybrid law.
  out.mode = hal::CommandMode::kTorque;
  out.q_des_rad = s.q_rad;
  out.qd_des_radps.setZero();
  out.kp_nm_per_rad.setZero();
  out.kd_nms_per_rad.setZero();
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 q = s.q_rad.segment<3>(3 * i);
    const Vec3 qd = s.qd_radps.segment<3>(3 * i);
    Vec3 tau;
    if (stance_[i]) {
      tau = -kin_.Jacobian(i, q).transpose() * (R.transpose() * forces.f_W_n[i]) +
            dynamics_.Gravity(i, q, g_B, s.wing_rad[i]);
    } else {
      tau = free_.Compute(i, q, qd, free_target, config_.free_gains, g_B).tau_nm;
    }
    if (!tau.allFinite()) tau = dynamics_.Gravity(i, q, g_B);
    if (!tau.allFinite()) tau.setZero();
    out.tau_ff_nm.segment<3>(3 * i) = tau;
    out.wing_des_rad[i] = 0.0;
    reference_.contact[i] = stance_[i];
  }

  reference_.p_WB_m = Vec3(x.p_WB_m.x() + c_des.x() - p_WC.x(), x.p_WB_m.y() + c_des.y() - p_WC.y(), z_des);
  reference_.rpy_rad = Vec3(0.0, 0.0, yaw_rad_);
  reference_.v_WB_mps.setZero();
  reference_.w_B_radps.setZero();
  GroundPlaneEstimate ground;
  ground.z_W_m = centroid.z() - model_.foot_radius_m;
  ground.anchor_xy_W_m = x.p_WB_m.head<2>();
  ReportSupport(t, stance_, ground);
  return stage_main_ == Stage::kSafe ? ControlStatus::kSafeStand : ControlStatus::kRunning;
}

TaskActivity TripodMode::task_activity() const {
  TaskActivity a;
  if (current_ < 0 || stage_ == TripodTaskStage::kIdle) return a;
  const TaskRequest& r = requests_[current_];
  a.task = r.index;
  a.limb = free_limb_;
  a.direction_W = dir_W_;
  a.force_n = r.force_n;
  a.phase = stage_ == TripodTaskStage::kPress                                          ? TaskPhase::kPressHold
            : stage_ == TripodTaskStage::kStrike || stage_ == TripodTaskStage::kRecoil ? TaskPhase::kStrike
                                                                                        : TaskPhase::kMoving;
  return a;
}

void TripodMode::Expect(double t_s, ContactExpectation* out) const {
  if (Repositioning()) {
    sequence_.reposition().Expect(t_s, out);
    return;
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    FootExpectation& f = out->feet[i];
    f.scheduled_stance = stance_[i];
    f.elapsed_s = kInf;
    f.remaining_s = kInf;
    f.ground_from_plan = false;
    f.ground_z_W_m = 0.0;
  }
}

}  // namespace alphred
