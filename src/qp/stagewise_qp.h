// The stagewise (direct, D (4.56)-(4.62)) MPC QP: data, solution, evaluation, file I/O.
//
//   min  sum_{k=0}^{N-1} ( 1/2 x_{k+1}' Q_{k+1} x_{k+1} + q_{k+1}' x_{k+1}
//                        + 1/2 u_k' R_k u_k + r_k' u_k )
//   s.t. x_{k+1} = A_k x_k + B_k u_k + b_k,  x_0 given,
//        lbu_k <= u_k <= ubu_k  (entries may be -inf / +inf),
//        D_k u_k <= d_k         (rows with d = +inf are ignored).
//
// Stage k holds the transition k -> k+1, the input cost of u_k and the state cost of x_{k+1}
// (x_0 is fixed, so it carries no cost). Q_{k+1} must be symmetric positive semidefinite,
// R_k symmetric positive definite. Everything is fixed-capacity: ResizeStage() never
// allocates, so the MPC refills one StagewiseQp every cycle. The struct is ~170 kB: keep it
// as a member or on the heap, not as a local in a deep call chain.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "qp/qp_types.h"

namespace alphred::qp {

template <int MaxRows, int MaxCols>
using CappedMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxRows, MaxCols>;
template <int MaxRows>
using CappedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxRows, 1>;

using StateMatrix = CappedMatrix<kMaxNx, kMaxNx>;        // nx x nx
using InputMatrix = CappedMatrix<kMaxNx, kMaxNu>;        // nx x nu_k
using InputWeight = CappedMatrix<kMaxNu, kMaxNu>;        // nu_k x nu_k
using ConstraintMatrix = CappedMatrix<kMaxNg, kMaxNu>;   // ng_k x nu_k
using StateVector = CappedVector<kMaxNx>;
using InputVector = CappedVector<kMaxNu>;
using ConstraintVector = CappedVector<kMaxNg>;

struct QpStage {
  StateMatrix A;       // nx x nx, D (4.62)'s \hat A (discretized, D (4.30)-(4.33))
  InputMatrix B;       // nx x nu_k, D (4.62)'s \hat B_k (stance feet only)
  StateVector b;       // nx, affine term (gravity enters through the state g, so often 0)
  StateMatrix Q;       // nx x nx, weight of x_{k+1}
  StateVector q;       // nx, e.g. -Q x_ref,{k+1} (D (4.58))
  InputWeight R;       // nu_k x nu_k
  InputVector r;       // nu_k
  InputVector lbu;     // nu_k, lower input bounds (-inf: none)
  InputVector ubu;     // nu_k, upper input bounds (+inf: none)
  ConstraintMatrix D;  // ng_k x nu_k, rows "D u <= d" (friction pyramid D (4.36))
  ConstraintVector d;  // ng_k

  int nu() const { return static_cast<int>(B.cols()); }
  int ng() const { return static_cast<int>(D.rows()); }
};

struct StagewiseQp {
  int nx = 0;
  int horizon = 0;   // N
  StateVector x0;    // nx
  std::array<QpStage, kMaxHorizon> stages;

  // Sets nx and N and zeroes x0; stages keep their sizes until ResizeStage(). No allocation.
  void Resize(int nx_in, int horizon_in);
  // Sizes stage k for nu inputs and ng rows: zero matrices and vectors, bounds -inf/+inf.
  // Requires Resize() first. No allocation.
  void ResizeStage(int k, int nu, int ng);
  int TotalInputs() const;   // sum_k nu_k, the dense problem's n
};

// Primal-dual solution. Multipliers follow the Lagrangian
//   L = J + sum_k pi_k'(A_k x_k + B_k u_k + b_k - x_{k+1}) + lam_ubu_k'(u_k - ubu_k)
//         + lam_lbu_k'(lbu_k - u_k) + lam_d_k'(D_k u_k - d_k),   all lam >= 0.
struct StagewiseSolution {
  std::array<StateVector, kMaxHorizon + 1> x;   // x[0] = x0, ..., x[N]
  std::array<InputVector, kMaxHorizon> u;
  std::array<StateVector, kMaxHorizon> pi;      // costate of transition k
  std::array<InputVector, kMaxHorizon> lam_lbu;
  std::array<InputVector, kMaxHorizon> lam_ubu;
  std::array<ConstraintVector, kMaxHorizon> lam_d;

  // Sizes every vector for `qp` (zeroed). No allocation.
  void Resize(const StagewiseQp& qp);
};

// Throws alphred::ConfigError(file = `where`, key = "stage K: FIELD") on inconsistent sizes,
// sizes above capacity or non-finite data (bounds may be infinite; d may be +inf).
void ValidateStagewiseQp(const StagewiseQp& qp, const std::string& where);

// J(x, u) with the x, u of `sol` (x[1..N] as stored, not re-simulated).
double StagewiseObjective(const StagewiseQp& qp, const StagewiseSolution& sol);

// Simulates x[k+1] = A_k x[k] + B_k u[k] + b_k from x[0] = x0 with sol.u.
void Rollout(const StagewiseQp& qp, StagewiseSolution& sol);

// Costates pi_k = Q_{k+1} x_{k+1} + q_{k+1} + A_{k+1}' pi_{k+1} (pi_{N-1} without the last
// term) for the x of `sol`: the multipliers of the dynamics that make dL/dx = 0.
void ComputeCostates(const StagewiseQp& qp, StagewiseSolution& sol);

struct KktResiduals {
  double dynamics = 0.0;         // max |x_{k+1} - A_k x_k - B_k u_k - b_k|
  double constraints = 0.0;      // max violation of bounds and D rows (0 when feasible)
  double stationarity = 0.0;     // max |dL/du|, |dL/dx| with the multipliers of `sol`
  double complementarity = 0.0;  // max |lam_i * (row_i slack)|
  double dual_sign = 0.0;        // max(-lam_i, 0)
};
// KKT conditions of the problem at `sol`, independent of the backend that produced it.
KktResiduals EvaluateKkt(const StagewiseQp& qp, const StagewiseSolution& sol);

// Text file: a header line, then every number with 17 significant digits ("inf" / "-inf"
// for infinite bounds), so Load(Save(qp)) reproduces qp bit for bit. Recorded MPC problems
// use this format. Save throws ConfigError if the file cannot be written; Load throws it
// naming the file and the field on malformed content.
void SaveStagewiseQp(const StagewiseQp& qp, const std::string& path);
void LoadStagewiseQp(const std::string& path, StagewiseQp& qp);

}  // namespace alphred::qp
