// The belly pick-up's geometry check (task/grasp_feasibility.h) against MuJoCo's own forward
// kinematics of the robot's MJCF: every pad configuration the solver calls feasible, set as
// qpos (hip yaw, hip pitch, knee, servo, passive pad), puts MuJoCo's pad geom's face centre on
// the wanted contact point with its axis along the face normal; every configuration it calls
// infeasible has no joint configuration inside the limits near it (a random-restart search
// over the limits, through the same MuJoCo kinematics). Then D Table 5.1's nine boxes, whose verdicts
// docs/manipulation.md tabulates from the [figure] lines printed here.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "behavior/biped_shelf_grasp.h"
#include "task/grasp_feasibility.h"
#include "task/lift_path.h"
#include "task/table_5_1.h"

namespace alphred::task {
namespace {

constexpr double kPi = std::numbers::pi;

struct MjRobot {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit MjRobot(const RobotModel& robot) {
    char error[1000] = "";
    m = mj_loadXML(robot.mjcf_path.c_str(), nullptr, error, sizeof(error));
    if (m) d = mj_makeData(m);
  }
  ~MjRobot() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  int Qadr(const std::string& joint) const { return m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint.c_str())]; }
  // The body at the origin, level; limb `name` at q, servo s, pad phi. Returns the pad geom's
  // face centre (the cylinder's end away from its hinge) and its axis (outward), in B.
  void PadFace(const std::string& name, const Vec3& q, double s, double phi, Vec3* face, Vec3* axis) {
    mj_resetData(m, d);
    const int root = Qadr("root");
    for (int k = 0; k < 3; ++k) d->qpos[root + k] = 0.0;
    d->qpos[root + 3] = 1.0;
    for (int k = 4; k < 7; ++k) d->qpos[root + k] = 0.0;
    d->qpos[Qadr(name + "_hip_yaw")] = q[0];
    d->qpos[Qadr(name + "_hip_pitch")] = q[1];
    d->qpos[Qadr(name + "_knee")] = q[2];
    d->qpos[Qadr(name + "_tool")] = s;
    d->qpos[Qadr(name + "_pad")] = phi;
    mj_kinematics(m, d);
    const int g = mj_name2id(m, mjOBJ_GEOM, (name + "_pad").c_str());
    const Vec3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    // The cylinder's axis is its frame's z; the face away from the hinge is at +half height
    // along whichever sign points away from the pad body's origin.
    Vec3 z(d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]);
    const int b = m->geom_bodyid[g];
    const Vec3 hinge(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    if ((c - hinge).dot(z) < 0.0) z = -z;
    *face = c + m->geom_size[3 * g + 1] * z;
    *axis = z;
  }
};

class GraspFeasibility : public testing::StrictMujocoTest {};

TEST_F(GraspFeasibility, FeasiblePadPosesLandOnTheFaceInMujoco) {
  const RobotModel& robot = testing::DefaultRobot();
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int feasible = 0, tried = 0;
  for (const int limb : robot.roles.manipulation) {
    const std::string name = robot.limbs[limb].name;
    for (int n = 0; n < 3000; ++n) {
      // Contact points around the leg's natural workspace, faces turned within +-50 deg.
      const double a = robot.limbs[limb].limb_angle_rad + 1.6 * u(rng);
      const Vec3 p = robot.limbs[limb].hip_pos_B_m + (0.15 + 0.4 * std::abs(u(rng))) * Vec3(std::cos(a), std::sin(a), 0.0) +
                     Vec3(0, 0, 0.15 * u(rng));
      const double b = 2.0 * kPi * u(rng);
      const Vec3 n_B(std::cos(b), std::sin(b), 0.0);
      const PadSolution s = SolvePadContact(robot, limb, p, n_B, 1.0);
      ++tried;
      if (s.status != PadReach::kOk) continue;
      ++feasible;
      Vec3 face, axis;
      mj.PadFace(name, s.q_rad, s.tool_rad, s.pad_rad, &face, &axis);
      ASSERT_LT((face - p).norm(), 1e-9) << name << " n " << n;
      ASSERT_GT(axis.dot(n_B), 1.0 - 1e-9) << name << " n " << n;
      EXPECT_TRUE(robot.joint_limits.hip_yaw.Contains(s.q_rad[0]));
      EXPECT_TRUE(robot.joint_limits.hip_pitch.Contains(s.q_rad[1]));
      EXPECT_TRUE(robot.joint_limits.knee.Contains(s.q_rad[2]));
      EXPECT_NEAR(robot.kinematics().FootPosition(limb, s.q_rad).x(), s.p_BF_m.x(), 1e-12);
    }
  }
  std::printf("[figure] grasp geometry vs MuJoCo: %d of %d random pad contacts feasible, all on the face to 1e-9 m\n",
              feasible, tried);
  EXPECT_GT(feasible, 200);
}

