// LegKinematics against MuJoCo's own kinematics, finite differences and the round trip.
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "testing/mujoco_fixture.h"
#include "tolerances.h"

namespace alphred {
namespace {

using test::MujocoTest;

class LegKinematicsTest : public MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    params_ = LoadRobotModel(test::RobotDir("alphred2"));
    kin_ = &params_.kinematics();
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
  const LegKinematics* kin_ = nullptr;   // params_'s
};

TEST_F(LegKinematicsTest, FootPositionEqualsMujocoFootSites) {
  Load(params_.mjcf_path);
  std::mt19937 rng(1);
  std::array<int, kNumLimbs> site{};
  for (int i = 0; i < kNumLimbs; ++i) {
    site[i] = mj_name2id(model_.get(), mjOBJ_SITE, (params_.limbs[i].name + "_foot").c_str());
    ASSERT_GE(site[i], 0);
  }
  double worst = 0.0;
  for (int n = 0; n < test::kNumSamples; ++n) {
    SetRandomBase(rng);
    std::array<Vec3, kNumLimbs> q;
    for (int i = 0; i < kNumLimbs; ++i) {
      q[i] = RandomJoints(rng);
      SetLimb(i, q[i]);
    }
    mj_kinematics(model_.get(), data_.get());
    const Mat3 R_WB = this->R_WB();
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 p_WF(data_->site_xpos[3 * site[i]], data_->site_xpos[3 * site[i] + 1],
                      data_->site_xpos[3 * site[i] + 2]);
      const Vec3 p_BF_mujoco = R_WB.transpose() * (p_WF - p_WB());
      const Vec3 p_BF = kin_->FootPosition(i, q[i]);
      worst = std::max(worst, (p_BF - p_BF_mujoco).norm());
      ASSERT_LT((p_BF - p_BF_mujoco).norm(), test::kFkTolM)
          << "limb " << i << " q " << q[i].transpose() << " sample " << n;
      // The limb-frame form is the same point.
      const Vec3 p_LF = kin_->FootPositionLimb(q[i]);
      ASSERT_LT((kin_->p_BH(i) + kin_->R_BL(i) * p_LF - p_BF).norm(), test::kFkTolM);
    }
  }
  RecordProperty("worst_fk_error_m", std::to_string(worst));
}

TEST_F(LegKinematicsTest, JacobianEqualsFiniteDifferences) {
  std::mt19937 rng(2);
  const double h = test::kFdStep;
  for (int n = 0; n < test::kNumSamples; ++n) {
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 q = RandomJoints(rng);
      const Mat3 J = kin_->Jacobian(i, q);
      Mat3 J_fd;
      for (int j = 0; j < 3; ++j) {
        const Vec3 dq = h * Vec3::Unit(j);
        J_fd.col(j) = (kin_->FootPosition(i, q + dq) - kin_->FootPosition(i, q - dq)) / (2 * h);
      }
      ASSERT_LT((J - J_fd).cwiseAbs().maxCoeff(), test::kFdTol) << "limb " << i << " q " << q.transpose();
    }
  }
}

// A second, independent reference for J: MuJoCo's site Jacobian on the limb's dofs, rotated
// into the body frame (the base does not move, so d p_BF / dq = R_WB^T d p_WF / dq).
TEST_F(LegKinematicsTest, JacobianEqualsMujocoSiteJacobian) {
  Load(params_.mjcf_path);
  std::mt19937 rng(5);
  std::vector<mjtNum> jacp(3 * model_->nv);
  for (int n = 0; n < 100; ++n) {
    SetRandomBase(rng);
    std::array<Vec3, kNumLimbs> q;
    for (int i = 0; i < kNumLimbs; ++i) {
      q[i] = RandomJoints(rng);
      SetLimb(i, q[i]);
    }
    mj_kinematics(model_.get(), data_.get());
    mj_comPos(model_.get(), data_.get());
    const Mat3 R_WB = this->R_WB();
    for (int i = 0; i < kNumLimbs; ++i) {
      const int site = mj_name2id(model_.get(), mjOBJ_SITE, (params_.limbs[i].name + "_foot").c_str());
      mj_jacSite(model_.get(), data_.get(), jacp.data(), nullptr, site);
      const auto joints = LimbJoints(i);
      Mat3 J_W;
      for (int r = 0; r < 3; ++r)
        for (int j = 0; j < 3; ++j) J_W(r, j) = jacp[r * model_->nv + DofAddress(joints[j])];
      ASSERT_LT((kin_->Jacobian(i, q[i]) - R_WB.transpose() * J_W).cwiseAbs().maxCoeff(), test::kFkTolM)
          << "limb " << i << " q " << q[i].transpose();
    }
  }
}

TEST_F(LegKinematicsTest, JacobianDotEqualsFiniteDifferencesAlongQd) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(-10.0, 10.0);
  const double h = test::kFdStep;
  for (int n = 0; n < test::kNumSamples; ++n) {
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 q = RandomJoints(rng);
      const Vec3 qd(speed(rng), speed(rng), speed(rng));
      // dJ/dt = d/ds J(q + s qd) at s = 0.
      const Mat3 Jd_fd = (kin_->Jacobian(i, q + h * qd) - kin_->Jacobian(i, q - h * qd)) / (2 * h);
      const Mat3 Jd = kin_->JacobianDot(i, q, qd);
      // The derivative scales with |qd| (up to 10 rad/s): compare relative to it.
      ASSERT_LT((Jd - Jd_fd).cwiseAbs().maxCoeff(), test::kFdTol * std::max(1.0, qd.squaredNorm()))
          << "limb " << i << " q " << q.transpose() << " qd " << qd.transpose();
    }
  }
}

