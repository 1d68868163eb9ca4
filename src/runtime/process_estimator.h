// ProcessEstimator: the state estimator in its own process, over shared memory
// (ipc/shm_topic.h), in lockstep with the HAL loop (`runtime: {processes: true}`,
// docs/runtime.md), as D 2.3 runs it (400 Hz). A fork of the built stack, so the child's
// estimator starts in exactly the parent's state; from then on:
//   parent  Stack::UpdateEstimator calls Update on this proxy (a StateEstimator): the frame,
//           the truth (simulation only) and the contact probabilities go to the topic
//           "estimator_input" with a sequence number; it waits for "estimate" with that
//           number and serves state() and BodyCovariance() from it.
//   child   waits for a new input, runs the real estimator (Update or ReanchorHeight),
//           publishes its heartbeat (runtime/heartbeat.h, topic "estimator_heartbeat": one
//           beat per estimate published) and then the estimate.
// The HAL-side safety layer reads that heartbeat from shared memory (Stack::heartbeats):
// a real SIGKILL (`kill` fault) or SIGSTOP (`stall`) of this process stops it.
// The same inputs reach the same filter in the same order: the run is the single-process run
// byte for byte. A child that died or did not answer within answer_timeout_s ends the run
// with an error (std::runtime_error), never a hang.
#pragma once

#include <sys/types.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "estimate/state_estimator.h"
#include "hal/robot_io.h"
#include "ipc/shm_topic.h"
#include "runtime/heartbeat.h"
#include "runtime/process_link.h"
#include "runtime/process_proxy.h"

namespace alphred {

enum class EstimatorOp : std::uint32_t { kUpdate, kReanchorHeight, kStop };

struct EstimatorInputMessage {
  std::uint64_t sequence = 0;
  EstimatorOp op = EstimatorOp::kUpdate;
  bool has_truth = false;
  hal::SensorFrame sensors;
  hal::GroundTruth truth;
  std::array<double, kNumLimbs> contact_probability{};
  bool body_still = false;
  bool body_parked = false;
  // The height re-anchors asked so far and the latest one's feet height: every message after
  // a kReanchorHeight carries them, so a free-running child that never saw that message
  // (overwritten by the next update) still re-anchors once.
  std::uint64_t reanchors = 0;
  double feet_z_W_m = 0.0;
};

struct EstimateMessage {
  std::uint64_t input_sequence = 0;
  BodyState state;
  bool has_covariance = false;
  BodyCov P;   // BodyCov's order (r, v, th)
};

}  // namespace alphred

// Numbers, bools, enums and Eigen fixed-size matrices (plain arrays of doubles).
template <>
struct alphred::ipc::ShmCopyable<alphred::EstimatorInputMessage> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::EstimateMessage> : std::true_type {};

namespace alphred {

inline constexpr std::uint32_t kEstimatorInputLayout = 4;   // bump with SensorFrame / GroundTruth / this
inline constexpr std::uint32_t kEstimateLayout = 1;         // bump with BodyState / BodyCov / this

class ProcessEstimator final : public StateEstimator, public HeartbeatSource {
 public:
  // Forks the estimator process from `estimator` (the stack's, fully built; call before any
  // thread starts). beats_so_far: the stack's estimator heartbeat at the fork.
  ProcessEstimator(StateEstimator& estimator, std::uint64_t beats_so_far, double answer_timeout_s = 10.0);
  ~ProcessEstimator() override;   // stops and reaps the process
  ProcessEstimator(const ProcessEstimator&) = delete;
  ProcessEstimator& operator=(const ProcessEstimator&) = delete;

  // StateEstimator, served by the process. After Kill() nothing is sent: the estimate stays
  // the last one (the safety layer sees the heartbeat stop).
  const char* name() const override { return estimator_.name(); }
  void Update(const EstimatorInput& in) override;
  const BodyState& state() const override { return proxy_.answer().state; }
  bool BodyCovariance(BodyCov* P) const override;
  bool ReanchorHeight(double feet_z_W_m) override;

  // HeartbeatSource: the child's counter, as it last published it to shared memory.
  std::uint64_t beats() const override { return proxy_.beats(); }
  // The child's loop's allocations after its start-up, with its last beat (-1: not counted;
  // process_link::SetChildAllocationProbe).
  std::int64_t loop_allocations() const { return proxy_.loop_allocations(); }
  // Free-running: the child's own loop timing (topic "estimator_loop"); false otherwise.
  bool loop_stats(LoopTimingStats* s) const { return proxy_.loop_stats(s); }

  // Its process, for the faults (process_link::Child: Kill = SIGKILL and reap, `kill`;
  // Pause = SIGSTOP / SIGCONT, `stall`) and what summary.json reports of them (pid,
  // killed_pid, killed_s). The stack's driver sends nothing while it is killed or stalled.
  process_link::Child& process() { return proxy_.child(); }
  const process_link::Child& process() const { return proxy_.child(); }

 private:
  [[noreturn]] static void ChildMain(StateEstimator& estimator, const std::string& session, std::uint64_t beats);
  void Exchange();   // sends the input, waits for its estimate

  StateEstimator& estimator_;   // the parent's copy: not run here, its name only
  process_link::ChildProxy<EstimatorInputMessage, EstimateMessage> proxy_;
};

}  // namespace alphred