// The lift's pad poses (PadPose): the servo turned by pi (the pad's centre below the foot, its
// hinge still vertical) on either knee branch. Every configuration called feasible puts
// MuJoCo's pad face centre on the contact point, flush, with the knee on the branch asked and
// every joint in range; a target past the leg's reach with `stretch` gives the straight leg.
TEST_F(GraspFeasibility, LiftPadPosesLandOnTheFaceInMujoco) {
  const RobotModel& robot = testing::DefaultRobot();
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int feasible = 0, tried = 0;
  PadSolution first_ok;
  Vec3 first_p = Vec3::Zero(), first_n = Vec3::Zero();
  for (const int limb : robot.roles.manipulation) {
    const std::string name = robot.limbs[limb].name;
    for (const int knee : {1, -1}) {
      for (int n = 0; n < 2000; ++n) {
        const double a = robot.limbs[limb].limb_angle_rad + 1.6 * u(rng);
        const Vec3 p = robot.limbs[limb].hip_pos_B_m + (0.15 + 0.4 * std::abs(u(rng))) * Vec3(std::cos(a), std::sin(a), 0.0) +
                       Vec3(0, 0, 0.3 * u(rng));
        const double b = 2.0 * kPi * u(rng);
        const Vec3 n_B(std::cos(b), std::sin(b), 0.0);
        const PadSolution s = SolvePadContact(robot, limb, p, n_B, PadPose{true, knee, false});
        ++tried;
        if (s.status != PadReach::kOk) continue;
        ++feasible;
        if (first_ok.status != PadReach::kOk && knee > 0) {
          first_ok = s;
          first_p = p;
          first_n = n_B;
        }
        Vec3 face, axis;
        mj.PadFace(name, s.q_rad, s.tool_rad, s.pad_rad, &face, &axis);
        ASSERT_LT((face - p).norm(), 1e-9) << name << " knee " << knee << " n " << n;
        ASSERT_GT(axis.dot(n_B), 1.0 - 1e-9) << name << " knee " << knee << " n " << n;
        EXPECT_GE(knee * s.q_rad[2], 0.0);
        EXPECT_TRUE(robot.tools()->range.Contains(s.tool_rad));
        EXPECT_TRUE(robot.joint_limits.hip_pitch.Contains(s.q_rad[1]));
        EXPECT_TRUE(robot.joint_limits.knee.Contains(s.q_rad[2]));
      }
    }
    // Past the reach: a feasible contact moved 0.4 m further along its leg's heading is
    // kOutOfReach, and with stretch the straight leg (knee 0) on the same heading.
    ASSERT_TRUE(first_ok.status == PadReach::kOk) << name;
    const double psi = robot.limbs[limb].limb_angle_rad + first_ok.q_rad[0];
    const Vec3 far = first_p + 0.4 * Vec3(std::cos(psi), std::sin(psi), 0.0);
    EXPECT_EQ(SolvePadContact(robot, limb, far, first_n, PadPose{true, 1, false}).status, PadReach::kOutOfReach);
    const PadSolution st = SolvePadContact(robot, limb, far, first_n, PadPose{true, 1, true});
    EXPECT_EQ(st.status, PadReach::kOk);
    EXPECT_NEAR(st.q_rad[2], 0.0, 1e-9);
    first_ok = PadSolution{};
  }
  std::printf("[figure] lift pad poses (servo turned by pi, both knee branches) vs MuJoCo: %d of %d feasible, "
              "all on the face to 1e-9 m\n", feasible, tried);
  EXPECT_GT(feasible, 200);
}

// Where box 4 reaches the back in this model (docs/manipulation.md "The lift"): the pads
// hold it at its faces' centres in the lift's pose (servo turned by pi, knee down: the branch
// that reaches over the body); going in from the front along the heading at the back's height,
// the nearest pad X (K, from the body centre along the faced limb's heading) connected to the
// front, for the box held at half-widths from its nominal 15.5 cm down to a 35 N grip's squeeze
// (1 cm per face at the packages' default 2000 N/m past 15 N). The box's centre must rest within
// the magnet's radius of the site (D 6.1; 8 cm). Closed form only (SolvePadContact); MuJoCo's
// check of the path is LiftPathHoldsBox4OverTheFoldedFacedLimbOntoTheMagnet.
TEST(GraspFeasibilityLift, Box4ReachesTheMagnetUnlessSqueezed) {
  const RobotModel& robot = testing::DefaultRobot();
  const double a = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0), y = Vec3::UnitZ().cross(u);
  ASSERT_NE(robot.magnet(), nullptr);
  const double top_z = robot.magnet()->pos_B_m.z(), radius = robot.magnet()->radius_m, h = 0.14;
  const auto feasible = [&](double x, double z, double half_width) {
    for (const int limb : robot.roles.manipulation) {
      const Vec3 c = x * u + Vec3(0.0, 0.0, z);
      const double side = (robot.limbs[limb].hip_pos_B_m - c).dot(y) >= 0.0 ? 1.0 : -1.0;
      if (SolvePadContact(robot, limb, c + side * half_width * y, -side * y, PadPose{true, -1, false}).status != PadReach::kOk)
        return false;
    }
    return true;
  };
  // The nearest X connected to the front (every X from it out to 0.3 m feasible), at the height
  // the box rests on the back and 5 cm over it; 1 mm steps.
  const auto nearest = [&](double half_width) {
    double best = 1.0;
    for (double x = 0.3; x >= -1e-9; x -= 0.001) {
      if (!feasible(x, top_z + 0.5 * h, half_width) || !feasible(x, top_z + 0.5 * h + 0.05, half_width)) break;
      best = x;
    }
    return best;
  };
  double previous = -1.0;
  for (const double w : {0.155, 0.1545, 0.1539, 0.150, 0.145}) {
    const double x = nearest(w);
    std::printf("[figure] lift onto the back, box 4 held at half-width %.4f m: nearest pad X connected to the front %s"
                " (the magnet takes the centre within %.2f m)\n",
                w, x < 0.9 ? (std::to_string(x).substr(0, 5) + " m").c_str() : "none up to 0.3 m", radius);
    EXPECT_GE(x, previous - 1e-9) << w;   // a narrower box needs the pads further out
    previous = x;
  }
  // The magnet's site sits ahead towards the faced limb (robots/generate.py MAGNET_AHEAD), its
  // region [site - r, site + r] along the heading: held unsqueezed, as the auto-clamp leaves it
  // (~1 mm per face past the yield) and up to the 15 N yield, the box reaches it; squeezed 5 mm
  // a face (a 25 N grip on the default faces) no longer; a 35 N grip nowhere near the body.
  const double site = robot.magnet()->pos_B_m.dot(u);
  std::printf("[figure] the magnet's region along the heading: %.3f to %.3f m\n", site - radius, site + radius);
  for (const double w : {0.155, 0.1545, 0.1539}) {
    EXPECT_LE(nearest(w), site + radius) << w;
    EXPECT_GE(nearest(w), site - radius) << w;
  }
  EXPECT_GT(nearest(0.150), site + radius);
  EXPECT_GT(nearest(0.145), 0.3);
}

