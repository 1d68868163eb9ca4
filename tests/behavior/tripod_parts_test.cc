// The tripod mode's parts against independent references: the whole-body CoM and the
// free limb's J^T force mapping and gravity against MuJoCo's own functions (subtree_com,
// mj_jacSite, mj_applyFT, qfrc_bias) and finite differences; the stance force QP against the
// closed-form least squares and a KKT certificate.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "behavior/free_limb_control.h"
#include "behavior/stance_force_qp.h"
#include "behavior/whole_body_com.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"

namespace alphred {
namespace {

RobotModel Alphred2() { return LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2"); }

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// The robot's MJCF in MuJoCo, body at the origin level, limbs at q.
class MjRobot {
 public:
  explicit MjRobot(const RobotModel& p) {
    char error[1000] = "";
    m_.reset(mj_loadXML(p.mjcf_path.c_str(), nullptr, error, sizeof(error)));
    if (!m_) throw std::runtime_error(error);
    d_.reset(mj_makeData(m_.get()));
    for (int i = 0; i < kNumLimbs; ++i) {
      const std::string limb = p.limbs[i].name;
      const char* names[3] = {"_hip_yaw", "_hip_pitch", "_knee"};
      for (int j = 0; j < 3; ++j) {
        const int id = mj_name2id(m_.get(), mjOBJ_JOINT, (limb + names[j]).c_str());
        qpos_[3 * i + j] = m_->jnt_qposadr[id];
        dof_[3 * i + j] = m_->jnt_dofadr[id];
      }
      site_[i] = mj_name2id(m_.get(), mjOBJ_SITE, (limb + "_foot").c_str());
      tibia_[i] = mj_name2id(m_.get(), mjOBJ_BODY, (limb + "_tibia").c_str());
    }
    body_ = mj_name2id(m_.get(), mjOBJ_BODY, "body");
  }
  void Set(const JointVector& q) {
    mj_resetData(m_.get(), d_.get());
    d_->qpos[0] = d_->qpos[1] = 0.0;
    d_->qpos[2] = 0.4;
    for (int k = 0; k < kNumJoints; ++k) d_->qpos[qpos_[k]] = q[k];
    mj_forward(m_.get(), d_.get());
  }
  const mjModel* m() const { return m_.get(); }
  mjData* d() { return d_.get(); }
  int dof(int k) const { return dof_[k]; }
  int site(int i) const { return site_[i]; }
  int tibia(int i) const { return tibia_[i]; }
  int body() const { return body_; }

 private:
  std::unique_ptr<mjModel, MjDeleter> m_;
  std::unique_ptr<mjData, MjDeleter> d_;
  std::array<int, kNumJoints> qpos_{}, dof_{};
  std::array<int, kNumLimbs> site_{}, tibia_{};
  int body_ = -1;
};

JointVector RandomPose(const RobotModel& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> yaw(-1.2, 1.2), pitch(-0.6, 1.2), knee(0.3, 2.2);
  JointVector q;
  for (int i = 0; i < kNumLimbs; ++i) q.segment<3>(3 * i) = Vec3(yaw(rng), pitch(rng), knee(rng));
  (void)p;
  return q;
}

TEST(WholeBodyCom, MatchesMujocosSubtreeCom) {
  const RobotModel p = Alphred2();
  MjRobot mj(p);
  const WholeBodyCom com(p);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = RandomPose(p, rng);
    mj.Set(q);
    // The body is level at (0, 0, 0.4): p_BC = subtree_com - (0, 0, 0.4).
    const Vec3 expected = Vec3(mj.d()->subtree_com + 3 * mj.body()) - Vec3(0, 0, 0.4);
    EXPECT_LT((com.InBody(q) - expected).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(FreeLimbControl, JacobianMatchesMujocoAndFiniteDifferences) {
  const RobotModel p = Alphred2();
  MjRobot mj(p);
  const LegKinematics& kin = p.kinematics();
  std::mt19937 rng(5);
  std::vector<mjtNum> jacp(3 * mj.m()->nv);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector q = RandomPose(p, rng);
    mj.Set(q);
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 qi = q.segment<3>(3 * i);
      const Mat3 J = kin.Jacobian(i, qi);
      mj_jacSite(mj.m(), mj.d(), jacp.data(), nullptr, mj.site(i));
      Mat3 J_mj;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) J_mj(r, c) = jacp[r * mj.m()->nv + mj.dof(3 * i + c)];
      EXPECT_LT((J - J_mj).cwiseAbs().maxCoeff(), 1e-9) << "limb " << i;
      // Central differences, tolerance ~ sqrt(eps) scale.
      constexpr double h = 1e-6;
      Mat3 J_fd;
      for (int c = 0; c < 3; ++c) {
        Vec3 dq = Vec3::Zero();
        dq[c] = h;
        J_fd.col(c) = (kin.FootPosition(i, qi + dq) - kin.FootPosition(i, qi - dq)) / (2 * h);
      }
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-7) << "limb " << i;
    }
  }
}

TEST(FreeLimbControl, PushAlongTheAxisIsJTransposeFPlusGravityAsMujocoMapsIt) {
  // At rest with the foot on its position target, the hybrid law's torque is J^T (F n) + G:
  // MuJoCo's mj_applyFT maps the same force at the foot into the limb's joint torques, and
  // its bias force at rest is the gravity torque.
  const RobotModel p = Alphred2();
  MjRobot mj(p);
  const FreeLimbController ctl(p);
  const LegKinematics& kin = p.kinematics();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<mjtNum> qfrc(mj.m()->nv);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector q = RandomPose(p, rng);
    mj.Set(q);
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 qi = q.segment<3>(3 * i);
      FreeLimbTarget target;
      target.position.p_m = kin.FootPosition(i, qi);
      target.force_axis = true;
      target.n_B = Vec3(u(rng), u(rng), u(rng)).normalized();
      target.force_n = 60.0;
      const FreeLimbTorque out = ctl.Compute(i, qi, Vec3::Zero(), target, FreeLimbGains{}, Vec3(0, 0, -kGravity));
      mjtNum force[3], torque[3] = {0, 0, 0}, point[3];
      const Vec3 f = target.force_n * target.n_B;
      for (int k = 0; k < 3; ++k) {
        force[k] = f[k];
        point[k] = mj.d()->site_xpos[3 * mj.site(i) + k];
      }
      std::fill(qfrc.begin(), qfrc.end(), 0.0);
      mj_applyFT(mj.m(), mj.d(), force, torque, point, mj.tibia(i), qfrc.data());
      for (int j = 0; j < 3; ++j) {
        const double gravity = mj.d()->qfrc_bias[mj.dof(3 * i + j)];
        EXPECT_NEAR(out.tau_nm[j], qfrc[mj.dof(3 * i + j)] + gravity, 1e-6) << "limb " << i << " joint " << j;
      }
      EXPECT_LT((out.f_B_n - f).norm(), 1e-9);
    }
  }
}

