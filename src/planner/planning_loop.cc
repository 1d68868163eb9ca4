#include "planner/planning_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/config_error.h"
#include "core/so3.h"

namespace alphred {
namespace {

Vec2 Rot(double yaw, const Vec2& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

constexpr int kAdjustedSteps = 2;              // per foot, D (3.24)
constexpr double kReachFraction = 0.9;         // of the leg's length (docs/perception.md)
constexpr double kRestBeforeReplanS = 0.2;     // after a safe stop, before planning again
// Floor of the NLP's foothold weight alpha (D (3.30)): with alpha = 0 on open ground the NLP
// pulls the free feet towards the trot's diagonal (up to 0.15 m inwards), a stance the
// controllers and the legs' reach handle badly; this keeps them near the nominal stance.
constexpr double kMinNlpAlpha = 0.5;
// Inside the final footholds' kinematic boxes D (3.17) by this much, m, when the rest point
// of a plan has to move (plan::FitRestPointToFinalFootholds).
constexpr double kRestPointMargin_m = 0.01;
// Share of the tracking error that goes into the next plan's initial state (PlanNext). All of
// it made the plans chase the PD's looser tracking (controller: pd fell on nlp_obstacle at
// 5.1 s on ground truth); half lets the PD through and keeps the MPC's sweep (docs/planning.md
// "Robustness": 117 of 120 against 116 with all of it).
constexpr double kPlanErrorGain = 0.5;

// Plans start at contact events of the schedule; evaluated exactly there, the schedule's
// phase may land on either side in the last bit. Schedule time rounded to the microsecond
// and 1 ns after it: the foot that touches down then stands, the other has just lifted off.
double EventTime(double t0_s) { return std::round(t0_s * 1e6) * 1e-6 + 1e-9; }

}  // namespace

PlanningLoop::PlanningLoop(const PlanningConfig& config, PlannerKind planner, double duration_s,
                           const RobotModel& params, ModePoseId pose_id, const GaitSchedule& schedule,
                           const PlanTracker& tracker, Mailbox<WorldPlan>& plans)
    : config_(config),
      params_(params),
      kinematics_(params.kinematics()),
      schedule_(schedule),
      tracker_(tracker),
      plans_(plans),
      map_(perception::ElevationMapConfig{}),
      adjuster_(perception::MakeFootholdAdjusterConfig(params), map_.resolution_m()) {
  const ModePose& pose = params.mode_pose(pose_id);
  base_height_m_ = pose.base_height_m;
  foot_radius_m_ = params.foot_radius_m;
  reach_m_ = kReachFraction * perception::LegLengthM(params);
  for (int i = 0; i < kNumLimbs; ++i) {
    v_nominal_B_m_[i] = pose.foot_pos_B_m[i].head<2>();
    hip_B_m_[i] = kinematics_.p_BH(i).head<2>();
  }
  if (planner == PlannerKind::kNlp)
    nlp_ = std::make_unique<plan::FootstepNlpPlanner>();
  else
    qp_ = std::make_unique<plan::ZmpQpPlanner>();
  // One plan per first step of a foot (t_s1 >= one stance or swing), and the restarts.
  const double t_s1_min = std::min(schedule.stance_s(), schedule.swing_s());
  const std::size_t expected = static_cast<std::size_t>(duration_s / t_s1_min) + 4;
  records_.reserve(expected);
  solve_ms_.reserve(expected);
}

PlanningLoop::~PlanningLoop() = default;

Vec2 PlanningLoop::CommandInP(const BodyState& x, const VelocityCommand& cmd) const {
  const double yaw = YawOf(x.q_WB.toRotationMatrix());
  return Rot(yaw - yaw_W_, Vec2(cmd.vx_mps, cmd.vy_mps));
}

void PlanningLoop::Step(double t_s, const BodyState& x, const hal::SensorFrame& sensors,
                        const hal::DepthImage* image, const VelocityCommand& command_B) {
  // The plan due now became current before this step (the behaviour layer advanced the
  // tracker), so the next one is scheduled behind it.
  // A new depth frame: into the map, seen from the estimated pose (docs/perception.md).
  if (image != nullptr && image->t_s >= 0.0 && image->sequence != last_frame_) {
    last_frame_ = image->sequence;
    map_.Update(*image, x);
  }
  if (!have_plan_) {
    if (t_s + 1e-9 >= next_rest_plan_s_) PlanFromRest(t_s, x, sensors, command_B);
    return;
  }
  if (stopping_) {
    // The safe stop ends at the plan's end, at rest; then plan again (or stay).
    if (t_s >= t_start_s_ + plan_.duration_s) {
      stopping_ = false;
      have_plan_ = false;
      next_rest_plan_s_ = config_.restart_after_stop ? t_s + kRestBeforeReplanS
                                                                : std::numeric_limits<double>::infinity();
    }
    return;
  }
  // D 3.4.3.2: while a plan executes, the next one is made, to start at its t_s1.
  if (!next_requested_ && t_s + 1e-9 >= t_start_s_) {
    next_requested_ = true;
    PlanNext(t_s, x, command_B);
  }
}

void PlanningLoop::PlanFromRest(double t_s, const BodyState& x, const hal::SensorFrame& sensors,
                                const VelocityCommand& cmd) {
  const double T = schedule_.period_s();
  const double m = std::max(0.0, std::ceil((t_s + config_.latency_s - schedule_.start_s()) / T - 1e-9));
  const double t_start = schedule_.start_s() + m * T;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  yaw_W_ = YawOf(R_WB);
  const Vec2 origin_W = x.p_WB_m.head<2>();
  plan::GaitPlanSpec spec;
  spec.gait = schedule_.gait();
  spec.roles = params_.roles;
  spec.stance_s = schedule_.stance_s();
  spec.swing_s = schedule_.swing_s();
  spec.t0_s = EventTime(m * T);
  spec.steps_per_foot = kAdjustedSteps;
  // The plan ends half a stance after the last touchdown: the rest point r_nom(T) is then
  // between the last footholds of a trot (r_nom(t_td + T_stance / 2) each) instead of ahead
  // of the earlier pair's, which the kinematic box D (3.17) would not allow at speed.
  spec.settle_s = 0.5 * schedule_.stance_s();
  spec.r0_P_m.setZero();
  spec.v0_P_mps.setZero();
  spec.nominal_origin_P_m.setZero();
  spec.v_cmd_P_mps = CommandInP(x, cmd);
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 p_W = x.p_WB_m + R_WB * kinematics_.FootPosition(i, sensors.q_rad.segment<3>(3 * i));
    spec.p0_P_m[i] << Rot(-yaw_W_, p_W.head<2>() - origin_W), p_W.z();
    spec.v_nominal_P_m[i] = v_nominal_B_m_[i];
  }
  spec.com_height_m = base_height_m_ - foot_radius_m_;   // footholds are foot-sphere centres
  if (!SolveAndSchedule(t_s, spec, origin_W, t_start, nullptr))
    next_rest_plan_s_ = t_start;   // try again from there
}

void PlanningLoop::PlanNext(double t_s, const BodyState& x, const VelocityCommand& cmd) {
  const double t_s1 = plan_.FirstStepsDone_s();
  if (!(t_s1 > 0.0)) return;   // a plan without steps (stand gait) has nothing to stitch to
  // A yaw-rate command turns each plan's frame by the yaw it asks for over t_s1 (beyond D,
  // whose plans keep one heading): the robot turns plan by plan, its heading held at each
  // plan's (LocomotionController), footholds laid out along the turned frame.
  const double dyaw = cmd.yaw_rate_radps * t_s1;
  plan::GaitPlanSpec next;
  plan::NextGaitSpec(spec_, plan_, &next, &warm_, dyaw);
  // N's origin: the current plan's nominal point at t_s1 (NextGaitSpec), in the world.
  const Vec2 origin_W = origin_W_ + Rot(yaw_W_, spec_.nominal_origin_P_m + spec_.v_cmd_P_mps * t_s1);
  const double yaw_current = yaw_W_;
  yaw_W_ = std::remainder(yaw_W_ + dyaw, 2.0 * std::numbers::pi);   // N's heading: SolveAndSchedule works in N
  next.v_cmd_P_mps = CommandInP(x, cmd);
  next.t0_s = EventTime(next.t0_s);
  // Beyond D: the next plan starts from the current plan's state at t_s1 plus part of the
  // robot's tracking error now. From the plan's state alone (D 3.4.3.2) nothing steers an
  // error back: a trot's stance forces have little lateral authority, and a small steady push
  // (the 0.06 m/s^2 of gravity a 6 mrad tilt estimate puts sideways; docs/planning.md) walked
  // the robot off its plans until it fell. With the error in the initial state, each plan's CoM
  // path (and the NLP's free footholds) bring the robot back.
  if (tracker_.active()) {
    const PlanReference r = tracker_.Sample(t_s);
    next.r0_P_m += kPlanErrorGain * Rot(-yaw_W_, (x.p_WB_m - r.p_W_m).head<2>());
    next.v0_P_mps += kPlanErrorGain * Rot(-yaw_W_, (x.v_WB_mps - r.v_W_mps).head<2>());
  }
  if (!SolveAndSchedule(t_s, next, origin_W, t_start_s_ + t_s1, nlp_ ? &warm_ : nullptr)) {
    yaw_W_ = yaw_current;   // the current plan (its frame) runs on into its safe stop
    stopping_ = true;
    ++stats_.safe_stops;
  }
}

bool PlanningLoop::SolveAndSchedule(double t_s, const plan::GaitPlanSpec& spec_in, const Vec2& origin_W,
                                    double t_start_s, const plan::ComPlan* warm) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  records_.emplace_back();
  PlanRecord& rec = records_.back();
  rec.index = stats_.plans++;
  rec.t_request_s = t_s;
  rec.t_start_s = t_start_s;
  rec.origin_W_m << origin_W, 0.0;
  rec.yaw_W_rad = yaw_W_;
  auto to_W = [&](const Vec2& p_P) { return Vec2(Rot(yaw_W_, p_P) + origin_W); };
  auto to_P = [&](const Vec2& p_W) { return Vec2(Rot(-yaw_W_, p_W - origin_W)); };