// A side's pad solved onto the face point (x, y, z) of K with the lift's pad pose, placed by
// MuJoCo's kinematics: how far its face centre lies from the point, and its axis against the
// face's inward normal (level).
struct PadOnFace {
  double miss_m = 0.0, axis_dot_normal = 0.0;
};
PadOnFace MuJoCoPadOnFace(const RobotModel& robot, MjRobot& mj, const LiftScene& sc, const LiftPathConfig& config,
                          int side, double x_m, double y_m, double z_m) {
  const Vec3 c_B = sc.R_KB.transpose() * Vec3(x_m, y_m, z_m) + sc.p_BK_m;
  Vec3 n_B = sc.R_KB.transpose() * Vec3(0.0, side == 0 ? -1.0 : 1.0, 0.0);
  n_B.z() = 0.0;
  n_B.normalize();
  const PadSolution s = SolvePadContact(robot, sc.limbs[side], c_B, n_B, PadPose{true, config.knee_sign, false});
  Vec3 face, axis;
  mj.PadFace(robot.limbs[sc.limbs[side]].name, s.q_rad, s.tool_rad, s.pad_rad, &face, &axis);
  return {(face - c_B).norm(), axis.dot(n_B)};
}

// pick_box4's box 4 as the pick's scan sees it on the casters, the body rolled by `roll` (rad).
LiftScene Box4LiftScene(const RobotModel& robot, double roll) {
  const double a = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
  LiftScene sc;
  sc.R_KB = (Eigen::AngleAxisd(roll, Vec3::UnitX()) * Eigen::AngleAxisd(-a, Vec3::UnitZ())).toRotationMatrix();
  sc.p_BK_m = Vec3(0.0, 0.0, -0.098);   // the support 9.8 cm under B (the casters' pose)
  sc.limbs = robot.roles.manipulation;
  if ((sc.R_KB * robot.limbs[sc.limbs[0]].hip_pos_B_m).y() < 0.0) std::swap(sc.limbs[0], sc.limbs[1]);
  sc.face_y_m = {0.1583, -0.1514};
  sc.size_K_m = Vec3(0.215, 0.31, 0.14);
  sc.clamp_x_m = 0.658;
  sc.clamp_z_m = 0.07;
  sc.magnet_K_m = sc.R_KB * (robot.magnet()->pos_B_m - sc.p_BK_m);
  sc.magnet_radius_m = robot.magnet()->radius_m;
  return sc;
}

// The lift's path (task/lift_path.h) for box 4 as pick_box4 holds it (faces 31.0 cm apart, 3.5
// mm off centre), with the body level and rolled 0.0216 rad as it lies on its casters in that
// run, checked through MuJoCo's own kinematics of the MJCF: at every sample (5 mm) both pads'
// configurations put MuJoCo's pad face centres on the faces to 1e-9 m, flush, with every joint
// in range and no jump between samples (one knee branch all the way); the folded faced limb's
// capsules (MuJoCo's geoms at the tuck) stay clear of the box at every sample; the box ends over
// the magnet within its radius, its bottom on the top face.
TEST_F(GraspFeasibility, LiftPathHoldsBox4OverTheFoldedFacedLimbOntoTheMagnet) {
  const RobotModel& robot = testing::DefaultRobot();
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  const int faced = robot.tools()->faced_limb;
  for (const double roll : {0.0, 0.0216}) {
    const LiftScene sc = Box4LiftScene(robot, roll);
    const LiftPathConfig config;
    const LiftPlan plan = PlanLift(robot, sc, config);
    ASSERT_TRUE(plan.ok) << plan.reason << " at " << plan.fail_x_m << ", " << plan.fail_z_m;
    // The folded faced limb's capsules through MuJoCo (femur from the pitch axis to the knee,
    // tibia to the foot, the foot sphere), as points in K with their radii.
    mj_resetData(mj.m, mj.d);
    const std::string fn = robot.limbs[faced].name;
    for (int k = 0; k < 7; ++k) mj.d->qpos[mj.Qadr("root") + k] = k == 3 ? 1.0 : 0.0;   // B at the origin, level
    mj.d->qpos[mj.Qadr(fn + "_hip_yaw")] = config.tuck_q_rad[0];
    mj.d->qpos[mj.Qadr(fn + "_hip_pitch")] = config.tuck_q_rad[1];
    mj.d->qpos[mj.Qadr(fn + "_knee")] = config.tuck_q_rad[2];
    mj_kinematics(mj.m, mj.d);
    std::vector<std::pair<Vec3, double>> leg;
    for (const char* g : {"_femur", "_tibia", "_foot"}) {
      const int id = mj_name2id(mj.m, mjOBJ_GEOM, (fn + g).c_str());
      ASSERT_GE(id, 0) << g;
      const Vec3 c(mj.d->geom_xpos[3 * id], mj.d->geom_xpos[3 * id + 1], mj.d->geom_xpos[3 * id + 2]);
      const Vec3 ax(mj.d->geom_xmat[9 * id + 2], mj.d->geom_xmat[9 * id + 5], mj.d->geom_xmat[9 * id + 8]);
      const double half = mj.m->geom_type[id] == mjGEOM_CAPSULE ? mj.m->geom_size[3 * id + 1] : 0.0;
      for (int k = 0; k <= 20; ++k)
        leg.emplace_back(sc.R_KB * (c + (-1.0 + 0.1 * k) * half * ax - sc.p_BK_m), mj.m->geom_size[3 * id]);
    }
    double leg_clear = 1e9, joint_step = 0.0;
    int samples = 0;
    std::array<Vec3, 2> q_prev{};
    for (int k = 1; k < LiftPlan::kWaypoints; ++k) {
      const LiftWaypoint& w0 = plan.w[k - 1];
      const LiftWaypoint& w1 = plan.w[k];
      const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(w1.x_m - w0.x_m, w1.z_m - w0.z_m) / 0.005)));
      for (int i = (k == 1 ? 0 : 1); i <= n; ++i) {
        const double r = static_cast<double>(i) / n;
        const LiftWaypoint p{w0.x_m + r * (w1.x_m - w0.x_m), w0.z_m + r * (w1.z_m - w0.z_m), w0.shift + r * (w1.shift - w0.shift)};
        ++samples;
        for (int side = 0; side < 2; ++side) {
          Vec3 q;
          double tool;
          ClampGeometry g;
          const double y = FaceY(sc, plan, side, p.shift, p.z_m);
          ASSERT_TRUE(LiftPadJoints(robot, sc, side, p.x_m, p.z_m, y, config.knee_sign, &q, &tool, &g)) << k << " " << i;
          const PadOnFace on = MuJoCoPadOnFace(robot, mj, sc, config, side, p.x_m, y, p.z_m);
          ASSERT_LT(on.miss_m, 1e-9) << k << " " << i;
          ASSERT_GT(on.axis_dot_normal, 1.0 - 1e-9);
          if (samples > 1) joint_step = std::max(joint_step, (q - q_prev[side]).cwiseAbs().maxCoeff());
          q_prev[side] = q;
        }
        // The box (level in K) against the folded leg: its centre sits centre_dx ahead of the
        // pads; only from `over` on (the leg folds once the box is `away`).
        if (k >= 3) {
          const Vec3 c(p.x_m + sc.centre_dx_m, 0.5 * (FaceY(sc, plan, 0, p.shift, p.z_m) + FaceY(sc, plan, 1, p.shift, p.z_m)), p.z_m);
          for (const auto& [pt, radius] : leg) {
            const Vec3 d = ((pt - c).cwiseAbs() - 0.5 * sc.size_K_m).cwiseMax(0.0);
            leg_clear = std::min(leg_clear, d.norm() - radius);
          }
        }
      }
    }
    const LiftWaypoint& rest = plan.w[LiftPlan::kWaypoints - 1];
    const double off_site = std::hypot(rest.x_m + sc.centre_dx_m - sc.magnet_K_m.x(),
                                       0.5 * (FaceY(sc, plan, 0, 1.0, rest.z_m) + FaceY(sc, plan, 1, 1.0, rest.z_m)) - sc.magnet_K_m.y());
    std::printf("[figure] lift path box 4, body roll %.4f rad: %d samples on MuJoCo's pad faces to 1e-9 m, joint step at most "
                "%.4f rad, folded faced limb %.1f mm clear of the box at least, box centre on the back %.1f cm from the "
                "magnet's site (radius %.0f cm), its bottom %.1f mm into the top face\n",
                roll, samples, joint_step, 1e3 * leg_clear, 1e2 * off_site, 1e2 * sc.magnet_radius_m,
                1e3 * (sc.magnet_K_m.z() - (rest.z_m - 0.5 * sc.size_K_m.z())));
    EXPECT_LT(joint_step, 0.2);           // continuous: one branch (a flip moves the knee by > 1 rad)
    EXPECT_GT(leg_clear, 0.005);
    EXPECT_LT(off_site, sc.magnet_radius_m);
    // The planner's bounds of the folded leg against MuJoCo's geoms (TuckedFacedLeg).
    double x_max = -1e9, top = -1e9;
    for (const auto& [pt, radius] : leg) {
      x_max = std::max(x_max, pt.x() + radius);
      top = std::max(top, pt.z() + radius);
    }
    EXPECT_NEAR(plan.tucked.x_max_m, x_max, 0.002);
    EXPECT_NEAR(plan.tucked.top_z_m, top, 0.002);
  }
}