// Across the force axis the free limb is D (4.5) with M = diag(H(q)), H the limb's joint-space
// inertia. The reference H is MuJoCo's own (mj_fullM: the limb's block of the robot's mass
// matrix, armature included, which is the limb's inertia with its hip held), not the
// project's LegDynamics: that is what the law scales by, so a model change that moves one and
// not the other (the wings, now on the biped pair only; limb 4 here has none) fails here.
TEST(FreeLimbControl, PositionIsHeldAcrossTheAxisOnly) {
  // A position error along n changes nothing (force control there); across n it is D (4.5).
  const RobotModel p = Alphred2();
  const FreeLimbController ctl(p);
  const LegKinematics& kin = p.kinematics();
  constexpr int kLimb = 3;   // front right: the tripod's free limb (robot.yaml's tripod pose)
  const Vec3 q(0.2, 0.4, 1.2);
  FreeLimbTarget t;
  t.force_axis = true;
  t.n_B = Vec3(1, 0, 0);
  t.force_n = 30.0;
  t.position.p_m = kin.FootPosition(kLimb, q) + Vec3(0.05, 0, 0);
  const FreeLimbTorque along = ctl.Compute(kLimb, q, Vec3::Zero(), t, FreeLimbGains{}, Vec3(0, 0, -kGravity));
  EXPECT_LT((along.f_B_n - Vec3(30.0, 0, 0)).norm(), 1e-9);
  t.position.p_m = kin.FootPosition(kLimb, q) + Vec3(0, 0.01, 0);
  const FreeLimbTorque across = ctl.Compute(kLimb, q, Vec3::Zero(), t, FreeLimbGains{}, Vec3(0, 0, -kGravity));
  MjRobot mj(p);
  JointVector q_all = JointVector::Zero();
  q_all.segment<3>(3 * kLimb) = q;
  mj.Set(q_all);
  const int nv = mj.m()->nv;
  std::vector<mjtNum> M(static_cast<std::size_t>(nv) * nv);
  mj_fullM(mj.m(), M.data(), mj.d()->qM);
  const int pitch = mj.dof(3 * kLimb + 1);
  const double H_pitch = M[static_cast<std::size_t>(pitch) * nv + pitch];   // D (4.5)'s M_yy
  const double k_y = FreeLimbGains{}.position.kp.y() * H_pitch;
  EXPECT_NEAR(across.f_B_n.x(), 30.0, 1e-9);
  EXPECT_NEAR(across.f_B_n.y(), k_y * 0.01, 1e-6);
}