  plan::GaitPlanSpec spec = spec_in;
  plan::PlanProblem pb;
  bool ok = true;
  try {
    pb = plan::MakeGaitPlanProblem(spec);
  } catch (const ConfigError&) {
    ok = false;
    rec.status = "bad problem";
  }
  plan::PlanResult result;
  if (ok) {
    // Vision (D 3.4.2): each nominal foothold moved to safe ground and scored.
    const bool vision = last_frame_ > 0;
    for (int f = 0; f < kNumLimbs; ++f) {
      plan::FootSchedule& foot = pb.feet[f];
      for (int i = 0; i < std::min(kAdjustedSteps, foot.num_steps); ++i) {
        plan::PlannedStep& step = foot.steps[i];
        const double z_from = i == 0 ? foot.p0_P_m.z() : foot.steps[i - 1].p_P_m.z();
        const Vec2 nominal_W = to_W(step.p_P_m.head<2>());
        Vec3 p_W(nominal_W.x(), nominal_W.y(), z_from);
        double alpha = vision ? 1.0 : 0.0;   // no camera: flat ground assumed, anywhere is fine
        if (vision) {
          perception::FootholdRequest req;
          req.p_nominal_W_m = p_W;
          const Vec2 r_nom_P = spec.nominal_origin_P_m + spec.v_cmd_P_mps * step.touchdown_s;
          req.p_hip_W_m << to_W(r_nom_P + hip_B_m_[f]), z_from + base_height_m_ - foot_radius_m_;
          req.reach_m = reach_m_;
          req.z_liftoff_W_m = z_from;
          const perception::FootholdResult r = adjuster_.Adjust(map_, req);
          if (r.status == perception::FootholdStatus::kKept || r.status == perception::FootholdStatus::kMoved) {
            p_W = r.p_W_m;
            alpha = r.alpha;
          } else if (r.status == perception::FootholdStatus::kNoSafeCell) {
            // Nothing safe in reach (the unseen floor behind an edge, say): the foot steps in
            // place rather than onto ground nobody has seen; a later plan, made closer, sees it.
            // (kUnseen, ground not seen yet with no step near: the nominal, level.)
            const Vec3& from_P = i == 0 ? foot.p0_P_m : foot.steps[i - 1].p_P_m;
            p_W << to_W(from_P.head<2>()), from_P.z();
          }
        }
        step.p_P_m << to_P(p_W.head<2>()), p_W.z();
        // ZMP QP: every foothold fixed. NLP: the first step free at the cost w(alpha), the
        // second pinned to its target (D 3.4).
        step.alpha = nlp_ && i == 0 ? std::max(kMinNlpAlpha, alpha) : 1.0;
        rec.nominal_W_m[f][i] << nominal_W, z_from;
        rec.adjusted_W_m[f][i] = p_W;
        rec.alpha[f][i] = alpha;
      }
    }
    // A foothold the vision held back (at an edge) can leave the nominal rest point out of
    // its reach: end the plan where the final stance can hold the CoM.
    plan::FitRestPointToFinalFootholds(&pb, kRestPointMargin_m);
    if (problem_sink_) {
      problem_sink_->emplace_back();
      problem_sink_->back().problem = pb;
      problem_sink_->back().has_warm = warm != nullptr;
      if (warm) problem_sink_->back().warm = *warm;
    }
    result = nlp_ ? nlp_->Solve(pb, warm, &solved_) : qp_->Solve(pb, &solved_);
    if (rec.index == config_.fail_plan) result.status = plan::PlanStatus::kSolverFailure;
    ok = result.status == plan::PlanStatus::kSolved;
    rec.status = rec.index == config_.fail_plan ? "forced failure (planning.fail_plan)"
                                                           : plan::ToString(result.status);
  }
  const double wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - wall0).count();
  const double compute_s =
      config_.timing == PlanTiming::kFixed ? config_.latency_s : 1e-3 * wall_ms;
  rec.solve_ms = wall_ms;
  rec.iterations = result.iterations;
  rec.t_ready_s = t_s + compute_s;
  solve_ms_.push_back(wall_ms);
  const bool late = ok && rec.t_ready_s > t_start_s + 1e-9;
  if (!ok) ++stats_.plans_failed;
  if (late) {
    ++stats_.plans_late;
    rec.status = "late";
  }
  rec.used = ok && !late;
  rec.plan = ok ? solved_ : plan::ComPlan{};
  // The map around the robot as the planner saw it (for the plots).
  for (int iy = map_.origin_y(); iy < map_.origin_y() + map_.size_cells(); ++iy) {
    for (int ix = map_.origin_x(); ix < map_.origin_x() + map_.size_cells(); ++ix) {
      if (!map_.Known(ix, iy)) continue;
      const perception::MapCell& c = map_.Cell(ix, iy);
      const Vec2 xy = map_.CellCentre(ix, iy);
      rec.map.push_back({static_cast<float>(xy.x()), static_cast<float>(xy.y()), c.height_m,
                         std::sqrt(c.variance_m2)});
    }
  }
  if (!rec.used) return false;
  WorldPlan& handover = plans_.Loan();
  handover.plan = solved_;
  handover.origin_W_m = origin_W;
  handover.yaw_W_rad = yaw_W_;
  handover.t_start_s = t_start_s;
  handover.index = rec.index;
  plans_.Publish(t_s);
  spec_ = spec;
  plan_ = solved_;
  origin_W_ = origin_W;
  t_start_s_ = t_start_s;
  have_plan_ = true;
  next_requested_ = false;
  return true;
}

}  // namespace alphred
