// D (4.29)-(4.33): M^3 = 0 on real MPC matrices, and the closed form equals e^{MT}.
#include <gtest/gtest.h>

#include <string>

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "mpc/discretization.h"
#include "mpc/mpc_problem.h"
#include "testing/synthetic_gait.h"
#include "mpc_tolerances.h"

namespace alphred::mpc {
namespace {

using testing::kExpmTol;

// M = [A_c, [B_c c]; 0, 0] of D (4.29) with the swing-leg column c (D (4.28)).
Eigen::MatrixXd Augmented(const StateMat& A, const InputMat& B, const StateVec& c) {
  const int nb = static_cast<int>(B.cols()) + 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(kNx + nb, kNx + nb);
  M.topLeftCorner(kNx, kNx) = A;
  M.block(0, kNx, kNx, nb - 1) = B;
  M.col(kNx + nb - 1).head(kNx) = c;
  return M;
}

// Real MPC matrices: the stages of a synthetic trot input (joint-space swing predictions).
struct TrotStage {
  SrbLinearization lin;
  StateMat A;
  InputMat B;
  StateVec c;
};

std::vector<TrotStage> TrotStages() {
  const RobotModel robot = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  const LegDynamics dyn(robot);
  MpcConfig config = MakeMpcConfig(robot);
  SyntheticGait gait(robot, config, SyntheticGaitParams{}, &dyn);
  StateVec x0 = StateVec::Zero();
  x0 << 0.02, -0.03, 0.8, 0.1, 0.2, 0.41, 0.1, -0.2, 0.3, 0.35, 0.05, -0.1, 9.81;
  MpcInput input;
  ReferenceCommand cmd;
  cmd.velocity.vx_mps = 0.4;
  cmd.velocity.yaw_rate_radps = 0.3;
  gait.Fill(0.0, x0, cmd, &input);
  gait.Fill(0.37, x0, cmd, &input);
  SrbParams p{config.mass_kg, config.inertia_kgm2, config.gravity_mps2};
  std::vector<TrotStage> out;
  for (int k = 0; k < config.horizon; ++k) {
    TrotStage s;
    s.lin = Linearize(p, AverageReferenceYaw(input, config.horizon));
    s.A = ContinuousA(s.lin);
    const Vec3 p_WC = k == 0 ? Vec3(x0.segment<3>(kPos)) : Vec3(input.x_ref[k].segment<3>(kPos));
    ContinuousB(s.lin, p_WC, input.contact[k], input.p_WF[k], &s.B);
    s.c = SwingAffineTerm(s.lin, p_WC, input.contact[k], input.swing[k]);
    out.push_back(s);
  }
  return out;
}

TEST(Discretization, AugmentedMatrixIsNilpotentOfIndexThree) {
  int with_swing = 0;
  for (const TrotStage& s : TrotStages()) {
    const Eigen::MatrixXd M = Augmented(s.A, s.B, s.c);
    const Eigen::MatrixXd M2 = M * M;
    EXPECT_GT(M2.cwiseAbs().maxCoeff(), 0.1);   // the T^2 term matters ...
    EXPECT_EQ((M2 * M).cwiseAbs().maxCoeff(), 0.0);   // ... and is the last one, exactly
    with_swing += s.c.norm() > 0.0;
  }
  EXPECT_GT(with_swing, 0);   // some stages carry the swing-leg column
}

TEST(Discretization, ClosedFormEqualsMatrixExponential) {
  const double T = 0.03;
  for (const TrotStage& s : TrotStages()) {
    const int nb = static_cast<int>(s.B.cols()) + 1;
    const Eigen::MatrixXd E = (Augmented(s.A, s.B, s.c) * T).exp();   // Pade, scaling-squaring
    StateMat A_d;
    InputMat B_d;
    DiscretizeClosedForm(s.A, s.B, T, &A_d, &B_d);
    EXPECT_LE((A_d - E.topLeftCorner(kNx, kNx)).cwiseAbs().maxCoeff(), kExpmTol);
    EXPECT_LE((B_d - E.block(0, kNx, kNx, nb - 1)).cwiseAbs().maxCoeff(), kExpmTol);
    // The structured fast path the MPC runs gives the same numbers.
    EXPECT_LE((DiscreteA(s.lin, T) - E.topLeftCorner(kNx, kNx)).cwiseAbs().maxCoeff(), kExpmTol);
    InputMat B_fast;
    DiscreteB(s.lin, s.B, T, &B_fast);
    EXPECT_LE((B_fast - E.block(0, kNx, kNx, nb - 1)).cwiseAbs().maxCoeff(), kExpmTol);
    EXPECT_LE((DiscreteAffine(s.lin, s.c, T) - E.col(kNx + nb - 1).head(kNx)).cwiseAbs().maxCoeff(),
              kExpmTol);
    // e^{MT}'s bottom rows stay [0 I]: the held inputs do not change over the step.
    EXPECT_LE((E.bottomRightCorner(nb, nb) - Eigen::MatrixXd::Identity(nb, nb)).cwiseAbs().maxCoeff(),
              kExpmTol);
  }
}

}  // namespace
}  // namespace alphred::mpc
