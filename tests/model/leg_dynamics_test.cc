// LegDynamics (our RNEA) against MuJoCo's mass matrix and bias forces, the knee belt against
// MuJoCo's tendon actuator, and D (4.10) against its definition.
#include "model/leg_dynamics.h"

#include <random>

#include <gtest/gtest.h>

#include "testing/mujoco_fixture.h"
#include "tolerances.h"

namespace alphred {
namespace {

using test::MujocoTest;

class LegDynamicsTest : public MujocoTest, public ::testing::WithParamInterface<std::string> {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    params_ = LoadRobotModel(test::RobotDir(GetParam()));
    dyn_ = std::make_unique<LegDynamics>(params_);
    Load(params_.mjcf_path);
  }

  Vec3 RandomJoints(std::mt19937& rng) const {
    Vec3 q;
    for (int j = 0; j < 3; ++j) {
      const JointRange& r = params_.joint_limits.Limb(j);
      q[j] = std::uniform_real_distribution<double>(r.lo_rad, r.hi_rad)(rng);
    }
    return q;
  }

  RobotModel params_;
  std::unique_ptr<LegDynamics> dyn_;
};

// Random base attitude at rest, random limb states, wings stowed and still: the limb's block
// of MuJoCo's full mass matrix is H, and its bias forces are C qd + G with g_B = R_WB^T g_W.
TEST_P(LegDynamicsTest, MassMatrixAndBiasEqualMujoco) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> speed(-8.0, 8.0);
  std::vector<mjtNum> M(model_->nv * model_->nv);
  for (int n = 0; n < 200; ++n) {
    mj_resetData(model_.get(), data_.get());
    SetRandomBase(rng);
    std::array<Vec3, kNumLimbs> q, qd;
    for (int i = 0; i < kNumLimbs; ++i) {
      q[i] = RandomJoints(rng);
      qd[i] = Vec3(speed(rng), speed(rng), speed(rng));
      SetLimb(i, q[i], qd[i]);
    }
    mj_forward(model_.get(), data_.get());
    mj_fullM(model_.get(), M.data(), data_->qM);
    const Vec3 g_B = GravityInBody(R_WB());
    for (int i = 0; i < kNumLimbs; ++i) {
      const auto joints = LimbJoints(i);
      Mat3 H_mj;
      Vec3 bias_mj;
      for (int a = 0; a < 3; ++a) {
        const int da = DofAddress(joints[a]);
        bias_mj[a] = data_->qfrc_bias[da];
        for (int b = 0; b < 3; ++b) H_mj(a, b) = M[da * model_->nv + DofAddress(joints[b])];
      }
      const LegDynamicsTerms t = dyn_->Terms(i, q[i], qd[i], g_B);
      ASSERT_LT((t.H - H_mj).cwiseAbs().maxCoeff(), test::kDynamicsTol)
          << "limb " << i << "\nours\n" << t.H << "\nmujoco\n" << H_mj;
      ASSERT_LT((t.Cqd + t.G - bias_mj).cwiseAbs().maxCoeff(), test::kDynamicsTol)
          << "limb " << i << " ours " << (t.Cqd + t.G).transpose() << " mujoco " << bias_mj.transpose();
      // Inverse dynamics is the same sum for any qdd.
      const Vec3 qdd(speed(rng), speed(rng), speed(rng));
      ASSERT_LT((dyn_->InverseDynamics(i, q[i], qd[i], qdd, g_B) - (t.H * qdd + t.Cqd + t.G))
                    .cwiseAbs().maxCoeff(), test::kDynamicsTol);
    }
  }
}

