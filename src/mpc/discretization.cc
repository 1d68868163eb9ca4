#include "mpc/discretization.h"

namespace alphred::mpc {

void DiscretizeClosedForm(const StateMat& A_c, const InputMat& B_c, double T, StateMat* A_d,
                          InputMat* B_d) {
  // D (4.32): e^{MT} = I + MT + M^2 T^2 / 2, unpacked into its blocks (D (4.33)).
  const StateMat A2 = A_c * A_c;
  *A_d = StateMat::Identity() + T * A_c + (0.5 * T * T) * A2;
  InputMat AB(kNx, B_c.cols());
  AB.noalias() = A_c * B_c;
  *B_d = T * B_c + (0.5 * T * T) * AB;
}

StateMat DiscreteA(const SrbLinearization& lin, double T) {
  StateMat A = StateMat::Identity();
  A.block<3, 3>(kTheta, kOmega) = T * lin.Rz_T;
  A.block<3, 3>(kPos, kVel).diagonal().setConstant(T);
  A(kVel + 2, kGrav) = -T;
  A(kPos + 2, kGrav) = -0.5 * T * T;   // the A^2 T^2 / 2 term: gravity integrated twice
  return A;
}

namespace {

// X_d = T X + T^2/2 A_c X for a matrix X with kNx rows, with A_c X formed from its blocks.
template <class In, class Out>
void DiscretizeColumns(const SrbLinearization& lin, const In& X, double T, Out& X_d) {
  const double h = 0.5 * T * T;
  X_d = T * X;
  X_d.template middleRows<3>(kTheta).noalias() += (h * lin.Rz_T) * X.template middleRows<3>(kOmega);
  X_d.template middleRows<3>(kPos) += h * X.template middleRows<3>(kVel);
  X_d.row(kVel + 2) -= h * X.row(kGrav);
}

}  // namespace

void DiscreteB(const SrbLinearization& lin, const InputMat& B_c, double T, InputMat* B_d) {
  B_d->resize(kNx, B_c.cols());
  DiscretizeColumns(lin, B_c, T, *B_d);
}

StateVec DiscreteAffine(const SrbLinearization& lin, const StateVec& c, double T) {
  StateVec c_d;
  DiscretizeColumns(lin, c, T, c_d);
  return c_d;
}

}  // namespace alphred::mpc
