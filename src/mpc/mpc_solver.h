// The MPC controller's solve step (D 4.3): formulate, solve, check, fall back.
//
// Mpc owns the QP, the backend(s) and every workspace; the constructor allocates (and
// validates the config), Solve() does not with our backends (kRiccati, kDense; IPOPT
// allocates and is for tests and benchmarks).
//
// Failure handling (issue 3 item 7): a non-finite input, a QP that is not solved to
// kConverged, a non-finite solution or formulate + solve beyond config.deadline_us never
// produce new forces. Solve() then returns the previous plan shifted by one stage (forces
// and predicted states; from_previous = true), forces of feet that swing now zeroed, and
// counts the failure. After config.max_consecutive_failures failures in a row SafetyState
// becomes kSafeStand and stays so (latched) until ResetSafety(): the caller should switch
// to a damping stand. With no previous plan the forces are zero and has_forces is false.
#pragma once

#include <array>
#include <memory>
#include <string_view>

#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "qp/dense_qp.h"
#include "qp/dense_solver.h"
#include "qp/qp_solver.h"
#include "qp/stagewise_qp.h"

namespace alphred::mpc {

enum class MpcStatus {
  kOk,                 // fresh solution
  kInvalidInput,       // non-finite input: not formulated
  kSolverFailed,       // the QP backend did not converge (max iterations, infeasible, ...)
  kNonFiniteSolution,  // the backend returned non-finite numbers
  kDeadlineMissed,     // formulate + solve took longer than config.deadline_us
};
std::string_view ToString(MpcStatus status);
// Accepts the ToString() names; throws ConfigError(file "mpc", key "status") otherwise.
MpcStatus ParseMpcStatus(std::string_view text);

enum class SafetyState {
  kNominal,    // the last solve succeeded
  kFallback,   // running on a shifted previous plan (fewer than the allowed failures)
  kSafeStand,  // too many consecutive failures: go to the safe damping stand (latched)
};
std::string_view ToString(SafetyState state);
// Accepts the ToString() names; throws ConfigError(file "mpc", key "safety") otherwise.
SafetyState ParseSafetyState(std::string_view text);

struct MpcResult {
  MpcStatus status = MpcStatus::kInvalidInput;
  qp::QpStatus qp_status = qp::QpStatus::kNumericalFailure;   // of this cycle's QP, if solved
  SafetyState safety = SafetyState::kNominal;
  bool from_previous = false;   // the plan below is the previous one shifted by a stage
  bool has_forces = false;      // false only when failing with no previous plan (forces 0)
  int consecutive_failures = 0;
  long total_failures = 0;      // since construction (for summary.json)

  // First-stage ground reaction forces on the robot, world frame (N), zero for swing feet.
  LimbArray3 f_W = ZeroLimbArray3();
  int horizon = 0;
  // Predicted states x_pred[0..N] (x_pred[0] = x0) and per-stage forces f_pred[k][i].
  std::array<StateVec, kMaxHorizon + 1> x_pred{};
  std::array<LimbArray3, kMaxHorizon> f_pred{};

  double formulate_us = 0.0;   // FormulateDirect (+ Condense for the indirect form)
  double solve_us = 0.0;       // the QP solve (+ rollout of the states for the indirect form)
  int iterations = 0;          // interior-point iterations (0: unconstrained shortcut)
  // kActiveSet: working-set (equality-constrained) solves, and whether the interior point
  // had to take over (qp::QpResult::active_set_iterations / ipm_fallback).
  int active_set_iterations = 0;
  bool ipm_fallback = false;
  // The backend's bound on |u - u*|_2 of the QP's inputs (N; inf when it gives none: only
  // kActiveSet does, qp/active_set_solver.h).
  double error_bound_n = qp::kInf;
  // The QP solve's load-independent work (qp::QpWork; kRiccati and kActiveSet only).
  qp::QpWork work;
};

class Mpc {
 public:
  // Validates (ConfigError) and allocates the QP and solver workspaces.
  explicit Mpc(const MpcConfig& config);
  ~Mpc();
  Mpc(const Mpc&) = delete;
  Mpc& operator=(const Mpc&) = delete;

  // One MPC cycle; see the header comment. No allocation with our backends.
  MpcResult Solve(const MpcInput& input);
  // Same, writing into a caller-owned result (MpcResult is ~4 kB).
  void Solve(const MpcInput& input, MpcResult* result);

  // Clears the consecutive-failure count and the safe-stand latch (e.g. after the robot
  // has been brought back to a stand).
  void ResetSafety();

  const MpcConfig& config() const { return config_; }
  // The QP of the last formulated cycle (for reference solves in tests and benchmarks).
  const qp::StagewiseQp& qp() const { return *qp_; }

 private:
  bool SolveQp(MpcResult* result);
  void StorePlan(const MpcInput& input, MpcResult* result);
  void Fallback(const MpcInput& input, MpcStatus status, MpcResult* result);

  MpcConfig config_;
  std::unique_ptr<qp::StagewiseQp> qp_;
  std::unique_ptr<qp::StagewiseSolution> sol_;
  std::unique_ptr<qp::StagewiseQpSolver> stagewise_solver_;   // direct form
  std::unique_ptr<qp::DenseQp> dense_;                        // indirect form
  std::unique_ptr<qp::DenseSolution> dense_sol_;
  std::unique_ptr<qp::DenseQpSolver> dense_solver_;

  // The last plan handed out (fresh or shifted), for the fallback.
  bool have_plan_ = false;
  std::array<StateVec, kMaxHorizon + 1> plan_x_{};
  std::array<LimbArray3, kMaxHorizon> plan_f_{};
  int consecutive_failures_ = 0;
  long total_failures_ = 0;
  bool safe_stand_latched_ = false;
};

}  // namespace alphred::mpc
