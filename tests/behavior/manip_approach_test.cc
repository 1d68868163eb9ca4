// ManipApproach (behavior/manip_approach.h), the walk that faces box 4 before the belly pick
// (D 5.3 steps 1-2), on ALPHRED-2's model and scripted states. The target is checked against an
// independent closed form: the box's four vertical faces as corner points, carried into the
// frame of the body as it will lie (the stand target moved by the sit), where the clamped pair
// must be parallel to the faced limb's heading u, at +-half the clamped width across it, with
// the centre at the grasp window's far end minus 2.5 mm along u. Then the sequence (trot, stop,
// check, lie down) through the requests it makes, a retry after a drifted stop, its refusals,
// and the placement it reports lying against the same corner geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "../testing/default_robot.h"
#include "behavior/manip_approach.h"
#include "behavior/manip_carry.h"
#include "task/grasp_feasibility.h"

namespace alphred {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kBox4Size(0.215, 0.31, 0.14);   // as scenarios/pick_box4.yaml gives it: the y faces clamped

TaskRequest Approach(const Vec3& c_W, double yaw_rad, const Vec3& size = kBox4Size) {
  TaskRequest r;
  r.kind = TaskKind::kApproach;
  r.index = 0;
  r.package = 0;
  r.point_W_m = c_W;
  r.package_yaw_rad = yaw_rad;
  r.package_size_m = size;
  return r;
}

BodyState At(const Vec3& p_W, double yaw_rad) {
  BodyState x;
  x.p_WB_m = p_W;
  x.q_WB = Quat(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()));
  x.valid = true;
  return x;
}

// Where the body lies after the sit from the stand target (the config's shift, in B).
BodyState Lying(const ApproachResult& a, const ManipApproachConfig& cfg) {
  const double c = std::cos(a.yaw_stand_rad), s = std::sin(a.yaw_stand_rad);
  const Vec3& d = cfg.sit_shift_B_m;
  return At(Vec3(a.p_stand_W_m.x() + c * d.x() - s * d.y(), a.p_stand_W_m.y() + s * d.x() + c * d.y(), 0.0),
            a.yaw_stand_rad + cfg.sit_yaw_rad);
}

// The box's clamped faces in the lying body's faced-limb frame (u along the heading, y across):
// each face's two horizontal corner points, from the box's corners (no yaw arithmetic shared with
// the code under test). Returns {along u of the centre, the two faces' y at each end}.
struct FacesInU {
  double centre_u, centre_y;
  double y_face[2][2];   // face (-, +) x corner (0, 1)
};
FacesInU Faces(const BodyState& lying, const Vec3& c_W, double yaw_rad, const Vec3& size, bool turned, double a_f) {
  const Mat3 R_WK = Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 R_WB = lying.q_WB.toRotationMatrix();
  const Vec3 u_B(std::cos(a_f), std::sin(a_f), 0.0), y_B(-std::sin(a_f), std::cos(a_f), 0.0);
  const auto in_u = [&](const Vec3& p_W) {
    const Vec3 p_B = R_WB.transpose() * (p_W - lying.p_WB_m);
    return Vec3(p_B.dot(u_B), p_B.dot(y_B), 0.0);
  };
  FacesInU f{};
  const Vec3 c = in_u(c_W);
  f.centre_u = c.x();
  f.centre_y = c.y();
  // The clamped axis: the box's y as given, x turned; the faces at +-half that size.
  const int n = turned ? 0 : 1, t = turned ? 1 : 0;
  for (int side = 0; side < 2; ++side)
    for (int corner = 0; corner < 2; ++corner) {
      Vec3 p_K = Vec3::Zero();
      p_K[n] = (side == 0 ? -0.5 : 0.5) * size[n];
      p_K[t] = (corner == 0 ? -0.5 : 0.5) * size[t];
      f.y_face[side][corner] = in_u(c_W + R_WK * p_K).y();
    }
  return f;
}

