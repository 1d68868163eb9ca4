// ProcessPlanner: the trajectory planner (planner: zmp_qp | nlp; the planning loop of D 3.4,
// planner/planning_loop.h: footholds, vision adjustment, the ZMP QP or the NLP, stitching and
// the safe stop of D 3.4.3.2) in its own process, over shared memory (ipc/shm_topic.h), in
// lockstep with the HAL loop (`runtime: {processes: true}`, docs/runtime.md), as D 2.3 runs
// its planner. A fork of the built stack, so the child's planning loop and plan tracker start
// in exactly the parent's state; from then on:
//   parent  Stack::StepPlanner advances its own plan tracker and calls Run(): a new depth
//           frame goes first to the topic "planner_image"; the estimate, the sensor frame,
//           the command and the frame's number go to "planner_input" with a sequence number;
//           it waits for "planner_output" with that number. A plan the child published since
//           is on "planner_plan" and goes to the stack's plan inbox with its stamp (from there
//           to the controller, in this process or in its own); a record the child made is on
//           "planner_record" and goes to the parent's PlanningLoop (plans/, summary.json).
//   child   waits for a new input, runs Stack::RunPlannerCycle on its copy of the stack
//           (AdvancePlan, then PlanningLoop::Step), writes a new plan and a new record first,
//           its heartbeat (topic "planner_heartbeat": one beat per planning cycle), then the
//           output with its stats.
// The same inputs reach the same planner in the same order: the run is the single-process
// run byte for byte. A `kill` fault is a real SIGKILL: no plan comes after it and the robot
// runs the current plan to its end at rest (its safe stop, D 3.4.3.2). A child that died or
// did not answer within answer_timeout_s ends the run with an error (std::runtime_error).
// The planner allocates when it makes a plan (IPOPT, its records), in both processes.
#pragma once

#include <sys/types.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "control/control_command.h"
#include "estimate/body_state.h"
#include "hal/depth_image.h"
#include "hal/robot_io.h"
#include "ipc/shm_topic.h"
#include "perception/elevation_map.h"
#include "planner/plan_record.h"
#include "planner/planning_loop.h"
#include "runtime/control_cycle.h"
#include "runtime/heartbeat.h"
#include "runtime/process_link.h"
#include "runtime/process_proxy.h"
#include "runtime/stack.h"

namespace alphred {

struct PlannerInputMessage {
  std::uint64_t sequence = 0;   // UINT64_MAX: stop
  double t_s = 0.0;             // the planning cycle's time (the stack's)
  BodyState estimate;
  hal::SensorFrame sensors;
  VelocityCommand command_B;
  bool has_image = false;       // the HAL has a camera
  long image_sequence = 0;      // the frame on planner_image (DepthImage::sequence)
};

struct PlannerImageMessage {
  hal::DepthImage image;
};

struct PlannerOutputMessage {
  std::uint64_t input_sequence = 0;
  std::uint64_t plan_sequence = 0;   // the child's plan inbox count: a new one is on planner_plan
  std::uint64_t records = 0;         // records made so far: a new one is on planner_record
  PlanningStats stats;
};

// A PlanRecord as fixed-size bytes: its status as text, its map cells in a fixed array as
// large as the planning loop's map (PlanningLoop builds it with ElevationMapConfig's default:
// 150 x 150 cells, 360 kB; a larger map would be refused by ToMessage, naming it).
struct PlanRecordMessage {
  static constexpr int kMapSide = perception::ElevationMapConfig{}.size_cells;
  static constexpr int kMaxCells = kMapSide * kMapSide;
  std::uint64_t count = 0;   // the loop's records with this one
  int index = 0;
  double t_request_s = 0.0, t_ready_s = 0.0, t_start_s = 0.0, solve_ms = 0.0;
  int iterations = 0;
  bool used = false;
  std::array<char, 64> status{};
  Vec3 origin_W_m = Vec3::Zero();
  double yaw_W_rad = 0.0;
  plan::ComPlan plan;
  std::array<std::array<Vec3, 2>, kNumLimbs> nominal_W_m{};
  std::array<std::array<Vec3, 2>, kNumLimbs> adjusted_W_m{};
  std::array<std::array<double, 2>, kNumLimbs> alpha{};
  int map_cells = 0;
  std::array<PlanMapCell, kMaxCells> map{};
};

}  // namespace alphred