// The drop's re-aim (task::ShiftSetDown): the set-down moved along the heading toward the body
// by 3 cm is taken, only the clamp and lift-off waypoints move (by exactly dx), and MuJoCo's pad
// faces sit on the box's faces at the moved clamp point to 1e-9 m; moved 20 cm out, beyond the
// pads' reach, it is refused and the plan is left as it was.
TEST_F(GraspFeasibility, ShiftSetDownMovesTheSetDownWithinThePadsReachOnly) {
  const RobotModel& robot = testing::DefaultRobot();
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  const LiftScene sc = Box4LiftScene(robot, 0.0);
  const LiftPathConfig config;
  const LiftPlan plan = PlanLift(robot, sc, config);
  ASSERT_TRUE(plan.ok) << plan.reason;
  LiftPlan moved = plan;
  constexpr double kDx = -0.03;
  ASSERT_TRUE(ShiftSetDown(robot, sc, config, kDx, &moved));
  for (int k = 0; k < LiftPlan::kWaypoints; ++k) {
    EXPECT_NEAR(moved.w[k].x_m, plan.w[k].x_m + (k < 2 ? kDx : 0.0), 1e-15) << k;
    EXPECT_EQ(moved.w[k].z_m, plan.w[k].z_m) << k;
  }
  const LiftWaypoint& p = moved.w[0];
  for (int side = 0; side < 2; ++side) {
    const double y = FaceY(sc, moved, side, p.shift, p.z_m);
    EXPECT_LT(MuJoCoPadOnFace(robot, mj, sc, config, side, p.x_m, y, p.z_m).miss_m, 1e-9) << side;
  }
  LiftPlan far = plan;
  EXPECT_FALSE(ShiftSetDown(robot, sc, config, 0.20, &far));
  for (int k = 0; k < LiftPlan::kWaypoints; ++k) EXPECT_EQ(far.w[k].x_m, plan.w[k].x_m) << k;
}

// The closest any configuration inside the limits (servo keeping the hinge vertical, pad at
// any angle of its range, the face's direction not even required: a superset of the
// feasible ones) brings the pad's face centre to p: a random-restart local search through
// MuJoCo's kinematics, each joint clamped to its range, the step shrinking on failure.
double ClosestBySearch(MjRobot& mj, const RobotModel& robot, int limb, const Vec3& p, bool hinge_up = false) {
  const std::string name = robot.limbs[limb].name;
  const JointLimits& lim = robot.joint_limits;
  const ManipulationTools& t = *robot.tools();
  const std::array<JointRange, 4> ranges = {lim.hip_yaw, lim.hip_pitch, lim.knee, t.pad_range};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto distance = [&](const std::array<double, 4>& x) {
    const double s = std::remainder((hinge_up ? -kPi / 2.0 : kPi / 2.0) - x[1] - x[2], 2.0 * kPi);
    if (!t.range.Contains(s)) return 1e9;
    Vec3 face, axis;
    mj.PadFace(name, Vec3(x[0], x[1], x[2]), s, x[3], &face, &axis);
    return (face - p).norm();
  };
  double best = 1e9;
  for (int start = 0; start < 24; ++start) {
    std::array<double, 4> x;
    for (int k = 0; k < 4; ++k) x[k] = ranges[k].lo_rad + unit(rng) * (ranges[k].hi_rad - ranges[k].lo_rad);
    double f = distance(x), step = 0.3;
    for (int it = 0; it < 1500 && step > 1e-5; ++it) {
      std::array<double, 4> y = x;
      for (int k = 0; k < 4; ++k) y[k] = ranges[k].Clamp(y[k] + step * normal(rng));
      const double g = distance(y);
      if (g < f) {
        x = y;
        f = g;
      } else if (it % 20 == 19) {
        step *= 0.7;
      }
    }
    best = std::min(best, f);
  }
  return best;
}