// MotionHipWrench against MuJoCo's own interaction force: base at rest and not accelerating,
// no gravity, no contact, random limb q, qd, qdd; mj_rnePostConstraint's cfrc_int of the hip-yaw link is
// the wrench its parent (the body) exerts on it, about the root's subtree CoM, world axes.
// Carried to the hip h (M_h = M_c + (c - h) x f) it is f_B, n_B of ours in W.
TEST_P(LegDynamicsTest, HipWrenchEqualsMujocoInteractionForce) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> speed(-8.0, 8.0), accel(-80.0, 80.0);
  model_->opt.gravity[0] = model_->opt.gravity[1] = model_->opt.gravity[2] = 0.0;
  model_->opt.disableflags |= mjDSBL_CONTACT;   // random poses put links through the body
  for (int n = 0; n < 100; ++n) {
    mj_resetData(model_.get(), data_.get());
    SetRandomBase(rng);
    std::array<Vec3, kNumLimbs> q, qd, qdd;
    for (int i = 0; i < kNumLimbs; ++i) {
      q[i] = RandomJoints(rng);
      qd[i] = Vec3(speed(rng), speed(rng), speed(rng));
      qdd[i] = Vec3(accel(rng), accel(rng), accel(rng));
      SetLimb(i, q[i], qd[i]);
    }
    mj_forward(model_.get(), data_.get());
    for (int k = 0; k < model_->nv; ++k) data_->qacc[k] = 0.0;
    for (int i = 0; i < kNumLimbs; ++i) {
      const auto joints = LimbJoints(i);
      for (int a = 0; a < 3; ++a) data_->qacc[DofAddress(joints[a])] = qdd[i][a];
    }
    mj_rnePostConstraint(model_.get(), data_.get());
    const Mat3 R = R_WB();
    for (int i = 0; i < kNumLimbs; ++i) {
      const int body = model_->jnt_bodyid[JointId(LimbJoints(i)[0])];
      const mjtNum* w = data_->cfrc_int + 6 * body;   // [moment; force] about subtree_com[root]
      const Vec3 m_c(w[0], w[1], w[2]), f(w[3], w[4], w[5]);
      const mjtNum* c_ptr = data_->subtree_com + 3 * model_->body_rootid[body];
      const Vec3 c(c_ptr[0], c_ptr[1], c_ptr[2]);
      const Vec3 h = p_WB() + R * params_.kinematics().p_BH(i);
      const Vec3 m_h = m_c + (c - h).cross(f);
      const LegDynamics::HipWrench ours = dyn_->MotionHipWrench(i, q[i], qd[i], qdd[i]);
      ASSERT_LT((R * ours.f_B_n - f).cwiseAbs().maxCoeff(), test::kDynamicsTol)
          << "limb " << i << " ours " << (R * ours.f_B_n).transpose() << " mujoco " << f.transpose();
      ASSERT_LT((R * ours.n_B_nm - m_h).cwiseAbs().maxCoeff(), test::kDynamicsTol)
          << "limb " << i << " ours " << (R * ours.n_B_nm).transpose() << " mujoco " << m_h.transpose();
    }
  }
}

TEST_P(LegDynamicsTest, GravityAloneEqualsMujocoBiasAtRest) {
  std::mt19937 rng(12);
  for (int n = 0; n < 200; ++n) {
    mj_resetData(model_.get(), data_.get());
    SetRandomBase(rng);
    std::array<Vec3, kNumLimbs> q;
    for (int i = 0; i < kNumLimbs; ++i) {
      q[i] = RandomJoints(rng);
      SetLimb(i, q[i]);
    }
    mj_forward(model_.get(), data_.get());
    const Vec3 g_B = GravityInBody(R_WB());
    for (int i = 0; i < kNumLimbs; ++i) {
      const auto joints = LimbJoints(i);
      Vec3 bias_mj;
      for (int a = 0; a < 3; ++a) bias_mj[a] = data_->qfrc_bias[DofAddress(joints[a])];
      const Vec3 G = dyn_->Gravity(i, q[i], g_B);
      ASSERT_LT((G - bias_mj).cwiseAbs().maxCoeff(), test::kDynamicsTol) << "limb " << i;
    }
  }
  // Not trivially zero: with the femur horizontal and the body level the pitch joint holds
  // the limb's moment about it.
  const Vec3 G = dyn_->Gravity(0, Vec3::Zero(), Vec3(0, 0, -kGravity));
  EXPECT_GT(std::abs(G[1]), 1.0);
}

// Deployed wings change the tibia's inertia: compare with MuJoCo at the same wing angle.
TEST_P(LegDynamicsTest, DeployedWingsEqualMujoco) {
  std::mt19937 rng(13);
  std::vector<mjtNum> M(model_->nv * model_->nv);
  const double w = 1.1;
  for (int n = 0; n < 50; ++n) {
    mj_resetData(model_.get(), data_.get());
    SetRandomBase(rng);
    const Vec3 q = RandomJoints(rng);
    SetLimb(2, q);
    data_->qpos[QposAddress("limb3_wing_a")] = w;
    data_->qpos[QposAddress("limb3_wing_b")] = w;
    mj_forward(model_.get(), data_.get());
    mj_fullM(model_.get(), M.data(), data_->qM);
    const auto joints = LimbJoints(2);
    Mat3 H_mj;
    Vec3 bias_mj;
    for (int a = 0; a < 3; ++a) {
      const int da = DofAddress(joints[a]);
      bias_mj[a] = data_->qfrc_bias[da];
      for (int b = 0; b < 3; ++b) H_mj(a, b) = M[da * model_->nv + DofAddress(joints[b])];
    }
    EXPECT_LT((dyn_->MassMatrix(q, w) - H_mj).cwiseAbs().maxCoeff(), test::kDynamicsTol);
    EXPECT_LT((dyn_->MassMatrix(2, q, w) - H_mj).cwiseAbs().maxCoeff(), test::kDynamicsTol);
    EXPECT_LT((dyn_->Gravity(2, q, GravityInBody(R_WB()), w) - bias_mj).cwiseAbs().maxCoeff(),
              test::kDynamicsTol);
  }
}

