// PlanningLoop: the trajectory planner in the loop (planner: zmp_qp | nlp; D 3.4, Fig. 3.5),
// beside the controllers at its own rate in simulated time. Each cycle it fuses a new depth
// frame into the elevation map (with the estimated body pose); when the plan being executed
// starts, it makes the next one:
//   1. the nominal footholds of the next 8 steps, 2 per foot (D (3.24)-(3.25),
//      plan/gait_problem.h), from the user's command and the same gait schedule the
//      controller runs (so liftoff and touchdown times agree);
//   2. the vision adjuster moves them on the map and scores them (D 3.4.2);
//   3. the planner solves: the ZMP QP with the adjusted footholds fixed, or the NLP with each
//      foot's first step free (alpha from the adjuster) and its second pinned (D 3.4);
//   4. stitching (D 3.4.3.2): the plan starts at t_s1 of the current one
//      (ComPlan::FirstStepsDone_s), in a new local frame at the current plan's nominal point
//      there, from the current plan's state there, warm-started from it (NLP).
// Compute time: a plan is used only if it is ready (t_request + compute time, fixed latency
// or measured wall time, PlanningConfig) by its start. A failed or late plan is dropped and
// the robot executes the current plan's safe stop (every plan ends at rest on the nominal
// path; PlanTracker makes every leg stand after its last planned step); once at rest it
// plans again from the measured state (restart_after_stop).
//
// Runs outside the control cycle (it allocates: IPOPT, the records).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "control/control_command.h"
#include "control/plan_tracker.h"
#include "core/mailbox.h"
#include "estimate/body_state.h"
#include "gait/gait_schedule.h"
#include "hal/depth_image.h"
#include "hal/robot_io.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "perception/elevation_map.h"
#include "perception/foothold_adjuster.h"
#include "plan/footstep_nlp.h"
#include "plan/gait_problem.h"
#include "plan/zmp_qp.h"
#include "planner/plan_record.h"
#include "planner/planning_config.h"

namespace alphred {

struct PlanningStats {
  int plans = 0;          // solves attempted
  int plans_failed = 0;   // the solver (or building the problem) failed
  int plans_late = 0;     // solved, but ready after its start time
  int safe_stops = 0;     // executions of a plan's safe stop (after a failed or late plan)
};

// A problem as the loop handed it to its solver, for `alphred bench plan` to replay.
struct RecordedPlanProblem {
  plan::PlanProblem problem;   // footholds vision-adjusted, in the plan frame P
  plan::ComPlan warm;          // the NLP's warm start (the previous plan in this P)
  bool has_warm = false;
};

class PlanningLoop {
 public:
  // `schedule`: the behaviour layer's contact schedule, the one the controllers run (so
  // liftoff and touchdown times agree); `tracker`: the plan being executed, which the
  // behaviour layer advances (before each Step()); new plans are published to `plans`.
  // `pose`: the nominal stance (footholds around the CoM, D (3.17)'s v_j). `planner`: zmp_qp
  // or nlp; `duration_s`: the run's length (the records are reserved for it).
  PlanningLoop(const PlanningConfig& config, PlannerKind planner, double duration_s, const RobotModel& params,
               ModePoseId pose, const GaitSchedule& schedule, const PlanTracker& tracker,
               Mailbox<WorldPlan>& plans);
  ~PlanningLoop();

  // One planning cycle at simulated time t_s. `image` may be nullptr (no camera: nominal
  // footholds on the plane of the current feet, pinned).
  void Step(double t_s, const BodyState& x, const hal::SensorFrame& sensors, const hal::DepthImage* image,
            const VelocityCommand& command_B);

  const PlanningStats& stats() const { return stats_; }
  const std::vector<PlanRecord>& records() const { return records_; }
  const perception::ElevationMap& map() const { return map_; }
  // Wall time of each plan (adjustment + solve), ms, in plan order.
  const std::vector<double>& solve_ms() const { return solve_ms_; }
  // The loop run in another process (runtime/process_planner.h) and this one kept for its
  // records: its stats as it counts them, and each record it made (into records() and
  // solve_ms(), for plans/ and summary.json; allocates, as making the plan did).
  void SetRemoteStats(const PlanningStats& stats) { stats_ = stats; }
  void AddRemoteRecord(PlanRecord record) {
    solve_ms_.push_back(record.solve_ms);
    records_.push_back(std::move(record));
  }
  // From now on, append every solved problem to `sink` (nullptr: stop). Allocates.
  void RecordProblems(std::vector<RecordedPlanProblem>* sink) { problem_sink_ = sink; }

 private:
  // A plan from the robot's measured state, starting at the first gait-period boundary
  // the latency allows (the first plan, and after a safe stop).
  void PlanFromRest(double t_s, const BodyState& x, const hal::SensorFrame& sensors, const VelocityCommand& cmd);
  // The next plan, stitched at t_s1 of the current one.
  void PlanNext(double t_s, const BodyState& x, const VelocityCommand& cmd);
  // Footholds from the vision adjuster into `pb` (in P = origin, yaw), solve, account the
  // time, hand to the tracker. Returns true when the plan will be used.
  bool SolveAndSchedule(double t_s, const plan::GaitPlanSpec& spec, const Vec2& origin_W, double t_start_s,
                        const plan::ComPlan* warm);
  Vec2 CommandInP(const BodyState& x, const VelocityCommand& cmd) const;

  PlanningConfig config_;
  const RobotModel& params_;   // shared, immutable; outlives this
  const LegKinematics& kinematics_;   // the model's
  const GaitSchedule& schedule_;   // the behaviour layer's: its gait, times and phase origin
  double base_height_m_, foot_radius_m_, reach_m_;
  const PlanTracker& tracker_;
  Mailbox<WorldPlan>& plans_;
  perception::ElevationMap map_;
  perception::FootholdAdjuster adjuster_;
  std::unique_ptr<plan::ZmpQpPlanner> qp_;
  std::unique_ptr<plan::FootstepNlpPlanner> nlp_;
  std::array<Vec2, kNumLimbs> v_nominal_B_m_{};
  std::array<Vec2, kNumLimbs> hip_B_m_{};
  long last_frame_ = 0;
  std::vector<RecordedPlanProblem>* problem_sink_ = nullptr;

  // The plan being executed (or scheduled next): its spec and solution in its frame P.
  bool have_plan_ = false;
  bool next_requested_ = false;
  bool stopping_ = false;      // a plan failed: the current one runs to its safe stop
  plan::GaitPlanSpec spec_;
  plan::ComPlan plan_;
  plan::ComPlan warm_;
  plan::ComPlan solved_;
  Vec2 origin_W_ = Vec2::Zero();
  double yaw_W_ = 0.0;
  double t_start_s_ = 0.0;
  double next_rest_plan_s_ = 0.0;

  PlanningStats stats_;
  std::vector<PlanRecord> records_;
  std::vector<double> solve_ms_;
};

}  // namespace alphred