TEST_F(GraspFeasibility, InfeasibleFacesHaveNoConfigurationInsideTheLimits) {
  const RobotModel& robot = testing::DefaultRobot();
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  const Vec3 u(std::cos(kPi / 4), std::sin(kPi / 4), 0.0), y(-u.y(), u.x(), 0.0);
  // Box 4's faces in front on the ground: the pads would need the hip yaw past its range.
  const int limb = robot.roles.manipulation[0];
  const double s = (robot.limbs[limb].hip_pos_B_m).dot(y) >= 0 ? 1.0 : -1.0;
  const Vec3 c = 0.48 * u + Vec3(0, 0, -0.095 + 0.07);
  const Vec3 p = c + s * 0.1075 * y;
  const PadSolution sol = SolvePadContact(robot, limb, p, -s * y, 1.0);
  EXPECT_EQ(sol.status, PadReach::kHipYawLimit);
  EXPECT_GT(sol.hip_yaw_needed_rad, robot.joint_limits.hip_yaw.hi_rad);
  const double closest = ClosestBySearch(mj, robot, limb, p);
  std::printf("[figure] box 4 in front: pad needs hip yaw %.1f deg (limit %.1f); closest in-limit pad face %.1f cm away\n",
              sol.hip_yaw_needed_rad * 180 / kPi, robot.joint_limits.hip_yaw.hi_rad * 180 / kPi, 100 * closest);
  EXPECT_GT(closest, 0.005);
  // Widened, the same face is reachable and MuJoCo puts the pad on it.
  const PadSolution wide = SolvePadContact(robot, limb, p, -s * y, 1.2);
  ASSERT_EQ(wide.status, PadReach::kOk);
  Vec3 face, axis;
  mj.PadFace(robot.limbs[limb].name, wide.q_rad, wide.tool_rad, wide.pad_rad, &face, &axis);
  EXPECT_LT((face - p).norm(), 1e-9);
}

struct Box {
  int number;
  Vec3 size_m;   // D Table 5.1: length x width x height (edge lengths, cm in D)
};
const std::array<Box, 9> kBoxes = [] {
  std::array<Box, 9> out{};
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Table51Box& b = task::kTable51[k];
    out[k] = {b.number, Vec3(b.length_m, b.width_m, b.height_m)};
  }
  return out;
}();

// The smallest hip-yaw range scale (of +-92 deg) at which the box is graspable, by bisection.
double ScaleNeeded(const RobotModel& robot, const Vec3& size) {
  double lo = 1.0, hi = 1.9;
  GraspStudy study;
  study.yaw_limit_scale = hi;
  if (CheckBellyGrasp(robot, size, study).verdict != GraspVerdict::kGraspable) return -1.0;
  for (int k = 0; k < 30; ++k) {
    study.yaw_limit_scale = 0.5 * (lo + hi);
    (CheckBellyGrasp(robot, size, study).verdict == GraspVerdict::kGraspable ? hi : lo) = study.yaw_limit_scale;
  }
  return hi;
}

// The pads' faces in MuJoCo for the pair's solution with the box centred at c_B: their
// distance along the face normal (the box's clamped width if the solution is right).
double PadGapInMujoco(MjRobot& mj, const RobotModel& robot, const Vec3& c_B, const Vec3& u, double width_m) {
  const Vec3 y = Vec3::UnitZ().cross(u);
  std::array<Vec3, 2> faces;
  for (int k = 0; k < 2; ++k) {
    const int limb = robot.roles.manipulation[k];
    const double s = (robot.limbs[limb].hip_pos_B_m - c_B).dot(y) >= 0.0 ? 1.0 : -1.0;
    const PadSolution p = SolvePadContact(robot, limb, c_B + s * 0.5 * width_m * y, -s * y);
    if (p.status != PadReach::kOk) return -1.0;
    Vec3 axis;
    mj.PadFace(robot.limbs[limb].name, p.q_rad, p.tool_rad, p.pad_rad, &faces[k], &axis);
  }
  return std::abs((faces[0] - faces[1]).dot(y));
}

// A graspable choice for the box of `size_m` (as given): MuJoCo's two pads stand its clamped
// width apart at both ends of the front window and on the back.
void ExpectMujocoPadsAWidthApart(MjRobot& mj, const RobotModel& robot, const GraspStudy& study, const GraspChoice& choice,
                                 const Vec3& size_m, int number) {
  const GraspCheck& c = choice.check;
  const double a = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0);
  const Vec3 size = choice.turned ? Vec3(size_m.y(), size_m.x(), size_m.z()) : size_m;
  for (const double d : {c.front_d_min_m, c.front_d_max_m})
    EXPECT_NEAR(PadGapInMujoco(mj, robot, d * u + Vec3(0, 0, study.ground_z_B_m + 0.5 * size.z()), u, size.y()), size.y(),
                1e-9)
        << "box " << number << " d " << d;
  EXPECT_NEAR(PadGapInMujoco(mj, robot, c.back_x_m * u + Vec3(0, 0, study.top_z_B_m + 0.5 * size.z()), u, size.y()),
              size.y(), 1e-9)
      << "box " << number << " on the back";
}

class GraspTable51 : public testing::StrictMujocoTest {};

