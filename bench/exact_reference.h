// A reference solution of a stagewise QP that is exact on its active set and independent of
// the stagewise backends (for `alphred bench mpc` on every input, where IPOPT is too slow,
// and for tests): the generic condensing (qp::Condense, D (4.47)-(4.55)), the dense
// interior point at tolerance 1e-12 to find the active rows (lam > slack), then the KKT
// system of those rows
//   [H  G_W'] [z  ]   [-g  ]
//   [G_W  0 ] [lam] = [ h_W]
// by dense Cholesky of H and of the Schur complement G_W H^-1 G_W', with primal-dual
// active-set corrections until the point is feasible with lam >= 0 (verified). Allocates:
// not for the control cycle.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "qp/stagewise_qp.h"

namespace alphred::qp {

struct ExactReferenceResult {
  bool verified = false;    // feasible to 1e-9 (relative) with every multiplier >= -1e-9
  int active_rows = 0;      // rows of the final working set
  int corrections = 0;      // active-set changes after the interior point's guess
  Eigen::VectorXd z;        // [u_0; ...; u_{N-1}]
};

class ExactReference {
 public:
  ExactReference();
  ~ExactReference();
  ExactReference(const ExactReference&) = delete;
  ExactReference& operator=(const ExactReference&) = delete;

  ExactReferenceResult Solve(const StagewiseQp& qp);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace alphred::qp