TEST(ManipApproach, TheTargetPutsTheClampedFacesSquareAtTheWindowsFarEndOnceLying) {
  const RobotModel& robot = testing::DefaultRobot();
  const int faced = robot.tools()->faced_limb;
  const double a_f = robot.limbs[faced].limb_angle_rad;
  for (const bool turned : {false, true}) {
    const Vec3 size = turned ? Vec3(kBox4Size.y(), kBox4Size.x(), kBox4Size.z()) : kBox4Size;
    const task::GraspChoice grasp = task::ChooseBellyGrasp(robot, size, task::BellyGraspStudy(robot));
    ASSERT_EQ(grasp.check.verdict, task::GraspVerdict::kGraspable);
    ASSERT_EQ(grasp.turned, turned);
    const double clamped = turned ? size.x() : size.y();
    for (double yaw_deg = -175.0; yaw_deg <= 180.0; yaw_deg += 12.5) {
      for (const double body_yaw : {0.0, 0.7, -2.0}) {
        ManipApproach approach(robot);
        const BodyState x = At(Vec3(0.1, -0.2, 0.4), body_yaw);
        ControlInput in;
        in.state = &x;
        const Vec3 c_W(0.5, 0.3, 0.07);
        const TaskRequest r = Approach(c_W, yaw_deg * kPi / 180.0, size);
        const char* why = "";
        ASSERT_TRUE(approach.Start(in, r, MachineView{}, &why)) << why;
        const ApproachResult& a = approach.result();
        EXPECT_NEAR(a.distance_m, grasp.check.front_d_max_m - 0.0025, 1e-12);
        // The nearer of the two headings that face the box (its faces are two): within 90 deg.
        EXPECT_LE(std::abs(std::remainder(a.yaw_stand_rad - body_yaw, 2.0 * kPi)), 0.5 * kPi + 0.01);
        const FacesInU f = Faces(Lying(a, approach.config()), c_W, r.package_yaw_rad, size, turned, a_f);
        EXPECT_NEAR(f.centre_u, a.distance_m, 1e-9) << yaw_deg;
        EXPECT_NEAR(f.centre_y, 0.0, 1e-9) << yaw_deg;
        // Each face parallel to u (its corners at one y) at half the clamped width.
        for (int side = 0; side < 2; ++side) {
          EXPECT_NEAR(f.y_face[side][0], f.y_face[side][1], 1e-9) << yaw_deg;
          EXPECT_NEAR(std::abs(f.y_face[side][0]), 0.5 * clamped, 1e-9) << yaw_deg;
        }
      }
    }
  }
  // Box 4 as scenarios/pick_box4.yaml gives it: 0.655 m, the place its lift path was laid out for.
  ManipApproach approach(robot);
  const BodyState x = At(Vec3::Zero(), 0.0);
  ControlInput in;
  in.state = &x;
  const char* why = "";
  ASSERT_TRUE(approach.Start(in, Approach(Vec3(0.4452, 0.4604, 0.07), 44.7 * kPi / 180.0), MachineView{}, &why));
  EXPECT_NEAR(approach.result().distance_m, 0.655, 1e-9);
}