TEST_F(GraspTable51, EveryBoxHasAVerdictTheGraspableOnesHoldInMujoco) {
  const RobotModel& robot = testing::DefaultRobot();
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  const double limit_deg = robot.joint_limits.hip_yaw.hi_rad * 180 / kPi;
  const GraspStudy study;
  int graspable = 0;
  for (const Box& b : kBoxes) {
    const GraspChoice choice = ChooseBellyGrasp(robot, b.size_m, study);
    const GraspCheck& c = choice.check;
    ASSERT_NE(c.verdict, GraspVerdict::kInvalidInput);
    if (c.verdict == GraspVerdict::kGraspable) {
      ++graspable;
      EXPECT_STREQ(c.reason, "");
      ASSERT_LE(c.front_d_min_m, c.front_d_max_m);
      ExpectMujocoPadsAWidthApart(mj, robot, study, choice, b.size_m, b.number);
    } else {
      EXPECT_GT(std::string(c.reason).size(), 10u);
      EXPECT_FALSE(choice.turned);
    }
    const bool as_given = CheckBellyGrasp(robot, b.size_m, study).verdict == GraspVerdict::kGraspable;
    const double scale = as_given ? 1.0 : ScaleNeeded(robot, b.size_m);
    std::printf("[figure] table 5.1 box %d %.1f x %.1f x %.1f cm: %s%s; front %s (hip yaw needed %.1f deg), back %s (%.1f deg); "
                "centre %.3f-%.3f m in front, %.3f m on the back; as given graspable with hip yaw +-%.1f deg (-1: none up to +-175)\n",
                b.number, 100 * b.size_m.x(), 100 * b.size_m.y(), 100 * b.size_m.z(), ToString(c.verdict),
                choice.turned ? " turned 90 deg (pads on its ends)" : "", ToString(c.front_reason),
                c.front_yaw_needed_rad * 180 / kPi, ToString(c.back_reason), c.back_yaw_needed_rad * 180 / kPi,
                c.front_d_min_m, c.front_d_max_m, c.back_x_m, scale > 0 ? scale * limit_deg : -1.0);
  }
  std::printf("[figure] table 5.1: %d of 9 boxes graspable on the belly with the model's geometry\n", graspable);
  // Box 4, the nominal box, is graspable only turned: its 21.5 cm width needs the hip yaw past +-92 deg.
  const GraspChoice box4 = ChooseBellyGrasp(robot, kBoxes[3].size_m, study);
  EXPECT_EQ(box4.check.verdict, GraspVerdict::kGraspable);
  EXPECT_TRUE(box4.turned);
  // A wider hip-yaw range never makes a box ungraspable.
  for (const Box& b : kBoxes) {
    GraspStudy wide = study;
    wide.yaw_limit_scale = 1.1;
    if (CheckBellyGrasp(robot, b.size_m, study).verdict == GraspVerdict::kGraspable) {
      EXPECT_EQ(CheckBellyGrasp(robot, b.size_m, wide).verdict, GraspVerdict::kGraspable) << "box " << b.number;
    }
  }
}

// The Table 5.1 study's robot change, robots/alphred2_inward_pads (robots/generate.py VARIANTS:
// the pad's face 15 cm inward of the foot instead of 4.3 cm, alphred2 otherwise), through the
// pick's own study (task::BellyGraspStudy: the magnet's site 8 cm ahead): every box's verdict as
// the pick takes it (as given, else turned), and for each graspable one MuJoCo's pads (the
// variant's MJCF) stand the box's width apart at both ends of its front window and on the back.
// Printed per box: the near face at the window's far end (d_max - extent / 2), which the faced
// limb's parked foot bounds in the pick (ChooseBellyGrasp with the foot; its far edge 0.535 m out
// on alphred2's belly, manip_table_5_1_test).
TEST_F(GraspTable51, TheInwardPadsVariantGraspsWhereItsMujocoPadsStand) {
  const RobotModel robot = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2_inward_pads");
  ASSERT_NE(robot.tools(), nullptr);
  EXPECT_NEAR(robot.tools()->pad_face_m, 0.15, 1e-12);
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  const GraspStudy study = task::BellyGraspStudy(robot);
  int graspable = 0;
  for (const Box& b : kBoxes) {
    const GraspChoice choice = ChooseBellyGrasp(robot, b.size_m, study);
    const GraspCheck& c = choice.check;
    ASSERT_NE(c.verdict, GraspVerdict::kInvalidInput);
    const Vec3 size = choice.turned ? Vec3(b.size_m.y(), b.size_m.x(), b.size_m.z()) : b.size_m;
    if (c.verdict == GraspVerdict::kGraspable) {
      ++graspable;
      ExpectMujocoPadsAWidthApart(mj, robot, study, choice, b.size_m, b.number);
    }
    std::printf("[figure] inward pads, table 5.1 box %d %.1f x %.1f x %.1f cm: %s%s%s; front %s (hip yaw needed %.1f deg), "
                "back %s (%.1f deg); centre %.3f-%.3f m in front, near face at the far end %.3f m; %.3f m on the back\n",
                b.number, 100 * b.size_m.x(), 100 * b.size_m.y(), 100 * b.size_m.z(), ToString(c.verdict),
                choice.turned ? " turned 90 deg" : "", c.verdict == GraspVerdict::kGraspable ? "" : (std::string(", \"") + c.reason + "\"").c_str(),
                ToString(c.front_reason), c.front_yaw_needed_rad * 180 / kPi, ToString(c.back_reason),
                c.back_yaw_needed_rad * 180 / kPi, c.front_d_min_m, c.front_d_max_m, c.front_d_max_m - 0.5 * size.x(),
                c.back_x_m);
  }
  std::printf("[figure] inward pads, table 5.1: %d of 9 boxes graspable by the pads\n", graspable);
  EXPECT_GE(graspable, 1);
}