// KKT certificate of a convex QP min 1/2 f'Hf + g'f s.t. G f <= h at f: feasible, and the
// gradient balanced by non-negative multipliers of the active rows (sufficient for optimality).
struct Kkt {
  double max_violation = 0.0;   // max(G f - h)
  double stationarity = 0.0;    // |H f + g + G_A' lam|
  double min_multiplier = 0.0;
  int active = 0;
};

Kkt Certify(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& G, const Eigen::VectorXd& h,
            const Eigen::VectorXd& f) {
  Kkt k;
  const Eigen::VectorXd r = G * f - h;
  k.max_violation = r.maxCoeff();
  std::vector<int> act;
  for (int i = 0; i < r.size(); ++i)
    if (r[i] > -1e-5) act.push_back(i);
  k.active = static_cast<int>(act.size());
  const Eigen::VectorXd grad = H * f + g;
  if (act.empty()) {
    k.stationarity = grad.norm();
    return k;
  }
  Eigen::MatrixXd GA(act.size(), G.cols());
  for (std::size_t a = 0; a < act.size(); ++a) GA.row(a) = G.row(act[a]);
  const Eigen::VectorXd lam = GA.transpose().colPivHouseholderQr().solve(-grad);
  k.stationarity = (grad + GA.transpose() * lam).norm();
  k.min_multiplier = lam.minCoeff();
  return k;
}

TEST(StanceForceQp, ReachesAFeasibleWrenchExactly) {
  StanceForceQp qp;
  std::array<StanceFoot, kNumLimbs> feet{};
  const double a[3] = {0.26, 2.36, 4.45};
  for (int i = 0; i < 3; ++i) {
    feet[i].stance = true;
    feet[i].r_W_m = Vec3(0.4 * std::cos(a[i]), 0.4 * std::sin(a[i]), -0.38);
    feet[i].fz_min_n = 10.0;
    feet[i].fz_max_n = 200.0;
  }
  Vec6 w;
  w << 20.0, -5.0, 172.0, 1.0, -2.0, 0.5;
  const StanceForceResult r = qp.Solve(feet, w);
  ASSERT_TRUE(r.ok);
  // No constraint binds: the regularized least squares (A'SA + alpha I)^-1 A'S w.
  const StanceForceConfig c;
  Eigen::Matrix<double, 6, 9> A = Eigen::Matrix<double, 6, 9>::Zero();
  for (int i = 0; i < 3; ++i) {
    const Vec3& p = feet[i].r_W_m;
    A.block<3, 3>(0, 3 * i).setIdentity();
    Mat3 hat;
    hat << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    A.block<3, 3>(3, 3 * i) = hat;
  }
  Vec6 s;
  s << 1, 1, 1, c.moment_weight, c.moment_weight, c.moment_weight;
  const Eigen::Matrix<double, 9, 9> H = A.transpose() * s.asDiagonal() * A + c.alpha * Eigen::Matrix<double, 9, 9>::Identity();
  const Eigen::Matrix<double, 9, 1> f_ls = H.ldlt().solve(A.transpose() * s.asDiagonal() * w);
  for (int i = 0; i < 3; ++i) EXPECT_LT((r.f_W_n[i] - f_ls.segment<3>(3 * i)).norm(), 1e-6);
  EXPECT_LT(r.wrench_error.norm(), 1e-2);   // alpha |f| / s: within 0.01 of the wrench
  EXPECT_EQ(r.f_W_n[3].norm(), 0.0);
}

