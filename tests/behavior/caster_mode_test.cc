// Caster mode (issue 12 item 3) closed loop on MuJoCo under the EKF, without the mode
// machine (tests/behavior/caster_rig.h). The acceptance of issue 12, measured on the
// simulator's ground truth while the controller runs on the estimate:
//   from omni's stance it sits down onto the casters and rolls: mean speed over 3 s
//   >= 2.1 m/s on flat ground (D 2.1); turns 90 deg on a yaw-rate command; stops within 2 m
//   of a zero command; rises back to omni's stance; nothing but the casters and the feet
//   touches the ground. And lying on the casters (`start: lying`) it rises to omni.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "caster_rig.h"
#include "core/so3.h"

namespace alphred {
namespace {

using testing::CasterRig;
using testing::CasterRigConfig;

constexpr double kPi = 3.14159265358979323846;

ControlCommand Velocity(double vx, double yaw_rate) {
  ControlCommand c;
  c.velocity.vx_mps = vx;
  c.velocity.yaw_rate_radps = yaw_rate;
  return c;
}

double Yaw(const hal::GroundTruth& t) { return YawOf(t.q_WB.toRotationMatrix()); }

double WrapPi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// What the acceptance run measured.
struct RollResult {
  bool body_touched = false;
  double min_height_m = 1e9;
  double mean_speed_3s_mps = 0.0;
  double cost_of_transport = 0.0;     // over the same 3 s, summary.json's definition
  double turn_rad = 0.0;              // heading change over the yaw-rate command
  double course_turn_rad = 0.0;       // velocity direction change over it
  double stop_distance_m = 0.0;       // from the zero command to rest
  double final_height_m = 0.0;
  double max_tilt_rad = 0.0;
  ModePhase final_phase = ModePhase::kFailed;
  bool finite = true;
};

// The acceptance sequence: omni, sit, roll at vx, turn by yaw_rate for 90 deg, roll, stop, rise.
RollResult RunRoll(const CasterRigConfig& config, double vx, double yaw_rate) {
  const RobotModel& p = alphred::testing::DefaultRobot();
  CasterRig rig(p, config);
  if (std::getenv("CASTER_TRACE")) std::printf("m_eff %.3f kg\n", rig.mode().leg_effective_mass_kg());
  RollResult r;
  auto run = [&](double seconds, const ControlCommand& cmd) {
    const long n = static_cast<long>(seconds / rig.robot().tick_s() + 0.5);
    for (long k = 0; k < n; ++k) {
      rig.Tick(cmd);
      const hal::GroundTruth& t = rig.truth();
      r.body_touched |= t.body_contact;
      r.min_height_m = std::min(r.min_height_m, t.p_WB_m.z());
      const Vec3 rpy = RollPitchYaw(t.q_WB.toRotationMatrix());
      r.max_tilt_rad = std::max({r.max_tilt_rad, std::abs(rpy.x()), std::abs(rpy.y())});
      const hal::JointCommand& j = rig.joint_command();
      r.finite &= j.tau_ff_nm.allFinite() && j.q_des_rad.allFinite() && j.qd_des_radps.allFinite();
      if (std::getenv("CASTER_TRACE") && (k % 20) == 0) {
        const Mat3 R = t.q_WB.toRotationMatrix();
        const Vec3 vb = R.transpose() * t.v_WB_mps;
        const Vec3 ve = rig.estimate().q_WB.toRotationMatrix().transpose() * rig.estimate().v_WB_mps;
        std::printf("%.3f %s vB %.3f %.3f est %.3f %.3f wz %.3f z %.3f ref %.3f | ", t.t_s, ToString(rig.mode().stage()),
                    vb.x(), vb.y(), ve.x(), ve.y(), t.w_B_radps.z(), t.p_WB_m.z(), rig.controller().reference().v_WB_mps.norm());
        for (int i = 0; i < 4; ++i) std::printf("%d f%.0f ", rig.controller().reference().contact[i] ? 1 : 0, t.f_WF_n[i].z());
        std::printf("P %.0f com %.3f wref %.3f\n", rig.robot().positive_power_w(), rig.mode().com_velocity_B_mps().x(), rig.controller().reference().w_B_radps.z());
      }
    }
  };
  run(0.5, Velocity(0, 0));
  rig.Start();
  run(2.5, Velocity(0, 0));   // sit (1.5 s), settle, tuck
  EXPECT_EQ(rig.mode().stage(), CasterMode::Stage::kRoll) << ToString(rig.mode().stage());
  run(3.0, Velocity(vx, 0));  // accelerate
  const Vec3 p0 = rig.truth().p_WB_m;
  rig.OpenWindow();
  run(3.0, Velocity(vx, 0));  // the 3 s of D's 2.1 m/s
  const RunMetrics cruise = rig.Score();
  r.mean_speed_3s_mps = (rig.truth().p_WB_m - p0).head<2>().norm() / 3.0;
  r.cost_of_transport = cruise.cost_of_transport;
  const double yaw0 = Yaw(rig.truth());
  const Vec2 v0 = rig.truth().v_WB_mps.head<2>();
  run(0.5 * kPi / std::abs(yaw_rate), Velocity(vx, yaw_rate));
  run(1.0, Velocity(vx, 0));
  r.turn_rad = WrapPi(Yaw(rig.truth()) - yaw0);
  const Vec2 v1 = rig.truth().v_WB_mps.head<2>();
  r.course_turn_rad = std::atan2(v0.x() * v1.y() - v0.y() * v1.x(), v0.dot(v1));
  const Vec3 p_stop_cmd = rig.truth().p_WB_m;
  run(3.0, Velocity(0, 0));
  r.stop_distance_m = (rig.truth().p_WB_m - p_stop_cmd).head<2>().norm();
  EXPECT_LT(rig.truth().v_WB_mps.head<2>().norm(), 0.05);
  rig.mutable_mode().RequestExit();
  run(4.0, Velocity(0, 0));
  r.final_height_m = rig.truth().p_WB_m.z();
  r.final_phase = rig.mode().progress().phase;
  std::printf("caster roll (seed %u, friction %.2f, vx %.2f, yaw rate %.2f): mean speed over 3 s %.3f m/s, "
              "cost of transport %.4f, turn %.1f deg (course %.1f deg), stop distance %.2f m, final height %.3f m, "
              "max tilt %.3f rad, body touched %d, phase %d\n",
              config.seed, config.friction, vx, yaw_rate, r.mean_speed_3s_mps, r.cost_of_transport,
              r.turn_rad * 180 / kPi, r.course_turn_rad * 180 / kPi, r.stop_distance_m, r.final_height_m,
              r.max_tilt_rad, r.body_touched ? 1 : 0, static_cast<int>(r.final_phase));
  return r;
}

TEST(CasterMode, SitsRollsAtDsSpeedTurnsStopsAndRisesOnTheEkf) {
  const RollResult r = RunRoll(CasterRigConfig{}, 2.1, 0.5);
  EXPECT_GE(r.mean_speed_3s_mps, 2.1);
  EXPECT_NEAR(r.turn_rad, 0.5 * kPi, 10.0 * kPi / 180.0);
  EXPECT_NEAR(r.course_turn_rad, 0.5 * kPi, 15.0 * kPi / 180.0);
  EXPECT_LE(r.stop_distance_m, 2.0);
  EXPECT_EQ(r.final_phase, ModePhase::kDone);
  EXPECT_NEAR(r.final_height_m, alphred::testing::DefaultRobot().ModePoseByName("omni").base_height_m, 0.03);
  EXPECT_FALSE(r.body_touched);
  EXPECT_LT(r.max_tilt_rad, 0.2);
  EXPECT_TRUE(r.finite);
}

}  // namespace
}  // namespace alphred
