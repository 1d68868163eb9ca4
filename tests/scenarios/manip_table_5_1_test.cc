// D Table 5.1 through the belly pick-up (issue 13): scenarios/table_5_1/boxN.yaml, written by
// scripts/manip_table_5_1.py from src/task/table_5_1.h (the whole table: that script's `run` and
// `table`, docs/manipulation.md "D Table 5.1 run through the belly pick-up"). What fits in CI's
// time: two refusals before contact, each checked against MuJoCo's own state rather than the
// controller's view of it:
// - box 6 (25.4 x 17.8 cm), refused by the geometry check for the hip yaw;
// - box 2 (41.5 x 33 cm), which the pads alone could clamp (CheckBellyGrasp graspable), refused
//   because wherever they reach it its near end would stand on the faced limb's parked foot:
//   the foot's far edge taken from MuJoCo's foot geom in the body's frame.
// Neither box is ever touched by a pad or any other part of the robot (MuJoCo's contact list over
// the run up to 2 s after the refusal), neither moves, no fall.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "behavior/caster_mode.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "sim/package.h"
#include "task/grasp_feasibility.h"

namespace alphred {
namespace {

Scenario Box(int n) {
  return LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/table_5_1/box" + std::to_string(n) + ".yaml");
}

bool EndsWith(const char* name, const std::string& suffix) {
  const std::string n = name ? name : "";
  return n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Refusal {
  TaskRecord record;
  task::GraspChoice grasp;
  double faced_foot_far_u_m = 0.0;      // the desk's, from the encoders
  double mj_faced_foot_far_u_m = 0.0;   // MuJoCo's foot geom at the request, B's heading u
  int robot_contacts = 0;               // MuJoCo contacts between the package and any robot geom
  int pad_contacts = 0;                 // ... of them with a <limb>_pad_contact geom
  double box_moved_m = 0.0;
  bool fell = false;
  // The geometry check without the foot (the pads alone), as given and turned 90 deg.
  task::GraspCheck as_given, turned;
};

Refusal RunToRefusal(const Scenario& s) {
  Simulation sim(s);
  const mjModel* m = sim.robot_const().model();
  const mjData* d = sim.robot_const().data();
  const int box = mj_name2id(m, mjOBJ_BODY, sim::PackageBodyName(s.packages[0].name).c_str());
  const int base = mj_name2id(m, mjOBJ_BODY, "body");
  const RobotModel& robot = sim.params();
  const int faced = robot.tools()->faced_limb;
  const int foot = mj_name2id(m, mjOBJ_GEOM, (robot.limbs[faced].name + "_foot").c_str());
  EXPECT_GE(box, 0);
  EXPECT_GE(base, 0);
  EXPECT_GE(foot, 0);
  const auto* caster = dynamic_cast<const CasterMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kCaster));
  EXPECT_NE(caster, nullptr);
  Refusal out;
  if (box < 0 || base < 0 || foot < 0 || caster == nullptr) return out;
  const Vec3 p0(d->xpos[3 * box], d->xpos[3 * box + 1], d->xpos[3 * box + 2]);
  double t_stop = s.duration_s;
  bool seen = false;
  while (!sim.Done() && sim.time_s() < t_stop) {
    sim.Tick();
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      for (const auto& [mine, other] : {std::pair{con.geom1, con.geom2}, std::pair{con.geom2, con.geom1}}) {
        if (m->body_rootid[m->geom_bodyid[mine]] != box) continue;
        if (m->body_rootid[m->geom_bodyid[other]] != base) continue;
        ++out.robot_contacts;
        if (EndsWith(mj_id2name(m, mjOBJ_GEOM, other), "_pad_contact")) ++out.pad_contacts;
      }
    }
    const ManipTaskDesk& desk = caster->manipulation_tasks();
    if (!seen && desk.count() > 0) {
      seen = true;
      t_stop = sim.time_s() + 2.0;
      // The foot's far edge along the faced limb's heading, in B (MuJoCo's body frame).
      const Vec3 p_W(d->geom_xpos[3 * foot] - d->xpos[3 * base], d->geom_xpos[3 * foot + 1] - d->xpos[3 * base + 1],
                     d->geom_xpos[3 * foot + 2] - d->xpos[3 * base + 2]);
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * base);
      const Vec3 p_B = R_WB.transpose() * p_W;
      const double a = robot.limbs[faced].limb_angle_rad;
      out.mj_faced_foot_far_u_m = p_B.x() * std::cos(a) + p_B.y() * std::sin(a) + m->geom_size[3 * foot];
    }
  }
  const ManipTaskDesk& desk = caster->manipulation_tasks();
  EXPECT_EQ(desk.count(), 1);
  if (desk.count() < 1) return out;
  out.record = desk.record(0);
  out.grasp = desk.grasp(0);
  out.faced_foot_far_u_m = desk.faced_foot_far_u_m(0);
  const Vec3 size(s.packages[0].size_m[0], s.packages[0].size_m[1], s.packages[0].size_m[2]);
  out.as_given = task::CheckBellyGrasp(robot, size, desk.study());
  out.turned = task::CheckBellyGrasp(robot, Vec3(size.y(), size.x(), size.z()), desk.study());
  const Vec3 p1(d->xpos[3 * box], d->xpos[3 * box + 1], d->xpos[3 * box + 2]);
  out.box_moved_m = (p1 - p0).norm();
  out.fell = sim.metrics().fell;
  return out;
}