// The faced limb's parked foot (ChooseBellyGrasp with the foot's far edge f along u): an
// orientation is taken while its window's far end d_max leaves the near face beyond the foot,
// d_max - extent_u / 2 >= f. For every box of Table 5.1 the verdict flips exactly there (1e-9 m
// either side): below, the foot-free choice; above, the other orientation if it still clears,
// else kBlockedByFacedLimb with its reason. Without a foot (-infinity) the choice is the three-
// argument one's.
TEST(GraspTable51FacedFoot, AnOrientationIsTakenOnlyWhileItsNearFaceClearsTheFoot) {
  const RobotModel& robot = testing::DefaultRobot();
  const GraspStudy study;
  for (const Box& b : kBoxes) {
    const GraspChoice free = ChooseBellyGrasp(robot, b.size_m, study);
    const GraspChoice none = ChooseBellyGrasp(robot, b.size_m, study, -std::numeric_limits<double>::infinity());
    EXPECT_EQ(none.check.verdict, free.check.verdict) << "box " << b.number;
    EXPECT_EQ(none.turned, free.turned) << "box " << b.number;
    const GraspCheck given = CheckBellyGrasp(robot, b.size_m, study);
    const GraspCheck turned = CheckBellyGrasp(robot, Vec3(b.size_m.y(), b.size_m.x(), b.size_m.z()), study);
    const double clear_given = given.verdict == GraspVerdict::kGraspable ? given.front_d_max_m - 0.5 * b.size_m.x() : -1.0;
    const double clear_turned = turned.verdict == GraspVerdict::kGraspable ? turned.front_d_max_m - 0.5 * b.size_m.y() : -1.0;
    for (const double f : {0.30, 0.45, 0.535, 0.55, clear_given - 1e-9, clear_given + 1e-9, clear_turned - 1e-9,
                           clear_turned + 1e-9}) {
      if (f <= 0.0) continue;   // the -1 of an orientation that is not graspable
      const GraspChoice c = ChooseBellyGrasp(robot, b.size_m, study, f);
      if (clear_given >= f) {
        EXPECT_EQ(c.check.verdict, GraspVerdict::kGraspable) << "box " << b.number << " f " << f;
        EXPECT_FALSE(c.turned);
      } else if (clear_turned >= f) {
        EXPECT_EQ(c.check.verdict, GraspVerdict::kGraspable) << "box " << b.number << " f " << f;
        EXPECT_TRUE(c.turned);
      } else if (clear_given > 0.0 || clear_turned > 0.0) {
        EXPECT_EQ(c.check.verdict, GraspVerdict::kBlockedByFacedLimb) << "box " << b.number << " f " << f;
        EXPECT_EQ(c.turned, clear_given <= 0.0);
        EXPECT_NE(std::string(c.check.reason).find("faced limb's parked foot"), std::string::npos);
      } else {
        EXPECT_EQ(c.check.verdict, free.check.verdict) << "box " << b.number;
        EXPECT_STREQ(c.check.reason, free.check.reason);
      }
    }
  }
}

TEST(GraspBadInput, IsInvalidNotANumber) {
  const RobotModel& robot = testing::DefaultRobot();
  EXPECT_EQ(CheckBellyGrasp(robot, Vec3(0.3, -0.2, 0.1)).verdict, GraspVerdict::kInvalidInput);
  EXPECT_EQ(SolvePadContact(robot, robot.roles.manipulation[0], Vec3(0.3, 0.1, 0.0), Vec3(0, 0, 1)).status,
            PadReach::kInvalidInput);
  EXPECT_EQ(SolvePadContact(robot, robot.tools()->faced_limb, Vec3(0.3, 0.1, 0.0), Vec3(0, 1, 0)).status,
            PadReach::kInvalidInput);   // no tool on the faced limb
}

// The biped shelf pick (behavior/biped_shelf_grasp.h, D 5.3, D 5.4): box 4 (31 cm across the
// pads, 21.5 cm along the heading, 14 cm high) on D 5.4's 1.02 m shelf, the robot in biped at
// its highest body (BipedConfig::max_height_m, 0.56 m). The window's ends put MuJoCo's pads on
// the faces; 2 cm past its far end no in-limit configuration (either servo pose) brings a pad
// to its face; the CoM with 1.5 kg at the pads is MuJoCo's subtree CoM with the box's point
// mass added. docs/manipulation.md "The biped shelf pick" takes its figures from here.
constexpr double kShelfTopM = 1.02;        // D 5.4
constexpr double kBipedMaxHeightM = 0.56;  // BipedConfig::max_height_m
const Vec3 kBox4Shelf(0.215, 0.31, 0.14);  // along the heading, across the pads, height

class BipedShelf : public testing::StrictMujocoTest {};