// A scripted run: the body put where each request leads (the trot's arrival, the stop, the sit).
TEST(ManipApproach, TrotsStopsChecksAndLiesDownThroughItsRequests) {
  const RobotModel& robot = testing::DefaultRobot();
  ManipApproach approach(robot);
  const ManipApproachConfig& cfg = approach.config();
  BodyState x = At(Vec3(0.0, 0.0, 0.4), 0.0);
  ControlInput in;
  in.state = &x;
  in.t_s = 1.0;
  const Vec3 c_W(0.4852, 0.4304, 0.07);
  const double yaw_K = 54.7 * kPi / 180.0;
  const char* why = "";
  MachineView m;   // omni, the stand gait
  ASSERT_TRUE(approach.Start(in, Approach(c_W, yaw_K), m, &why)) << why;
  const ApproachResult target = approach.result();
  ControlCommand cmd;
  // On the stand gait: the trot is asked for, no velocity.
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kTrot);
  EXPECT_TRUE(cmd.gait.requested);
  EXPECT_EQ(cmd.gait.gait, GaitType::kTrot);
  EXPECT_EQ(cmd.velocity.vx_mps, 0.0);
  // Trotting: the carry's loop toward the target (heading frame), the heading toward its yaw.
  m.gait = GaitType::kTrot;
  cmd = ControlCommand{};
  in.t_s = 1.5;
  approach.Step(in, m, &cmd);
  EXPECT_FALSE(cmd.gait.requested);
  const Vec3 e = target.p_stand_W_m - Vec3(x.p_WB_m.x(), x.p_WB_m.y(), 0.0);
  const double v = std::hypot(cmd.velocity.vx_mps, cmd.velocity.vy_mps);
  EXPECT_NEAR(v, std::min(cfg.loop.speed_mps, cfg.loop.gain_per_s * e.norm()), 1e-12);
  EXPECT_NEAR(cmd.velocity.vx_mps * e.norm(), v * e.x(), 1e-12);   // body yaw 0: heading frame = world
  EXPECT_NEAR(cmd.velocity.yaw_rate_radps,
              std::clamp(cfg.loop.heading_gain_per_s * target.yaw_stand_rad, -cfg.loop.max_yaw_rate_radps, cfg.loop.max_yaw_rate_radps), 1e-12);
  // At the target: the stand gait asked for.
  x = At(target.p_stand_W_m + Vec3(0.002, 0.0, 0.4), target.yaw_stand_rad);
  cmd = ControlCommand{};
  in.t_s = 8.0;
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kStop);
  EXPECT_TRUE(cmd.gait.requested);
  EXPECT_EQ(cmd.gait.gait, GaitType::kStand);
  // The stop drifted 2 cm: once settled on the stand gait, the trot again.
  m.gait = GaitType::kStand;
  x = At(target.p_stand_W_m + Vec3(0.0, 0.02, 0.4), target.yaw_stand_rad);
  cmd = ControlCommand{};
  in.t_s = 8.5;
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kStop);   // not settled yet
  in.t_s = 9.1;
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kTrot);
  EXPECT_EQ(approach.result().tries, 1);
  EXPECT_NEAR(approach.result().stop_error.y(), 0.02, 1e-12);
  EXPECT_FALSE(cmd.mode.requested);
  in.t_s = 9.2;
  approach.Step(in, m, &cmd);
  EXPECT_TRUE(cmd.gait.requested);   // the trot asked for again
  // Second arrival and a good stop: the caster mode requested.
  m.gait = GaitType::kTrot;
  x = At(target.p_stand_W_m + Vec3(0.0, 0.001, 0.4), target.yaw_stand_rad);
  in.t_s = 10.0;
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kStop);
  m.gait = GaitType::kStand;
  cmd = ControlCommand{};
  in.t_s = 11.1;
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kLieDown);
  EXPECT_TRUE(cmd.mode.requested);
  EXPECT_EQ(cmd.mode.mode, LocomotionMode::kCaster);
  EXPECT_EQ(approach.result().tries, 2);
  // Lying where the sit takes it (the config's shift): the placement is the nominal one.
  m.state = MachineState::kCaster;
  m.in_transition = false;
  x = Lying(target, cfg);
  in.t_s = 14.0;
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kLieDown);   // settling
  in.t_s = 15.1;
  EXPECT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kDone);
  EXPECT_TRUE(approach.result().lying);
  EXPECT_NEAR(approach.result().placement_error.norm(), 0.0, 1e-9);
  EXPECT_EQ(cmd.velocity.vx_mps, 0.0);   // never rolled on the casters
  // Lying 1 cm further back and turned 2 deg: the placement error by the corner geometry.
  ManipApproach again(robot);
  x = At(Vec3::Zero(), 0.0);
  ASSERT_TRUE(again.Start(in, Approach(c_W, yaw_K), MachineView{}, &why));
  BodyState off = Lying(again.result(), cfg);
  const double d_yaw = 2.0 * kPi / 180.0;
  off.q_WB = Quat(Eigen::AngleAxisd(again.result().yaw_stand_rad + cfg.sit_yaw_rad + d_yaw, Vec3::UnitZ()));
  const int faced = robot.tools()->faced_limb;
  const double a_f = robot.limbs[faced].limb_angle_rad;
  const FacesInU f = Faces(off, c_W, yaw_K, kBox4Size, false, a_f);
  // Step it to lying with this state.
  MachineView lying{MachineState::kOmni, false, GaitType::kTrot};
  x = At(again.result().p_stand_W_m + Vec3(0, 0, 0.4), again.result().yaw_stand_rad);
  in.t_s = 20.0;
  again.Step(in, lying, &cmd);   // arrives: stop
  lying.gait = GaitType::kStand;
  in.t_s = 21.1;
  ASSERT_EQ(again.Step(in, lying, &cmd), ManipApproach::Phase::kLieDown);
  lying.state = MachineState::kCaster;
  x = off;
  in.t_s = 22.0;
  again.Step(in, lying, &cmd);
  in.t_s = 23.1;
  ASSERT_EQ(again.Step(in, lying, &cmd), ManipApproach::Phase::kDone);
  const Vec3& pe = again.result().placement_error;
  EXPECT_NEAR(pe.x(), f.centre_u - again.result().distance_m, 1e-9);
  EXPECT_NEAR(pe.y(), f.centre_y, 1e-9);
  // The faces' yaw from the pads: a face's corners differ across u by its length times the sine.
  const double face_slope = std::asin((f.y_face[0][1] - f.y_face[0][0]) / kBox4Size.x());
  EXPECT_NEAR(std::abs(pe.z()), std::abs(face_slope), 1e-9);
  EXPECT_NEAR(std::abs(pe.z()), d_yaw, 1e-9);
}

