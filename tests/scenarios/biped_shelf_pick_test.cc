// Issue 13's biped shelf pick, scenarios/biped_shelf_pick.yaml on the EKF: box 4 with 1.5 kg on
// D 5.4's 1.02 m shelf, the robot in biped (D 5.3). The pads reach the box's faces at the
// shelf's height only nearer than the faced stance foot (behavior/biped_shelf_grasp.h), so a
// shelf standing on the ground in front of the robot is out of reach: the pick is refused
// before contact. Checked against MuJoCo's own state rather than the controller's view: the box
// is never touched by any robot geom (MuJoCo's contact list over the whole run) and does not
// move; the box's place along the faced limb's heading the desk used is MuJoCo's within 2 cm
// and beyond the window's far end; the faced stance foot the check assumes is MuJoCo's foot geom
// within 1 cm. No fall; the entry completes and the support margin the mode reports stays
// positive at every cycle it holds a support.
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "behavior/biped_mode.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "sim/package.h"

namespace alphred {
namespace {

TEST(BipedShelfPick, RefusedBeforeContactTheBoxUntouchedNoFall) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/biped_shelf_pick.yaml");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  ASSERT_EQ(s.packages.size(), 1u);
  Simulation sim(s);
  const mjModel* m = sim.robot_const().model();
  const mjData* d = sim.robot_const().data();
  const int box = mj_name2id(m, mjOBJ_BODY, sim::PackageBodyName(s.packages[0].name).c_str());
  const int base = mj_name2id(m, mjOBJ_BODY, "body");
  const RobotModel& robot = sim.params();
  const int faced = robot.tools()->faced_limb;
  const int foot = mj_name2id(m, mjOBJ_GEOM, (robot.limbs[faced].name + "_foot").c_str());
  ASSERT_GE(box, 0);
  ASSERT_GE(base, 0);
  ASSERT_GE(foot, 0);
  const auto* biped = dynamic_cast<const BipedMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kBiped));
  ASSERT_NE(biped, nullptr);
  const double a = robot.limbs[faced].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0);
  const Vec3 p0(d->xpos[3 * box], d->xpos[3 * box + 1], d->xpos[3 * box + 2]);
  int robot_contacts = 0;
  bool seen = false;
  double mj_box_u_m = 0.0, mj_foot_far_u_m = 0.0, min_margin = std::numeric_limits<double>::infinity();
  while (!sim.Done()) {
    sim.Tick();
    for (int c = 0; c < d->ncon; ++c) {
      const int b1 = m->body_rootid[m->geom_bodyid[d->contact[c].geom1]];
      const int b2 = m->body_rootid[m->geom_bodyid[d->contact[c].geom2]];
      if ((b1 == box && b2 == base) || (b1 == base && b2 == box)) ++robot_contacts;
    }
    if (const auto* now = dynamic_cast<const BipedMode*>(&sim.stack().machine().controller())) {
      const ModeProgress p = now->progress();
      if (std::isfinite(p.support_margin_m) && p.phase != ModePhase::kDone) min_margin = std::min(min_margin, p.support_margin_m);
    }
    if (!seen && biped->picks().count() > 0) {
      seen = true;
      // MuJoCo's box centre and faced foot in B at the request, along the heading u.
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * base);
      const Vec3 p_WB(d->xpos[3 * base], d->xpos[3 * base + 1], d->xpos[3 * base + 2]);
      const Vec3 box_B = R_WB.transpose() * (Vec3(d->xpos[3 * box], d->xpos[3 * box + 1], d->xpos[3 * box + 2]) - p_WB);
      const Vec3 foot_B =
          R_WB.transpose() * (Vec3(d->geom_xpos[3 * foot], d->geom_xpos[3 * foot + 1], d->geom_xpos[3 * foot + 2]) - p_WB);
      mj_box_u_m = box_B.dot(u);
      mj_foot_far_u_m = foot_B.dot(u) + m->geom_size[3 * foot];
    }
  }
  ASSERT_TRUE(seen) << "the biped mode never took the pick";
  ASSERT_EQ(biped->picks().count(), 1);
  const TaskRecord& rec = biped->picks().record(0);
  const BipedShelfCheck& check = biped->picks().check(0);
  const Vec3& place = biped->picks().placement(0);
  const Vec3 p1(d->xpos[3 * box], d->xpos[3 * box + 1], d->xpos[3 * box + 2]);
  std::printf("[figure] biped_shelf_pick: %s \"%s\"; verdict %s, window %.3f-%.3f m, near face at most %.3f m, faced foot "
              "%.3f m (MuJoCo %.3f), overhang needed %.3f m; box %.3f m out (MuJoCo %.3f); robot-box contacts %d; box "
              "moved %.2f mm; least support margin %.4f m\n",
              ToString(rec.status), rec.reason, ToString(check.verdict), check.d_min_m, check.d_max_m,
              check.near_face_max_m, check.faced_foot_far_m, mj_foot_far_u_m, check.overhang_needed_m, place.x(),
              mj_box_u_m, robot_contacts, 1e3 * (p1 - p0).norm(), min_margin);
  EXPECT_EQ(rec.status, TaskStatus::kRefused);
  EXPECT_NE(std::string(rec.reason).find("refused before contact"), std::string::npos) << rec.reason;
  EXPECT_NE(std::string(rec.reason).find("beyond the free pair's reach"), std::string::npos) << rec.reason;
  EXPECT_EQ(check.verdict, ShelfVerdict::kOverFacedFoot);
  EXPECT_NEAR(place.x(), mj_box_u_m, 0.02);
  EXPECT_GT(mj_box_u_m, check.d_max_m + 0.02);
  EXPECT_NEAR(check.faced_foot_far_m, mj_foot_far_u_m, 0.01);
  EXPECT_EQ(robot_contacts, 0);
  EXPECT_LT((p1 - p0).norm(), 0.002);
  EXPECT_FALSE(sim.metrics().fell) << sim.metrics().fall_reason;
  EXPECT_GT(min_margin, 0.0);
  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> transitions;
  sim.stack().machine().Report(sim.time_s(), &timeline, &transitions);
  ASSERT_EQ(transitions.size(), 1u);
  EXPECT_TRUE(transitions[0].ok) << transitions[0].reason;
  EXPECT_GT(transitions[0].min_support_margin_m, 0.0);
}

}  // namespace
}  // namespace alphred