// The knee actuator drives the tendon q2 + q3: its moment row on the limb's dofs is the
// third row of T, i.e. the columns of T^T; yaw and pitch motors are direct.
TEST_P(LegDynamicsTest, ActuatorMomentsAreTheBeltTransmission) {
  mj_forward(model_.get(), data_.get());
  const Mat3 T = MotorTransmission();
  for (int i = 0; i < kNumLimbs; ++i) {
    const auto joints = LimbJoints(i);
    for (int a = 0; a < 3; ++a) {
      const int act = mj_name2id(model_.get(), mjOBJ_ACTUATOR, joints[a].c_str());
      ASSERT_GE(act, 0) << joints[a];
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(data_->actuator_moment[act * model_->nv + DofAddress(joints[j])], T(a, j),
                    test::kTransmissionTol) << joints[a] << " on " << joints[j];
    }
  }
  // tau_joint = T^T tau_motor, and the maps are mutual inverses.
  const Vec3 tau_m(1.5, -2.0, 3.0);
  EXPECT_LT((MotorToJointTorques(tau_m) - T.transpose() * tau_m).norm(), test::kTransmissionTol);
  EXPECT_LT((JointToMotorTorques(MotorToJointTorques(tau_m)) - tau_m).norm(), test::kTransmissionTol);
  const Vec3 q(0.2, -0.4, 1.1);
  EXPECT_LT((JointToMotorAngles(q) - T * q).norm(), test::kTransmissionTol);
  EXPECT_LT((MotorToJointAngles(JointToMotorAngles(q)) - q).norm(), test::kTransmissionTol);
}

INSTANTIATE_TEST_SUITE_P(Robots, LegDynamicsTest,
                         ::testing::Values("alphred2", "alphred2_heavy_feet"));

// D (4.10): the feed-forward torque makes the foot accelerate as asked, checked against
// MuJoCo-free forward dynamics qdd = H^{-1}(tau - C qd - G) and xdd = J qdd + Jdot qd.
TEST(LegDynamicsFeedForward, ProducesTheReferenceFootAcceleration) {
  const RobotModel params = LoadRobotModel(test::RobotDir("alphred2"));
  const LegDynamics dyn(params);
  const LegKinematics& kin = dyn.kinematics();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    const int limb = n % kNumLimbs;
    const Vec3 q(0.5 * u(rng), 0.6 + 0.3 * u(rng), 1.2 + 0.5 * u(rng));
    const Vec3 qd(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const Vec3 xdd_ref(5 * u(rng), 5 * u(rng), 5 * u(rng));
    const Vec3 g_B(u(rng), u(rng), -kGravity);
    Vec3 tau;
    ASSERT_EQ(dyn.FeedForwardTorque(limb, q, qd, xdd_ref, g_B, &tau), FeedForwardStatus::kOk);
    const LegDynamicsTerms t = dyn.Terms(limb, q, qd, g_B);
    const Vec3 qdd = t.H.ldlt().solve(tau - t.Cqd - t.G);
    const Vec3 xdd = kin.Jacobian(limb, q) * qdd + kin.JacobianDot(limb, q, qd) * qd;
    ASSERT_LT((xdd - xdd_ref).norm(), 1e-9);
  }
  // Straight knee and foot on the yaw axis direction: J is singular; compensation only.
  Vec3 tau;
  const Vec3 q(0.0, 0.3, 0.0), qd(0.1, 0.2, 0.3), g_B(0, 0, -kGravity);
  EXPECT_EQ(dyn.FeedForwardTorque(0, q, qd, Vec3(1, 2, 3), g_B, &tau),
            FeedForwardStatus::kSingularJacobian);
  const LegDynamicsTerms t = dyn.Terms(0, q, qd, g_B);
  EXPECT_LT((tau - t.Cqd - t.G).norm(), test::kDynamicsTol);
  // D (4.5) M is the diagonal of H.
  const Mat3 M = dyn.SwingScaling(0, q);
  EXPECT_LT((M.diagonal() - t.H.diagonal()).norm(), test::kDynamicsTol);
  EXPECT_EQ((M - Mat3(M.diagonal().asDiagonal())).norm(), 0.0);
  // A limb without wings (the manipulation pair, D 5): the wing angle changes nothing, and
  // its swing scaling is lighter than a winged limb's.
  const int bare = 1;
  EXPECT_EQ((dyn.MassMatrix(bare, q, 0.0) - dyn.MassMatrix(bare, q, 1.5)).norm(), 0.0);
  EXPECT_LT(dyn.SwingScaling(bare, q)(2, 2), dyn.SwingScaling(0, q)(2, 2));
}

}  // namespace
}  // namespace alphred
