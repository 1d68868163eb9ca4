#include "behavior/manip_approach.h"

#include <cmath>
#include <numbers>

namespace alphred {

namespace {
constexpr double kPi = std::numbers::pi;

bool Legged(MachineState s) { return s == MachineState::kOmni || s == MachineState::kDynamic; }
}  // namespace

const char* ToString(ManipApproach::Phase p) {
  switch (p) {
    case ManipApproach::Phase::kIdle: return "idle";
    case ManipApproach::Phase::kTrot: return "trot";
    case ManipApproach::Phase::kStop: return "stop";
    case ManipApproach::Phase::kLieDown: return "lie_down";
    case ManipApproach::Phase::kDone: return "done";
    case ManipApproach::Phase::kFailed: return "failed";
  }
  return "idle";
}

ManipApproach::ManipApproach(const RobotModel& model, const ManipApproachConfig& config)
    : model_(model), config_(config), study_(task::BellyGraspStudy(model)) {}

bool ManipApproach::Start(const ControlInput& in, const TaskRequest& r, const MachineView& m, const char** why) {
  result_ = ApproachResult{};
  phase_ = Phase::kIdle;
  reason_ = "";
  const ManipulationTools* tools = model_.tools();
  if (tools == nullptr || tools->faced_limb < 0) {
    *why = "the robot has no manipulation tools (robot.yaml extras)";
    return false;
  }
  if (!Legged(m.state) || m.in_transition) {
    *why = "the approach starts standing in the legged mode (omni or dynamic), not in a transition";
    return false;
  }
  const task::GraspChoice grasp = task::ChooseBellyGrasp(model_, r.package_size_m, study_);
  if (grasp.check.verdict != task::GraspVerdict::kGraspable) {
    *why = grasp.check.reason;
    return false;
  }
  const BodyState& x = *in.state;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  const double a_f = model_.limbs[tools->faced_limb].limb_angle_rad;
  // The pads' faces normal to u's normal y = z x u: the clamped faces' normal (the box's y as
  // given, its x turned) along B's a_f + pi/2, so psi_sit = psi_K + (turned ? 0 : pi/2) - (a_f + pi/2).
  box_normal_yaw_rad_ = r.package_yaw_rad + (grasp.turned ? 0.0 : 0.5 * kPi);
  const double psi_raw = box_normal_yaw_rad_ - a_f - 0.5 * kPi;
  const double psi_sit = yaw + std::remainder(psi_raw - yaw, kPi);   // the faces are two: mod pi
  const double d = grasp.check.front_d_max_m - config_.window_inset_m;
  box_W_m_ = r.point_W_m;
  const double ca = std::cos(psi_sit + a_f), sa = std::sin(psi_sit + a_f);
  const Vec3 p_sit(r.point_W_m.x() - d * ca, r.point_W_m.y() - d * sa, 0.0);
  const double psi_stand = psi_sit - config_.sit_yaw_rad;
  const double c = std::cos(psi_stand), s = std::sin(psi_stand);
  const Vec3& dp = config_.sit_shift_B_m;
  result_.p_stand_W_m = Vec3(p_sit.x() - (c * dp.x() - s * dp.y()), p_sit.y() - (s * dp.x() + c * dp.y()), 0.0);
  result_.yaw_stand_rad = psi_stand;
  result_.distance_m = d;
  if (!result_.p_stand_W_m.allFinite() || !std::isfinite(psi_stand)) {
    *why = "the approach's target pose is not finite (the state estimate or the package's pose)";
    return false;
  }
  t_start_s_ = t_phase_s_ = in.t_s;
  gait_asked_ = false;
  phase_ = Phase::kTrot;
  reason_ = "trotting to the pose that faces the box";
  return true;
}

void ManipApproach::Fail(const char* why) {
  phase_ = Phase::kFailed;
  reason_ = why;
}

Vec3 ManipApproach::PlacementError(const BodyState& x) const {
  // As the desk places the box (manip_task_desk.cc Take): c_B = R_WB^T (c_W - p_WB), along u,
  // across u (y = z x u), and the faces' normal's yaw off y.
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  const Vec3 c_B = R_WB.transpose() * (box_W_m_ - x.p_WB_m);
  const double a = model_.limbs[model_.tools()->faced_limb].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0), y = Vec3::UnitZ().cross(u);
  const double body_yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  // Signed, mod pi: the normal's yaw from y's.
  const double off = std::remainder(box_normal_yaw_rad_ - body_yaw - (a + 0.5 * kPi), kPi);
  return Vec3(c_B.dot(u) - result_.distance_m, c_B.dot(y), off);
}