void ExpectUntouched(const Refusal& r) {
  EXPECT_EQ(r.record.status, TaskStatus::kRefused) << r.record.reason;
  EXPECT_NE(std::string(r.record.reason).find("refused before contact"), std::string::npos) << r.record.reason;
  EXPECT_LT(r.record.t_contact_s, 0.0);
  EXPECT_EQ(r.pad_contacts, 0);
  EXPECT_EQ(r.robot_contacts, 0);
  EXPECT_LT(r.box_moved_m, 0.002);
  EXPECT_FALSE(r.fell);
}

TEST(ManipTable51, Box6IsRefusedBeforeAnyContactForTheHipYaw) {
  const Scenario s = Box(6);
  ASSERT_EQ(s.packages.size(), 1u);
  EXPECT_NEAR(s.packages[0].size_m[0], 0.254, 1e-9);
  const Refusal r = RunToRefusal(s);
  std::printf("[figure] table 5.1 box 6: %s \"%s\" (verdict %s, hip yaw needed %.1f deg in front); robot-box contacts %d, "
              "pad-box %d; box moved %.2f mm\n",
              ToString(r.record.status), r.record.reason, task::ToString(r.grasp.check.verdict),
              r.grasp.check.front_yaw_needed_rad * 180.0 / std::numbers::pi, r.robot_contacts, r.pad_contacts, 1e3 * r.box_moved_m);
  ExpectUntouched(r);
  EXPECT_EQ(r.grasp.check.verdict, task::GraspVerdict::kNoFrontGrasp);
  EXPECT_NE(std::string(r.record.reason).find("hip-yaw range"), std::string::npos) << r.record.reason;
}

TEST(ManipTable51, Box2IsRefusedBeforeAnyContactBecauseItWouldStandOnTheFacedFoot) {
  const Scenario s = Box(2);
  ASSERT_EQ(s.packages.size(), 1u);
  const Refusal r = RunToRefusal(s);
  const Vec3 size(s.packages[0].size_m[0], s.packages[0].size_m[1], s.packages[0].size_m[2]);
  // The pads alone: graspable in some orientation (the geometry check without the foot).
  const task::GraspCheck& as_given = r.as_given;
  const task::GraspCheck& turned = r.turned;
  std::printf("[figure] table 5.1 box 2: %s \"%s\"; faced foot's far edge %.4f m out (MuJoCo %.4f); as given %s, "
              "near face at the window's end %.4f m; turned %s, %.4f m; robot-box contacts %d, pad-box %d; box moved "
              "%.2f mm\n",
              ToString(r.record.status), r.record.reason, r.faced_foot_far_u_m, r.mj_faced_foot_far_u_m,
              task::ToString(as_given.verdict), as_given.front_d_max_m - 0.5 * size.x(), task::ToString(turned.verdict),
              turned.front_d_max_m - 0.5 * size.y(), r.robot_contacts, r.pad_contacts, 1e3 * r.box_moved_m);
  ExpectUntouched(r);
  EXPECT_EQ(r.grasp.check.verdict, task::GraspVerdict::kBlockedByFacedLimb);
  EXPECT_TRUE(as_given.verdict == task::GraspVerdict::kGraspable || turned.verdict == task::GraspVerdict::kGraspable);
  // The desk's foot (encoders through the kinematics) is MuJoCo's; the body's 0.02 rad tilt on its
  // casters and the encoders' quantization keep them within a millimetre.
  EXPECT_NEAR(r.faced_foot_far_u_m, r.mj_faced_foot_far_u_m, 1e-3);
  // Every orientation the pads reach puts the near face inside MuJoCo's foot.
  if (as_given.verdict == task::GraspVerdict::kGraspable) {
    EXPECT_LT(as_given.front_d_max_m - 0.5 * size.x(), r.mj_faced_foot_far_u_m);
  }
  if (turned.verdict == task::GraspVerdict::kGraspable) {
    EXPECT_LT(turned.front_d_max_m - 0.5 * size.y(), r.mj_faced_foot_far_u_m);
  }
}

}  // namespace
}  // namespace alphred