TEST_F(LegKinematicsTest, InverseOfForwardIsIdentityOnTheBranch) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> yaw(-M_PI / 2 + 1e-6, M_PI / 2 - 1e-6);
  std::uniform_real_distribution<double> pitch(params_.joint_limits.hip_pitch.lo_rad,
                                               params_.joint_limits.hip_pitch.hi_rad);
  std::uniform_real_distribution<double> knee(0.05, params_.joint_limits.knee.hi_rad);
  for (int n = 0; n < test::kNumSamples; ++n) {
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 q(yaw(rng), pitch(rng), knee(rng));
      Vec3 q_ik;
      const IkStatus status = kin_->InverseKinematics(i, kin_->FootPosition(i, q), &q_ik);
      ASSERT_EQ(status, IkStatus::kOk) << "limb " << i << " q " << q.transpose();
      ASSERT_LT((q_ik - q).cwiseAbs().maxCoeff(), test::kIkTolRad)
          << "limb " << i << " q " << q.transpose() << " ik " << q_ik.transpose();
    }
  }
}

TEST_F(LegKinematicsTest, UnreachableTargetsReturnNearestFiniteConfiguration) {
  const double l0 = params_.link_lengths.yaw_to_pitch_m;
  const double reach = params_.link_lengths.femur_m + params_.link_lengths.tibia_m;
  for (int i = 0; i < kNumLimbs; ++i) {
    // Too far, in front of and below the hip: the nearest point is on the ray from the
    // hip-pitch axis with the knee straight.
    const Vec3 p_LF_far(0.9, 0.3, -0.6);
    Vec3 q;
    const Vec3 p_BF_far = kin_->p_BH(i) + kin_->R_BL(i) * p_LF_far;
    ASSERT_EQ(kin_->InverseKinematics(i, p_BF_far, &q), IkStatus::kUnreachable);
    ASSERT_TRUE(q.allFinite());
    const double yaw = std::atan2(p_LF_far.y(), p_LF_far.x());
    const Vec3 p_pitch(l0 * std::cos(yaw), l0 * std::sin(yaw), 0.0);
    const Vec3 reached = kin_->FootPositionLimb(q) - p_pitch;
    const Vec3 wanted = p_LF_far - p_pitch;
    EXPECT_NEAR(reached.norm(), reach, test::kIkTolRad);
    EXPECT_LT((reached.normalized() - wanted.normalized()).norm(), test::kIkTolRad);

    // On the yaw axis (q1 undetermined), at the hip-pitch axis (q2 undetermined), and
    // non-finite-looking extremes: always kUnreachable and finite.
    for (const Vec3& p_LF : {Vec3(0.0, 0.0, -0.3), Vec3(l0, 0.0, 0.0), Vec3(0.0, 0.0, 5.0),
                             Vec3(-3.0, 2.0, 1.0), Vec3(1e-12, -1e-12, -0.4)}) {
      Vec3 q_out(NAN, NAN, NAN);
      EXPECT_EQ(kin_->InverseKinematicsLimb(p_LF, &q_out), IkStatus::kUnreachable) << p_LF.transpose();
      EXPECT_TRUE(q_out.allFinite()) << p_LF.transpose();
      for (int j = 0; j < 3; ++j) EXPECT_TRUE(params_.joint_limits.Limb(j).Contains(q_out[j]));
    }
  }
}

TEST_F(LegKinematicsTest, SolutionsOutsideJointLimitsAreClamped) {
  const JointLimits& lim = params_.joint_limits;
  // Branch solutions with the hip pitch, then the knee, past their limits.
  for (const Vec3& q : {Vec3(0.3, lim.hip_pitch.hi_rad + 0.1, 0.4),
                        Vec3(-0.2, lim.hip_pitch.lo_rad - 0.1, 0.8),
                        Vec3(0.1, 0.2, lim.knee.hi_rad + 0.1)}) {
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 q_out;
      ASSERT_EQ(kin_->InverseKinematics(i, kin_->FootPosition(i, q), &q_out), IkStatus::kJointLimit)
          << q.transpose();
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(q_out[j], lim.Limb(j).Clamp(q[j]), test::kIkTolRad) << q.transpose();
    }
  }
}

TEST_F(LegKinematicsTest, EveryModeNominalFootPositionIsReachable) {
  for (const std::string robot : {"alphred2", "alphred2_heavy_feet"}) {
    const RobotModel params = LoadRobotModel(test::RobotDir(robot));
    const LegKinematics& kin = params.kinematics();
    for (const ModePoseId m : kModePoseIds) {
      const ModePose& pose = params.mode_pose(m);
      for (int i = 0; i < kNumLimbs; ++i) {
        Vec3 q;
        ASSERT_EQ(kin.InverseKinematics(i, pose.foot_pos_B_m[i], &q), IkStatus::kOk)
            << robot << " " << pose.name << " limb " << i;
        EXPECT_LT((kin.FootPosition(i, q) - pose.foot_pos_B_m[i]).norm(), test::kFkTolM);
      }
    }
  }
}

}  // namespace
}  // namespace alphred