ManipApproach::Phase ManipApproach::Step(const ControlInput& in, const MachineView& m, ControlCommand* command) {
  if (phase_ == Phase::kIdle || phase_ == Phase::kDone || phase_ == Phase::kFailed) return phase_;
  const BodyState& x = *in.state;
  const PointLoopError e = PointLoopErrorOf(x, result_.p_stand_W_m, Vec3::Zero());
  const double yaw_error = std::remainder(result_.yaw_stand_rad - e.yaw_rad, 2.0 * kPi);
  command->velocity = VelocityCommand{};
  if (!std::isfinite(e.dist_m) || !std::isfinite(yaw_error)) {   // never a non-finite command
    Fail("the state estimate is not finite");
    return phase_;
  }
  if (phase_ != Phase::kLieDown && !Legged(m.state)) {
    Fail("the robot left the legged mode during the approach");
    return phase_;
  }
  const double t = in.t_s - t_phase_s_;
  switch (phase_) {
    case Phase::kTrot: {
      if (in.t_s - t_start_s_ > config_.timeout_s) {
        Fail("the pose that faces the box was not reached within the approach's timeout");
        break;
      }
      if (m.gait == GaitType::kStand) {
        if (!gait_asked_) {   // the trot, once per attempt (the machine restarts the schedule)
          command->gait = GaitRequest{true, GaitType::kTrot, config_.stance_s, config_.swing_s};
          gait_asked_ = true;
        }
        break;
      }
      if (m.in_transition) break;
      if (e.dist_m < config_.arrive_tol_m && std::abs(yaw_error) < config_.arrive_yaw_tol_rad) {
        command->gait = GaitRequest{true, GaitType::kStand, config_.stance_s, config_.swing_s};
        phase_ = Phase::kStop;
        t_phase_s_ = in.t_s;
        reason_ = "stopping at the pose that faces the box";
        break;
      }
      command->velocity = PointLoopCommand(e, result_.yaw_stand_rad, config_.loop);
      break;
    }
    case Phase::kStop: {
      if (m.gait != GaitType::kStand || t < config_.settle_s) break;
      ++result_.tries;
      result_.stop_error = Vec3(-e.e_W_m.x(), -e.e_W_m.y(), -yaw_error);
      if (e.dist_m <= config_.accept_tol_m && std::abs(yaw_error) <= config_.accept_yaw_tol_rad) {
        command->mode = ModeRequest{true, LocomotionMode::kCaster};
        phase_ = Phase::kLieDown;
        t_phase_s_ = in.t_s;
        t_lying_s_ = -1.0;
        reason_ = "lying down facing the box";
      } else if (result_.tries >= config_.max_tries) {
        Fail("the trot stopped off the pose that faces the box by more than its tolerance at every try");
      } else {
        phase_ = Phase::kTrot;
        t_phase_s_ = in.t_s;
        gait_asked_ = false;
        reason_ = "trotting to the pose that faces the box again (the stop drifted)";
      }
      break;
    }
    case Phase::kLieDown: {
      if (m.state == MachineState::kCaster && !m.in_transition) {
        if (t_lying_s_ < 0.0) t_lying_s_ = in.t_s;
        if (in.t_s - t_lying_s_ >= config_.lie_settle_s) {
          result_.placement_error = PlacementError(x);
          result_.lying = true;
          phase_ = Phase::kDone;
          reason_ = "faced the box and lay down on the casters in front of it";
        }
      } else if (t > config_.lie_down_timeout_s) {
        Fail("the lie-down on the casters did not complete (the caster mode was refused or failed)");
      }
      break;
    }
    default: break;
  }
  return phase_;
}

}  // namespace alphred