TEST(StanceForceQp, IsOptimalAndInsideTheConeWhenFrictionBinds) {
  const StanceForceConfig config;
  StanceForceQp qp(config);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::array<StanceFoot, kNumLimbs> feet{};
    for (int i = 0; i < 3; ++i) {
      const double ang = 2.1 * i + 0.3 * u(rng);
      feet[i].stance = true;
      feet[i].r_W_m = Vec3(0.4 * std::cos(ang), 0.4 * std::sin(ang), -0.38 + 0.02 * u(rng));
      feet[i].fz_min_n = 10.0;
      feet[i].fz_max_n = 200.0;
    }
    Vec6 w;   // more sideways force than the pyramid gives: friction binds
    w << 90.0 + 20 * u(rng), 40.0 * u(rng), 172.0, 10.0 * u(rng), 10.0 * u(rng), 5.0 * u(rng);
    const StanceForceResult r = qp.Solve(feet, w);
    ASSERT_TRUE(r.ok);
    // The same problem, dense, for the enumeration.
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 9);
    for (int i = 0; i < 3; ++i) {
      const Vec3& p = feet[i].r_W_m;
      A.block(0, 3 * i, 3, 3).setIdentity();
      Mat3 hat;
      hat << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
      A.block(3, 3 * i, 3, 3) = hat;
    }
    Eigen::VectorXd s(6);
    s << 1, 1, 1, config.moment_weight, config.moment_weight, config.moment_weight;
    const Eigen::MatrixXd H = A.transpose() * s.asDiagonal() * A + config.alpha * Eigen::MatrixXd::Identity(9, 9);
    const Eigen::VectorXd g = -(A.transpose() * s.asDiagonal() * Eigen::VectorXd(w));
    // The octagonal pyramid, inscribed in the cone: faces at 0, 45, 90, 135 degrees.
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(30, 9);
    Eigen::VectorXd h = Eigen::VectorXd::Zero(30);
    for (int i = 0, row = 0; i < 3; ++i) {
      for (int face = 0; face < 4; ++face)
        for (double sign : {1.0, -1.0}) {
          G(row, 3 * i) = sign * std::cos(face * M_PI / 4);
          G(row, 3 * i + 1) = sign * std::sin(face * M_PI / 4);
          G(row, 3 * i + 2) = -std::cos(M_PI / 8) * config.mu;
          ++row;
        }
      G(row, 3 * i + 2) = -1.0;
      h[row++] = -config.fz_min_n;
      G(row, 3 * i + 2) = 1.0;
      h[row++] = config.fz_max_n;
    }
    Eigen::VectorXd f(9);
    for (int i = 0; i < 3; ++i) f.segment<3>(3 * i) = r.f_W_n[i];
    const Kkt k = Certify(H, g, G, h, f);
    EXPECT_LT(k.max_violation, 1e-6) << "trial " << trial;
    EXPECT_LT(k.stationarity, 1e-4 * (1.0 + g.norm())) << "trial " << trial;
    EXPECT_GT(k.min_multiplier, -1e-6) << "trial " << trial;
    EXPECT_GT(k.active, 0) << "friction binds";
    // Every force inside the true cone |f_xy| <= mu f_z.
    for (int i = 0; i < 3; ++i)
      EXPECT_LE(r.f_W_n[i].head<2>().norm(), config.mu * r.f_W_n[i].z() + 1e-6);
  }
}

}  // namespace
}  // namespace alphred
