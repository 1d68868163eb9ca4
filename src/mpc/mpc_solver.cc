#include "mpc/mpc_solver.h"

#include <chrono>
#include <string>

#include "core/config_error.h"
#include "mpc/condensing.h"
#include "qp/pre_touch.h"

namespace alphred::mpc {

std::string_view ToString(MpcStatus status) {
  switch (status) {
    case MpcStatus::kOk: return "ok";
    case MpcStatus::kInvalidInput: return "invalid_input";
    case MpcStatus::kSolverFailed: return "solver_failed";
    case MpcStatus::kNonFiniteSolution: return "non_finite_solution";
    case MpcStatus::kDeadlineMissed: return "deadline_missed";
  }
  return "unknown";
}

MpcStatus ParseMpcStatus(std::string_view text) {
  for (MpcStatus s : {MpcStatus::kOk, MpcStatus::kInvalidInput, MpcStatus::kSolverFailed,
                      MpcStatus::kNonFiniteSolution, MpcStatus::kDeadlineMissed}) {
    if (text == ToString(s)) return s;
  }
  throw ConfigError("mpc", "status", "unknown MPC status '" + std::string(text) + "'");
}

std::string_view ToString(SafetyState state) {
  switch (state) {
    case SafetyState::kNominal: return "nominal";
    case SafetyState::kFallback: return "fallback";
    case SafetyState::kSafeStand: return "safe_stand";
  }
  return "unknown";
}

SafetyState ParseSafetyState(std::string_view text) {
  for (SafetyState s : {SafetyState::kNominal, SafetyState::kFallback, SafetyState::kSafeStand}) {
    if (text == ToString(s)) return s;
  }
  throw ConfigError("mpc", "safety",
                    "unknown safety state '" + std::string(text) + "' (nominal | fallback | safe_stand)");
}

namespace {

using Clock = std::chrono::steady_clock;

double MicrosecondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

}  // namespace

Mpc::Mpc(const MpcConfig& config)
    : config_(config),
      qp_(std::make_unique<qp::StagewiseQp>()),
      sol_(std::make_unique<qp::StagewiseSolution>()) {
  Validate(config_);
  // FormulateDirect and the solver write these on every cycle: mapped now, not by the first.
  qp::PreTouch(qp_.get(), sizeof(qp::StagewiseQp));
  qp::PreTouch(sol_.get(), sizeof(qp::StagewiseSolution));
  if (config_.form == MpcForm::kDirect) {
    stagewise_solver_ = qp::MakeStagewiseQpSolver(config_.backend, config_.solver);
  } else {
    dense_ = std::make_unique<qp::DenseQp>();
    dense_sol_ = std::make_unique<qp::DenseSolution>();
    dense_solver_ = std::make_unique<qp::DenseQpSolver>(config_.solver);
  }
}

Mpc::~Mpc() = default;

void Mpc::ResetSafety() {
  consecutive_failures_ = 0;
  safe_stand_latched_ = false;
}

MpcResult Mpc::Solve(const MpcInput& input) {
  MpcResult result;
  Solve(input, &result);
  return result;
}

bool Mpc::SolveQp(MpcResult* result) {
  qp::QpResult qr;
  if (config_.form == MpcForm::kDirect) {
    qr = stagewise_solver_->Solve(*qp_, *sol_);
  } else {
    qr = dense_solver_->Solve(*dense_, *dense_sol_);
    // Expand z into the stagewise solution: forces by stage, states by simulation.
    sol_->Resize(*qp_);
    int offset = 0;
    for (int k = 0; k < qp_->horizon; ++k) {
      const int nu = qp_->stages[k].nu();
      sol_->u[k] = dense_sol_->z.segment(offset, nu);
      offset += nu;
    }
    qp::Rollout(*qp_, *sol_);
  }
  result->qp_status = qr.status;
  result->iterations = qr.iterations;
  result->active_set_iterations = qr.active_set_iterations;
  result->ipm_fallback = qr.ipm_fallback;
  result->error_bound_n = qr.error_bound;
  result->work = qr.work;
  return qr.status == qp::QpStatus::kConverged;
}

void Mpc::StorePlan(const MpcInput& input, MpcResult* result) {
  const int N = config_.horizon;
  for (int k = 0; k <= N; ++k) plan_x_[k] = sol_->x[k];
  for (int k = 0; k < N; ++k) {
    int col = 0;
    for (int i = 0; i < kNumLimbs; ++i) {
      if (input.contact[k][i]) {
        plan_f_[k][i] = sol_->u[k].segment<3>(col);
        col += 3;
      } else {
        plan_f_[k][i].setZero();
      }
    }
  }
  have_plan_ = true;
  result->x_pred = plan_x_;
  result->f_pred = plan_f_;
  result->f_W = plan_f_[0];
  result->has_forces = true;
  result->from_previous = false;
}

void Mpc::Fallback(const MpcInput& input, MpcStatus status, MpcResult* result) {
  const int N = config_.horizon;
  result->status = status;
  ++consecutive_failures_;
  ++total_failures_;
  if (consecutive_failures_ >= config_.max_consecutive_failures) safe_stand_latched_ = true;
  if (have_plan_) {
    // Shift by one stage; the last stage repeats (the best guess beyond the old horizon).
    for (int k = 0; k < N; ++k) plan_x_[k] = plan_x_[k + 1];
    for (int k = 0; k + 1 < N; ++k) plan_f_[k] = plan_f_[k + 1];
    result->has_forces = true;
    result->from_previous = true;
  } else {
    for (auto& x : plan_x_) x.setZero();
    for (auto& f : plan_f_) f.fill(Vec3::Zero());
    result->has_forces = false;
    result->from_previous = false;
  }
  result->x_pred = plan_x_;
  result->f_pred = plan_f_;
  // A foot in swing now must not be told to push, whatever the old plan said.
  for (int i = 0; i < kNumLimbs; ++i) {
    result->f_W[i] = input.contact[0][i] ? plan_f_[0][i] : Vec3::Zero();
  }
}

void Mpc::Solve(const MpcInput& input, MpcResult* result) {
  const auto t0 = Clock::now();
  result->horizon = config_.horizon;
  result->iterations = 0;
  result->active_set_iterations = 0;
  result->ipm_fallback = false;
  result->error_bound_n = qp::kInf;
  result->work = qp::QpWork{};
  result->formulate_us = 0.0;
  result->solve_us = 0.0;
  result->qp_status = qp::QpStatus::kNumericalFailure;
  MpcStatus status = MpcStatus::kOk;

  if (!IsFinite(input, config_.horizon)) {
    status = MpcStatus::kInvalidInput;
  } else {
    FormulateDirect(config_, input, qp_.get());
    if (config_.form == MpcForm::kIndirect) CondenseSrbQp(*qp_, dense_.get());   // D (4.47)-(4.55)
    const auto t1 = Clock::now();
    const bool converged = SolveQp(result);
    const auto t2 = Clock::now();
    result->formulate_us = MicrosecondsBetween(t0, t1);
    result->solve_us = MicrosecondsBetween(t1, t2);
    bool finite = true;
    for (int k = 0; k < config_.horizon; ++k) {
      finite = finite && sol_->u[k].allFinite() && sol_->x[k + 1].allFinite();
    }
    if (!converged) {
      status = MpcStatus::kSolverFailed;
    } else if (!finite) {
      status = MpcStatus::kNonFiniteSolution;
    } else if (result->formulate_us + result->solve_us > config_.deadline_us) {
      status = MpcStatus::kDeadlineMissed;
    }
  }

  if (status == MpcStatus::kOk) {
    result->status = MpcStatus::kOk;
    consecutive_failures_ = 0;
    StorePlan(input, result);
  } else {
    Fallback(input, status, result);
  }
  result->consecutive_failures = consecutive_failures_;
  result->total_failures = total_failures_;
  result->safety = safe_stand_latched_ ? SafetyState::kSafeStand
                   : status == MpcStatus::kOk ? SafetyState::kNominal
                                              : SafetyState::kFallback;
}

}  // namespace alphred::mpc
