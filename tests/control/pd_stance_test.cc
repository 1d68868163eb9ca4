#include "control/pd_stance.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/so3.h"
#include "model/leg_dynamics.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "tolerances.h"

namespace alphred {
namespace {

// Tolerances of this file (tolerances.h holds the shared ones): forces are sums of gains of
// order 1e3 times lengths and angles of order 0.1-0.4, torques J^T f with |J| ~ 0.5 m and
// |f| ~ 40 N, so rounding is ~1e-13 of them; 1e-9 is far above rounding and far below any
// missing or wrongly signed term (>= 1 N or N m).
constexpr double kForceTolN = 1e-9;
constexpr double kTorqueTolNm = 1e-9;

const RobotModel& Params() {
  static const RobotModel params = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return params;
}

// A body at the dynamic pose's nominal height, all four legs in ST at the nominal feet.
struct Fixture {
  Fixture() : kin(Params().kinematics()) {
    const ModePose& pose = Params().mode_pose(ModePoseId::kDynamic);
    s.height_des_m = pose.base_height_m;
    s.p_WB_m = Vec3(0, 0, pose.base_height_m);
    for (int i = 0; i < kNumLimbs; ++i) {
      EXPECT_EQ(kin.InverseKinematics(i, pose.foot_pos_B_m[i], &s.q[i]), IkStatus::kOk);
      s.qd[i].setZero();
      s.limb[i] = &limbs[i];   // default state ST: stance-owned
      s.p_WF_m[i] = s.p_WB_m + pose.foot_pos_B_m[i];
    }
  }
  const LegKinematics& kin;
  std::array<LimbStateMachine, kNumLimbs> limbs;
  LocomotionState s;
};

TEST(PdStance, NameIsPd) {
  PdStance pd(Params(), PdStanceConfig{});
  EXPECT_STREQ(pd.name(), "pd");
}

TEST(PdStance, LevelAtNominalHeightWithZeroCommandGivesJTransposeOfTheWeightShare) {
  Fixture fx;
  PdStance pd(Params(), PdStanceConfig{});
  std::array<Vec3, kNumLimbs> tau{};
  for (double t : {0.0, 0.001}) {   // the first call latches the targets, the second moves them
    fx.s.t_s = t;
    pd.Compute(fx.s, &tau);
    const Vec3 f(0.0, 0.0, -Params().total_mass_kg * kGravity / kNumLimbs);
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 expected = fx.kin.Jacobian(i, fx.s.q[i]).transpose() * f;
      EXPECT_LE((tau[i] - expected).norm(), kTorqueTolNm) << "limb " << i << " t " << t;
      EXPECT_GT(expected.norm(), 1.0);   // not trivially zero
      EXPECT_LE(std::abs(pd.leg(i).dz_height_n), kForceTolN);
      EXPECT_LE(std::abs(pd.leg(i).dz_attitude_n), test::kExactTol);
    }
  }
}

TEST(PdStance, WeightIsSharedAmongTheStanceOwnedLegsOnly) {
  Fixture fx;
  LimbStateMachine swinging;
  swinging.Reset(LimbState::kSwing, 0.0, fx.s.p_WF_m[1]);
  ASSERT_FALSE(swinging.output().stance_owned);
  fx.s.limb[1] = &swinging;
  PdStance pd(Params(), PdStanceConfig{});
  std::array<Vec3, kNumLimbs> tau{};
  tau[1] = Vec3(1.0, 2.0, 3.0);
  pd.Compute(fx.s, &tau);
  EXPECT_EQ(tau[1], Vec3(1.0, 2.0, 3.0));   // not owned: untouched
  EXPECT_NEAR(pd.leg(0).f_ff_B_n.z(), -Params().total_mass_kg * kGravity / 3.0, kForceTolN);
}

TEST(PdStance, SignPatternFollowsTheLimbPositions) {
  PdStance pd(Params(), PdStanceConfig{});
  // limb1 +x+y, limb2 -x+y, limb3 -x-y, limb4 +x-y.
  EXPECT_EQ(pd.attitude_signs(0), Vec2(1, -1));
  EXPECT_EQ(pd.attitude_signs(1), Vec2(1, 1));
  EXPECT_EQ(pd.attitude_signs(2), Vec2(-1, 1));
  EXPECT_EQ(pd.attitude_signs(3), Vec2(-1, -1));
}

// Positive roll lifts the +y side. The correction must shorten the +y limbs and lengthen the
// -y ones: the same direction that takes the feet, planted on level ground, back to the
// feet of a level body (and the body-torque y * (-dz) about x opposes the roll).
TEST(PdStance, RollErrorGivesOppositeZCorrectionsOnTheTwoSidesThatReduceIt) {
  for (double roll : {0.1, -0.1}) {
    Fixture fx;
    fx.s.R_WB = RotationFromRollPitchYaw(roll, 0.0, 0.0);
    PdStance pd(Params(), PdStanceConfig{});
    std::array<Vec3, kNumLimbs> tau{};
    pd.Compute(fx.s, &tau);
    const double plus_y = pd.leg(0).dz_attitude_n, minus_y = pd.leg(3).dz_attitude_n;
    EXPECT_NEAR(pd.leg(1).dz_attitude_n, plus_y, test::kExactTol);
    EXPECT_NEAR(pd.leg(2).dz_attitude_n, minus_y, test::kExactTol);
    EXPECT_NEAR(plus_y, -minus_y, test::kExactTol);
    EXPECT_NEAR(std::abs(plus_y), PdStanceConfig{}.kp_attitude_nprad.x() * std::abs(roll), kForceTolN);
    EXPECT_GT(roll * plus_y, 0.0);   // +y limbs shorten for positive roll
    // Feet planted on level ground under the rolled body: in B the +y foot is farther
    // below the body (for roll > 0). Leveling means moving the feet toward equal z, i.e.
    // the +y - (-y) difference of dz opposes that of p_z.
    const Mat3& R = fx.s.R_WB;
    const ModePose& pose = Params().mode_pose(ModePoseId::kDynamic);
    const double pz_plus = (R.transpose() * (Vec3(pose.foot_pos_B_m[0].x(), pose.foot_pos_B_m[0].y(), 0) -
                                             fx.s.p_WB_m)).z();
    const double pz_minus = (R.transpose() * (Vec3(pose.foot_pos_B_m[3].x(), pose.foot_pos_B_m[3].y(), 0) -
                                              fx.s.p_WB_m)).z();
    EXPECT_LT((plus_y - minus_y) * (pz_plus - pz_minus), 0.0);
    // Net torque on the body about x from the corrections (-dz at each hip) opposes the roll.
    double torque_x = 0.0;
    for (int i = 0; i < kNumLimbs; ++i) torque_x += fx.kin.p_BH(i).y() * -pd.leg(i).dz_attitude_n;
    EXPECT_LT(torque_x * roll, 0.0);
  }
}

TEST(PdStance, PitchErrorPushesTheLowFrontLegsDown) {
  Fixture fx;
  fx.s.R_WB = RotationFromRollPitchYaw(0.0, 0.1, 0.0);   // nose down
  PdStance pd(Params(), PdStanceConfig{});
  std::array<Vec3, kNumLimbs> tau{};
  pd.Compute(fx.s, &tau);
  EXPECT_LT(pd.leg(0).dz_attitude_n, 0.0);   // front (+x) lengthen
  EXPECT_LT(pd.leg(3).dz_attitude_n, 0.0);
  EXPECT_GT(pd.leg(1).dz_attitude_n, 0.0);   // rear shorten
  EXPECT_GT(pd.leg(2).dz_attitude_n, 0.0);
}

TEST(PdStance, LowBodyPushesDownAndFallingBodyIsDamped) {
  Fixture fx;
  PdStance pd(Params(), PdStanceConfig{});
  std::array<Vec3, kNumLimbs> tau{};
  fx.s.height_des_m += 0.02;   // commanded 2 cm higher than the feet allow: too low
  pd.Compute(fx.s, &tau);
  for (int i = 0; i < kNumLimbs; ++i)
    EXPECT_NEAR(pd.leg(i).dz_height_n, -PdStanceConfig{}.kp_height_npm * 0.02, kForceTolN);
  // Falling: the planted foot rises in B (qd such that pd_z > 0): damping pushes down.
  Fixture fall;
  PdStance pd2(Params(), PdStanceConfig{});
  for (int i = 0; i < kNumLimbs; ++i) {
    const Mat3 J = fall.kin.Jacobian(i, fall.s.q[i]);
    fall.s.qd[i] = J.inverse() * Vec3(0, 0, 0.1);
  }
  pd2.Compute(fall.s, &tau);
  for (int i = 0; i < kNumLimbs; ++i)
    EXPECT_NEAR(pd2.leg(i).dz_height_n, -PdStanceConfig{}.kd_height_nspm * 0.1, kForceTolN);
}

TEST(PdStance, FootTargetMovesAgainstTheCommandedVelocityAndYawRate) {
  Fixture fx;
  PdStanceConfig cfg;
  cfg.kd_yaw_rate_nmsprad = 0.0;   // the x-y law alone (the yaw-rate term: next test)
  PdStance pd(Params(), cfg);
  std::array<Vec3, kNumLimbs> tau{};
  pd.Compute(fx.s, &tau);
  const Vec3 x0 = pd.leg(0).x_ref_B_m;
  fx.s.command.vx_mps = 0.5;
  fx.s.command.yaw_rate_radps = 0.4;
  fx.s.t_s = 0.01;
  pd.Compute(fx.s, &tau);
  const double a = -0.4 * 0.01;
  const Vec3 expected(std::cos(a) * x0.x() - std::sin(a) * x0.y() - 0.005,
                      std::sin(a) * x0.x() + std::cos(a) * x0.y(), 0.0);
  EXPECT_LE((pd.leg(0).x_ref_B_m - expected).head<2>().norm(), test::kExactTol);
  const Vec3 v_ref = -(Vec3(0.5, 0, 0) + Vec3(0, 0, 0.4).cross(pd.leg(0).x_ref_B_m));
  EXPECT_LE((pd.leg(0).v_ref_B_mps - v_ref).head<2>().norm(), test::kExactTol);
  // D (4.5) on x-y with the swing scaling, foot at rest.
  const LegDynamics dyn(Params());
  const Vec3 m = dyn.SwingScaling(fx.s.q[0]).diagonal();
  const Vec3 p = fx.kin.FootPosition(0, fx.s.q[0]);
  for (int k = 0; k < 2; ++k) {
    const double f = cfg.kp_xy[k] * m[k] * (pd.leg(0).x_ref_B_m[k] - p[k]) + cfg.kd_xy_nspm[k] * v_ref[k];
    EXPECT_NEAR(pd.leg(0).f_B_n[k] - pd.leg(0).f_ff_B_n[k], f, kForceTolN);
  }
  EXPECT_LT(pd.leg(0).f_B_n.x(), 0.0);   // the foot is pushed backwards
}

TEST(PdStance, YawRateErrorIsAMomentSharedByTheStanceFeet) {
  // Body receives sum_i p_i x (-f_i): with everything else at rest the tangential forces
  // sum to the moment k (w_d - w_z) about z; with a large error each foot's share is cut
  // to yaw_friction_use times its push.
  Fixture fx;
  PdStanceConfig cfg;
  cfg.kd_yaw_rate_nmsprad = 20.0;
  cfg.max_yaw_moment_nm = 1e9;
  cfg.yaw_friction_use = 1e9;
  fx.s.w_B_radps.z() = -0.5;   // command 0: M_z = 20 * 0.5 = 10 N m
  PdStance pd(Params(), cfg);
  std::array<Vec3, kNumLimbs> tau{};
  pd.Compute(fx.s, &tau);
  double moment = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 p = fx.kin.FootPosition(i, fx.s.q[i]);
    const Vec3 f_tangential = pd.leg(i).f_B_n - pd.leg(i).f_ff_B_n;
    moment += p.cross(-Vec3(f_tangential.x(), f_tangential.y(), 0.0)).z();
  }
  EXPECT_NEAR(moment, 10.0, 1e-9);

  cfg.kd_yaw_rate_nmsprad = 1e4;
  cfg.yaw_friction_use = 0.3;
  PdStance capped(Params(), cfg);
  capped.Compute(fx.s, &tau);
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3& f = capped.leg(i).f_B_n;
    const Vec3 f_yaw = f - capped.leg(i).f_ff_B_n - Vec3(0, 0, f.z() - capped.leg(i).f_ff_B_n.z());
    EXPECT_LE(f_yaw.head<2>().norm(), 0.3 * -f.z() + 1e-9) << "limb " << i;
    EXPECT_GT(f_yaw.head<2>().norm(), 0.0);
  }
}

}  // namespace
}  // namespace alphred