TEST_F(BipedShelf, Box4OnTheShelfIsReachableOnlyNearerThanTheFacedFoot) {
  const RobotModel& robot = testing::DefaultRobot();
  MjRobot mj(robot);
  ASSERT_NE(mj.m, nullptr);
  BipedShelfStudy study;
  study.body_height_m = kBipedMaxHeightM;
  study.box_mass_kg = 1.5;
  const BipedShelfCheck c = CheckBipedShelfGrasp(robot, kBox4Shelf, kShelfTopM, study);
  ASSERT_NE(c.verdict, ShelfVerdict::kInvalidInput);
  ASSERT_NE(c.verdict, ShelfVerdict::kOutOfReach);
  EXPECT_EQ(c.verdict, ShelfVerdict::kOverFacedFoot);
  std::printf("[figure] biped shelf: box 4 on %.2f m, body %.2f m: faces' centres %.3f m above the hips; centre window "
              "%.3f-%.3f m along the heading, near face at most %.3f m; faced stance foot's far edge %.3f m: the shelf "
              "must overhang it by %.3f m\n",
              kShelfTopM, kBipedMaxHeightM, c.face_centre_z_B_m, c.d_min_m, c.d_max_m, c.near_face_max_m,
              c.faced_foot_far_m, c.overhang_needed_m);
  const double a = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0), y = Vec3::UnitZ().cross(u);
  // Both ends of the window: MuJoCo's pads on the faces.
  for (const double d : {c.d_min_m, c.d_max_m}) {
    BipedShelfStudy at = study;
    at.d_search_max_m = d + 1e-9;   // the window's far end is then d
    const BipedShelfCheck e = CheckBipedShelfGrasp(robot, kBox4Shelf, kShelfTopM, at);
    ASSERT_NEAR(e.d_max_m, d, 1e-6);
    const Vec3 centre = d * u + Vec3(0, 0, c.face_centre_z_B_m);
    for (int k = 0; k < 2; ++k) {
      const int limb = robot.roles.manipulation[k];
      const double s = (robot.limbs[limb].hip_pos_B_m - centre).dot(y) >= 0.0 ? 1.0 : -1.0;
      const PadSolution& p = e.pads[k];
      ASSERT_EQ(p.status, PadReach::kOk);
      Vec3 face, axis;
      mj.PadFace(robot.limbs[limb].name, p.q_rad, p.tool_rad, p.pad_rad, &face, &axis);
      EXPECT_LT((face - (centre + s * 0.5 * kBox4Shelf.y() * y)).norm(), 1e-9) << "d " << d << " limb " << limb;
    }
  }
  // 2 cm beyond the far end: one pad's face centre cannot be reached in any in-limit pose.
  {
    const Vec3 centre = (c.d_max_m + 0.02) * u + Vec3(0, 0, c.face_centre_z_B_m);
    double worst = 0.0;
    for (int k = 0; k < 2; ++k) {
      const int limb = robot.roles.manipulation[k];
      const double s = (robot.limbs[limb].hip_pos_B_m - centre).dot(y) >= 0.0 ? 1.0 : -1.0;
      const Vec3 p = centre + s * 0.5 * kBox4Shelf.y() * y;
      worst = std::max(worst, std::min(ClosestBySearch(mj, robot, limb, p, false), ClosestBySearch(mj, robot, limb, p, true)));
    }
    std::printf("[figure] biped shelf: 2 cm past the window the closest in-limit pad face is %.1f mm from its face\n",
                1000 * worst);
    EXPECT_GT(worst, 0.002);
  }
  // The CoM with the box held at the far end: MuJoCo's subtree CoM plus the box's point mass.
  mj_resetData(mj.m, mj.d);
  const int root = mj.Qadr("root");
  for (int k = 0; k < 7; ++k) mj.d->qpos[root + k] = k == 3 ? 1.0 : 0.0;   // B at the origin, level
  for (int i = 0; i < kNumLimbs; ++i) {
    const std::string& n = robot.limbs[i].name;
    mj.d->qpos[mj.Qadr(n + "_hip_yaw")] = c.q_rad[3 * i];
    mj.d->qpos[mj.Qadr(n + "_hip_pitch")] = c.q_rad[3 * i + 1];
    mj.d->qpos[mj.Qadr(n + "_knee")] = c.q_rad[3 * i + 2];
    if (robot.wings()->On(i))
      for (const char* w : {"_wing_a", "_wing_b"}) mj.d->qpos[mj.Qadr(n + w)] = robot.wings()->deployed_rad;
  }
  for (int k = 0; k < 2; ++k) {
    const std::string& n = robot.limbs[robot.roles.manipulation[k]].name;
    mj.d->qpos[mj.Qadr(n + "_tool")] = c.pads[k].tool_rad;
    mj.d->qpos[mj.Qadr(n + "_pad")] = c.pads[k].pad_rad;
  }
  mj_kinematics(mj.m, mj.d);
  mj_comPos(mj.m, mj.d);
  const int body = mj_name2id(mj.m, mjOBJ_BODY, "body");
  const double M = mj.m->body_subtreemass[body];
  const Vec3 c_mj(mj.d->subtree_com[3 * body], mj.d->subtree_com[3 * body + 1], mj.d->subtree_com[3 * body + 2]);
  const Vec3 c_box = c.d_max_m * u + Vec3(0, 0, c.face_centre_z_B_m);
  const Vec3 c_ref = (M * c_mj + 1.5 * c_box) / (M + 1.5);
  EXPECT_LT((c.com_B_m - c_ref).norm(), 5e-4);   // the tools' pad hinges are outside LegDynamics' tibia link
  EXPECT_GT(c.com_margin_m, 0.0);
  std::printf("[figure] biped shelf: CoM with 1.5 kg at the pads (%.4f, %.4f) m in B (MuJoCo %.4f, %.4f; robot alone "
              "%.4f, %.4f), %.3f m along the heading; margin inside the two bars %.3f m\n",
              c.com_B_m.x(), c.com_B_m.y(), c_ref.x(), c_ref.y(), c_mj.x(), c_mj.y(), c.com_B_m.dot(u), c.com_margin_m);
}

// What would fix it: the body height at which box 4 on the 1.02 m shelf clears the faced foot,
// and the highest shelf the biped at 0.56 m reaches over a shelf standing on the ground.
TEST(BipedShelfFix, TheBodyHeightAndShelfHeightThatClearTheFoot) {
  const RobotModel& robot = testing::DefaultRobot();
  BipedShelfStudy study;
  double h_needed = -1.0;
  for (double h = kBipedMaxHeightM; h <= 1.2 && h_needed < 0.0; h += 0.005) {
    study.body_height_m = h;
    if (CheckBipedShelfGrasp(robot, kBox4Shelf, kShelfTopM, study).verdict == ShelfVerdict::kReachable) h_needed = h;
  }
  study.body_height_m = kBipedMaxHeightM;
  double top_max = -1.0;
  for (double z = kShelfTopM; z >= 0.0 && top_max < 0.0; z -= 0.005)
    if (CheckBipedShelfGrasp(robot, kBox4Shelf, z, study).verdict == ShelfVerdict::kReachable) top_max = z;
  std::printf("[figure] biped shelf: box 4 on %.2f m clears the faced foot from a body height of %.3f m; at %.2f m "
              "the highest shelf top it does is %.3f m\n",
              kShelfTopM, h_needed, kBipedMaxHeightM, top_max);
  // The closed form for the straight-leg bound: the faces' centres a leg length above the hips
  // can be no higher than the femur and tibia reach: a shelf near 1.02 m needs more body.
  EXPECT_GT(h_needed, kBipedMaxHeightM);
  EXPECT_GT(top_max, 0.0);
  EXPECT_LT(top_max, kShelfTopM);
  // A shelf at top_max is reachable, 1 cm higher is not (the search's step is 5 mm).
  EXPECT_EQ(CheckBipedShelfGrasp(robot, kBox4Shelf, top_max + 0.01, study).verdict, ShelfVerdict::kOverFacedFoot);
}

TEST(BipedShelfBadInput, IsInvalid) {
  const RobotModel& robot = testing::DefaultRobot();
  EXPECT_EQ(CheckBipedShelfGrasp(robot, Vec3(0.2, -0.3, 0.1), 1.0).verdict, ShelfVerdict::kInvalidInput);
  EXPECT_EQ(CheckBipedShelfGrasp(robot, kBox4Shelf, std::nan("")).verdict, ShelfVerdict::kInvalidInput);
  BipedShelfStudy bad;
  bad.step_m = 0.0;
  EXPECT_EQ(CheckBipedShelfGrasp(robot, kBox4Shelf, 1.0, bad).verdict, ShelfVerdict::kInvalidInput);
}

}  // namespace
}  // namespace alphred::task