TEST(ManipApproach, FailsAfterItsTriesAndRefusesWhatItCannotStart) {
  const RobotModel& robot = testing::DefaultRobot();
  ManipApproachConfig cfg;
  cfg.max_tries = 2;
  ManipApproach approach(robot, cfg);
  BodyState x = At(Vec3(0.0, 0.0, 0.4), 0.0);
  ControlInput in;
  in.state = &x;
  const char* why = "";
  const TaskRequest r = Approach(Vec3(0.4852, 0.4304, 0.07), 0.95);
  ASSERT_TRUE(approach.Start(in, r, MachineView{}, &why));
  const ApproachResult target = approach.result();
  ControlCommand cmd;
  MachineView m{MachineState::kOmni, false, GaitType::kTrot};
  for (int attempt = 0; attempt < 2; ++attempt) {
    m.gait = GaitType::kTrot;
    x = At(target.p_stand_W_m + Vec3(0, 0, 0.4), target.yaw_stand_rad);
    in.t_s += 1.0;
    ASSERT_EQ(approach.Step(in, m, &cmd), ManipApproach::Phase::kStop);
    m.gait = GaitType::kStand;
    x = At(target.p_stand_W_m + Vec3(0.03, 0, 0.4), target.yaw_stand_rad);   // drifted 3 cm
    in.t_s += 1.5;
    approach.Step(in, m, &cmd);
  }
  EXPECT_EQ(approach.phase(), ManipApproach::Phase::kFailed);
  EXPECT_FALSE(cmd.mode.requested);   // never lies down off the pose
  // A non-finite estimate: failed, the command zero (never non-finite).
  ManipApproach nan_case(robot);
  x = At(Vec3::Zero(), 0.0);
  ASSERT_TRUE(nan_case.Start(in, r, MachineView{}, &why));
  x.p_WB_m.x() = std::numeric_limits<double>::quiet_NaN();
  cmd.velocity.vx_mps = 1.0;
  EXPECT_EQ(nan_case.Step(in, m, &cmd), ManipApproach::Phase::kFailed);
  EXPECT_EQ(cmd.velocity.vx_mps, 0.0);
  // Refused: lying on the casters, in a transition, a box the pads cannot clamp.
  x = At(Vec3::Zero(), 0.0);
  ManipApproach refused(robot);
  EXPECT_FALSE(refused.Start(in, r, MachineView{MachineState::kCaster, false, GaitType::kStand}, &why));
  EXPECT_NE(std::string(why).find("legged mode"), std::string::npos);
  EXPECT_FALSE(refused.Start(in, r, MachineView{MachineState::kOmni, true, GaitType::kStand}, &why));
  EXPECT_FALSE(refused.Start(in, Approach(Vec3(0.5, 0.5, 0.07), 0.0, Vec3(0.16, 0.132, 0.11)), MachineView{}, &why));   // box 9
  EXPECT_NE(std::string(why), "");
}

// Through ManipCarry (the stack's owner of the approach): the record and its result.
TEST(ManipApproach, ManipCarryRecordsTheApproach) {
  const RobotModel& robot = testing::DefaultRobot();
  mpc::SrbBody body;
  ManipCarry carry(body, {nullptr, nullptr});
  BodyState x = At(Vec3(0.0, 0.0, 0.4), 0.0);
  ControlInput in;
  in.state = &x;
  in.command.task = Approach(Vec3(0.4852, 0.4304, 0.07), 0.95);
  ControlCommand cmd;
  MachineView m;
  carry.Update(in, nullptr, m, &cmd);   // not enabled: refused
  ASSERT_EQ(carry.count(), 1);
  EXPECT_EQ(carry.record(0).status, TaskStatus::kRefused);
  carry.EnableApproach(robot);
  in.command.task.index = 1;
  carry.Update(in, nullptr, m, &cmd);
  ASSERT_EQ(carry.count(), 2);
  EXPECT_EQ(carry.record(1).status, TaskStatus::kRunning);
  EXPECT_EQ(carry.record(1).kind, TaskKind::kApproach);
  EXPECT_TRUE(cmd.gait.requested);
  // A carry_to meanwhile: refused, the approach under way.
  in.command.task.kind = TaskKind::kCarryTo;
  in.command.task.index = 2;
  carry.Update(in, nullptr, m, &cmd);
  EXPECT_EQ(carry.record(2).status, TaskStatus::kRefused);
  EXPECT_STREQ(carry.record(2).reason, "an approach is under way");
  EXPECT_NEAR(carry.approach(1).distance_m, 0.655, 1e-9);
}

}  // namespace
}  // namespace alphred