// Numbers, bools, enums, chars and Eigen fixed-size matrices (plain arrays of doubles).
template <>
struct alphred::ipc::ShmCopyable<alphred::PlannerInputMessage> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::PlannerImageMessage> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::PlannerOutputMessage> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::PlanRecordMessage> : std::true_type {};

namespace alphred {

inline constexpr std::uint32_t kPlannerInputLayout = 1;    // bump with BodyState / SensorFrame / this
inline constexpr std::uint32_t kPlannerImageLayout = 1;    // bump with DepthImage
inline constexpr std::uint32_t kPlannerOutputLayout = 1;   // bump with PlanningStats / this
inline constexpr std::uint32_t kPlanRecordLayout = 1;      // bump with PlanRecord / ComPlan / this

// PlanRecord <-> its message (the text of the status interned in static storage: a record's
// status is a static string).
void ToMessage(const PlanRecord& record, std::uint64_t count, PlanRecordMessage* out);
PlanRecord FromMessage(const PlanRecordMessage& message);

class ProcessPlanner final : public RemotePlanner {
 public:
  // Forks the planner process from `stack` (fully built, with a trajectory planner; call
  // before any thread starts, after the other loops' processes). The caller then routes the
  // stack's planning cycle here (Stack::UseRemotePlanner).
  explicit ProcessPlanner(Stack& stack, double answer_timeout_s = 60.0);
  ~ProcessPlanner() override;   // stops and reaps the process
  ProcessPlanner(const ProcessPlanner&) = delete;
  ProcessPlanner& operator=(const ProcessPlanner&) = delete;

  // RemotePlanner. Nothing is sent while the process is killed or stalled (a fault: the
  // stack's driver skips the planner then).
  void Run(double t_s, const BodyState& x, const hal::SensorFrame& sensors, const hal::DepthImage* image,
           const VelocityCommand& command_B, Mailbox<WorldPlan>& inbox, PlanningLoop& planning) override;
  std::uint64_t beats() const override { return proxy_.beats(); }
  // The child's loop's allocations after its start-up, with its last beat (-1: not counted;
  // process_link::SetChildAllocationProbe). Not zero: the planner allocates when it plans.
  std::int64_t loop_allocations() const { return proxy_.loop_allocations(); }

  // Its process, for the faults (process_link::Child: Kill = SIGKILL and reap, `kill`;
  // Pause = SIGSTOP / SIGCONT, `stall`) and what summary.json reports of them (pid,
  // killed_pid, killed_s). The stack's driver sends nothing while it is killed or stalled.
  process_link::Child& process() { return proxy_.child(); }
  const process_link::Child& process() const { return proxy_.child(); }

 private:
  [[noreturn]] static void ChildMain(Stack& stack, const std::string& session, std::uint64_t beats);

  process_link::ChildProxy<PlannerInputMessage, PlannerOutputMessage> proxy_;
  std::unique_ptr<ipc::ShmWriter<PlannerImageMessage>> images_;   // before the fork: the child attaches
  std::unique_ptr<PlannerImageMessage> image_out_;                // heap: ~230 kB
  long image_sent_ = -1;                                          // the last frame sent
  std::unique_ptr<ipc::ShmReader<ControllerPlanMessage>> plans_;
  std::unique_ptr<ipc::ShmReader<PlanRecordMessage>> records_;
  std::unique_ptr<ControllerPlanMessage> plan_in_;   // heap: a WorldPlan is large
  std::unique_ptr<PlanRecordMessage> record_in_;     // heap: ~370 kB (the map's cells)
  std::uint64_t plan_seen_ = 0;                      // the child's plan inbox count, as last taken
  std::uint64_t records_seen_ = 0;
};

}  // namespace alphred
