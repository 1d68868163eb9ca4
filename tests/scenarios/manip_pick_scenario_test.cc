// scenarios/pick_box4.yaml through the mode machine on the EKF (issue 13): omni -> caster (the
// belly), then the pick of box 4. What this build does with it, checked against the truth:
// the geometry check before contact (the grasp verdict), the IR scan of D 5.2.3 (dimensions
// against the scenario's box), the box never touched by the scan (its final pose is its
// initial one), no fall. Variations: the box's mass (0-3 kg,
// the range), a box the pair cannot clamp (D Table 5.1 box 5), a box within reach.
#include <algorithm>
#include <array>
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

namespace alphred {
namespace {

Scenario PickBox4() { return LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/pick_box4.yaml"); }

void SetPackage(Scenario* s, const Vec3& size_m, double mass_kg, const Vec3& pos_W_m) {
  sim::PackageConfig& p = s->packages[0];
  p.size_m = {size_m.x(), size_m.y(), size_m.z()};
  p.mass_kg = mass_kg;
  p.pos_W_m = {pos_W_m.x(), pos_W_m.y(), pos_W_m.z()};
  TaskRequest& r = s->tasks[0].request;
  r.package_size_m = size_m;
  r.point_W_m = pos_W_m;
}

struct Outcome {
  TaskRecord record;
  task::GraspChoice grasp;
  Vec3 placement = Vec3::Zero();
  bool scanned = false;
  task::BoxScan scan;
  double clamp_nm = 0.0;
  std::array<double, 2> clamp_n{};
  double clamp_slide_m = 0.0;   // the feet's mean X move while the cap rose (the slide watch)
  double box_moved_m = 0.0;
  bool fell = false;
  // MuJoCo's own pad-face contacts (mj_contactForce) over the first 0.3 s with both pads on
  // the faces (the auto-clamp's cap still at its initial 3 N m): mean normal force and contact
  // height of each pad (by limb order), and the box's largest tilt from upright then.
  std::array<double, 2> pad_normal_n{}, pad_contact_z_m{};
  int pad_samples = 0;
  double box_tilt_deg = 0.0;
  // Over the same samples: the pads' samples (two per sample) with at least 3 contacts with
  // the box, and the mean distance of a pad's pressure centre (normal forces' centre) from its
  // centre, along its face.
  int pad_multi_samples = 0;
  double pad_centre_off_m = 0.0;
  // The box's largest tilt from upright while both pads touched it (the whole run), and how far
  // its sprung faces were pushed in at most (MuJoCo's slide joints; 0 until F_y).
  double box_tilt_all_deg = 0.0;
  double face_in_max_m = 0.0;
  double pad_depth_max_m = 0.0;
  // The end of the run: the package on the back (latched, or resting as the latch takes it) and
  // upright (sim::PackageState), its height, the magnet's report; the mass estimates of the
  // pause after lift-off; the largest excess of any hinge joint over its MuJoCo range.
  bool on_back = false, upright = false, latched = false, lifted = false;
  double box_z_m = 0.0;
  task::MassEstimate mass_pitch, mass_ls;
  double joint_over_limit_rad = 0.0;
  std::string joint_over_limit = "none";
  double face_q_max_m = -1.0;     // the plates' slide at most (> 0: out past the travel's end, the soft limit)   // the deepest pad-box contact (MuJoCo's soft contact's penetration)
};

bool IsPadContactGeom(const mjModel* m, int g) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  const std::string n = name ? name : "";
  const std::string suffix = "_pad_contact";
  return n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Adds one sample of the pads' contacts with the package to o (both pads must touch): the
// pads are the robot's collision geoms <limb>_pad_contact (robots/generate.py).
void ProbePads(const sim::MujocoRobot& robot, const std::string& package_body, bool first_samples, Outcome* o) {
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  const int box = mj_name2id(m, mjOBJ_BODY, package_body.c_str());
  int first_pad = -1;   // the pads by geom id: slot 0 the lower id (the lower limb number)
  for (int g = 0; g < m->ngeom && first_pad < 0; ++g)
    if (IsPadContactGeom(m, g)) first_pad = g;
  std::array<double, 2> f{}, z{};
  std::array<Vec3, 2> centre{Vec3::Zero(), Vec3::Zero()};
  std::array<int, 2> seen{}, geom{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    for (const auto& [pad_geom, other] : {std::pair{con.geom1, con.geom2}, std::pair{con.geom2, con.geom1}}) {
      if (m->body_rootid[m->geom_bodyid[other]] != box || !IsPadContactGeom(m, pad_geom)) continue;
      const int slot = pad_geom == first_pad ? 0 : 1;
      mjtNum w[6];
      mj_contactForce(m, d, c, w);
      f[slot] += w[0];
      z[slot] += w[0] * con.pos[2];
      centre[slot] += w[0] * Vec3(con.pos[0], con.pos[1], con.pos[2]);
      geom[slot] = pad_geom;
      ++seen[slot];
      o->pad_depth_max_m = std::max(o->pad_depth_max_m, -con.dist);
    }
  }
  if (seen[0] == 0 || seen[1] == 0) return;
  for (const char* face : {"_face_p", "_face_n"}) {
    const int j = mj_name2id(m, mjOBJ_JOINT, (package_body + face).c_str());
    if (j < 0) continue;
    const double q = d->qpos[m->jnt_qposadr[j]];
    o->face_in_max_m = std::max(o->face_in_max_m, -q);
    o->face_q_max_m = std::max(o->face_q_max_m, q);
  }
  const double zz = d->xmat[9 * box + 8];   // the box's z axis . world z
  const double tilt_deg = std::acos(std::min(1.0, zz)) * 180.0 / std::numbers::pi;
  o->box_tilt_all_deg = std::max(o->box_tilt_all_deg, tilt_deg);
  if (!first_samples) return;
  for (int i = 0; i < 2; ++i) {
    if (f[i] <= 0.0) continue;
    o->pad_normal_n[i] += f[i];
    o->pad_contact_z_m[i] += z[i] / f[i];
    // The pressure centre off the pad's centre, in the face's plane (the geom's y is its normal).
    const int g = geom[i];
    const Vec3 c_W(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    const Vec3 n_W(d->geom_xmat[9 * g + 1], d->geom_xmat[9 * g + 4], d->geom_xmat[9 * g + 7]);
    Vec3 off = centre[i] / f[i] - c_W;
    off -= off.dot(n_W) * n_W;
    o->pad_centre_off_m += off.norm() / 2;
    if (seen[i] >= 3) ++o->pad_multi_samples;
  }
  ++o->pad_samples;
  o->box_tilt_deg = std::max(o->box_tilt_deg, tilt_deg);
}

Outcome RunPick(const Scenario& s) {
  Simulation sim(s);
  const Vec3 p0(s.packages[0].pos_W_m[0], s.packages[0].pos_W_m[1], s.packages[0].pos_W_m[2]);
  Outcome out;
  const std::string package_body = sim::PackageBodyName(s.packages[0].name);
  const mjModel* m = sim.robot_const().model();
  while (!sim.Done()) {
    sim.Tick();
    ProbePads(sim.robot_const(), package_body, out.pad_samples < 300, &out);
    const mjData* d = sim.robot_const().data();
    // The actuated joints (the pads' passive hinges are pushed into their soft stops by a box
    // that slips between them).
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      if (m->actuator_trntype[a] != mjTRN_JOINT || m->jnt_type[j] != mjJNT_HINGE || !m->jnt_limited[j]) continue;
      const double q = d->qpos[m->jnt_qposadr[j]];
      const double over = std::max(m->jnt_range[2 * j] - q, q - m->jnt_range[2 * j + 1]);
      if (over > out.joint_over_limit_rad) {
        out.joint_over_limit_rad = over;
        out.joint_over_limit = mj_id2name(m, mjOBJ_JOINT, j);
      }
    }
  }
  const sim::PackageState end = sim.robot_const().PackageStates()[0];
  out.on_back = end.on_back;
  out.upright = end.upright;
  out.box_z_m = end.pos_W_m.z();
  out.latched = sim.robot_const().sensors().magnet_latched;
  for (int i = 0; i < 2 && out.pad_samples > 0; ++i) {
    out.pad_normal_n[i] /= out.pad_samples;
    out.pad_contact_z_m[i] /= out.pad_samples;
  }
  if (out.pad_samples > 0) out.pad_centre_off_m /= out.pad_samples;
  const auto* caster = dynamic_cast<const CasterMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kCaster));
  EXPECT_NE(caster, nullptr);
  if (caster == nullptr) return out;
  const ManipTaskDesk& desk = caster->manipulation_tasks();
  EXPECT_EQ(desk.count(), 1);
  if (desk.count() < 1) return out;
  out.record = desk.record(0);
  out.grasp = desk.grasp(0);
  out.placement = desk.placement(0);
  out.scanned = desk.scanned(0);
  out.scan = desk.scan(0);
  out.clamp_nm = desk.clamp_torque_nm(0);
  out.clamp_n = desk.clamp_force_n(0);
  out.clamp_slide_m = desk.clamp_slide_m(0);
  out.lifted = desk.lifted(0);
  out.mass_pitch = desk.mass_hip_pitch(0);
  out.mass_ls = desk.mass_least_squares(0);
  out.box_moved_m = (sim.robot_const().PackageStates()[0].pos_W_m - p0).norm();
  out.fell = sim.metrics().fell;
  return out;
}

constexpr double kPi = std::numbers::pi;

// The lift (D 5.2.2, 5.2.4, 6.1; docs/manipulation.md "The lift"): up to 1 kg the box ends on
// the back, latched and upright, its mass from the pause after lift-off within 10 % or 0.15 kg
// (the band); heavier, the lift-off grip (14 N a pad, under the faces' 15 N yield so the
// box keeps the width the back needs; 2 mu F = 16.8 N at mu 0.6) slips: the slip watch sets the
// box down, upright on the ground, and the pick fails with that reason. No actuated joint over
// its range (MuJoCo's qpos against jnt_range), no fall.
void ExpectLift(const Outcome& o, double mass_kg) {
  std::printf("[figure] pick_box4 %.1f kg lift: %s, \"%s\"; lifted %d, mass %.3f kg (least squares) / %.3f kg (hip "
              "pitch); latched %d, on the back %d, upright %d, box at z %.3f m; joints over their range by %.4f rad at most (%s)\n",
              mass_kg, ToString(o.record.status), o.record.reason, o.lifted ? 1 : 0, o.mass_ls.mass_kg, o.mass_pitch.mass_kg,
              o.latched ? 1 : 0, o.on_back ? 1 : 0, o.upright ? 1 : 0, o.box_z_m, o.joint_over_limit_rad,
              o.joint_over_limit.c_str());
  EXPECT_TRUE(o.lifted);
  EXPECT_TRUE(o.upright);
  EXPECT_LT(o.joint_over_limit_rad, 0.01);
  if (mass_kg <= 1.0) {
    EXPECT_EQ(o.record.status, TaskStatus::kOk) << o.record.reason;
    EXPECT_TRUE(o.latched);
    EXPECT_TRUE(o.on_back);
    ASSERT_EQ(o.mass_ls.status, task::MassEstimateStatus::kOk);
    EXPECT_NEAR(o.mass_ls.mass_kg, mass_kg, std::max(0.1 * mass_kg, 0.15));
  } else {
    EXPECT_EQ(o.record.status, TaskStatus::kFailed);
    EXPECT_NE(std::string(o.record.reason).find("slip"), std::string::npos) << o.record.reason;
    EXPECT_FALSE(o.on_back);
    EXPECT_NEAR(o.box_z_m, 0.07, 0.01);   // set down on the ground
  }
}

TEST(ManipPickScenario, Box4IsScannedWithin1cmAndClampedWhereItsFacesFlexAtEveryMass) {
  for (const double mass : {1.0, 2.0, 3.0}) {
    Scenario s = PickBox4();
    const Vec3 p0(s.packages[0].pos_W_m[0], s.packages[0].pos_W_m[1], s.packages[0].pos_W_m[2]);
    // Box 4 (31 x 21.5 x 14 cm) given with its 31 cm across the pads: its y faces (the sprung ones) clamped.
    SetPackage(&s, Vec3(0.215, 0.31, 0.14), mass, p0);
    const Outcome o = RunPick(s);
    std::printf("[figure] pick_box4 %.1f kg: %s, \"%s\"; scan X %.4f (%s) Y %.4f Z %.4f m (truth 0.215 0.31 0.14); "
                "clamp cap %.2f N m, D (5.1) %.1f / %.1f N (face yield %.0f N); box moved %.4f m; fell %d\n",
                mass, ToString(o.record.status), o.record.reason, o.scan.size_m.x(), o.scan.deduced[0] ? "deduced" : "measured",
                o.scan.size_m.y(), o.scan.size_m.z(), o.clamp_nm, o.clamp_n[0], o.clamp_n[1], s.packages[0].face_yield_n,
                o.box_moved_m, o.fell ? 1 : 0);
    std::printf("[figure] pick_box4 %.1f kg, first 0.3 s of both pads on the faces (MuJoCo contacts): %d of %d pad "
                "samples with >= 3 contacts, pressure centre on average %.1f mm off the pad's centre, box tilt up to "
                "%.2f deg (%.2f deg while clamped), faces pushed in up to %.2f mm, pad contacts up to %.2f mm deep, feet moved along X %.2f mm while the cap rose\n",
                mass, o.pad_multi_samples, 2 * o.pad_samples, 1e3 * o.pad_centre_off_m, o.box_tilt_deg, o.box_tilt_all_deg, 1e3 * o.face_in_max_m,
                1e3 * o.pad_depth_max_m, 1e3 * o.clamp_slide_m);
    EXPECT_EQ(o.record.kind, TaskKind::kPick);
    EXPECT_EQ(o.grasp.check.verdict, task::GraspVerdict::kGraspable);
    EXPECT_FALSE(o.grasp.turned);
    ASSERT_TRUE(o.scanned);
    // The clamped faces from the two sides, the height by rising (D 5.2.3).
    EXPECT_TRUE(o.scan.measured[1]);
    EXPECT_TRUE(o.scan.measured[2]);
    EXPECT_NEAR(o.scan.size_m.y(), 0.31, 0.01);
    EXPECT_NEAR(o.scan.size_m.z(), 0.14, 0.01);
    // Its far end along the heading lies beyond the legs' reach: deduced from Table 5.1.
    EXPECT_TRUE(o.scan.deduced[0]);
    EXPECT_NEAR(o.scan.size_m.x(), 0.215, 0.01);
    // Auto-clamp (D 5.2.1): the cap rose from 3 N m until the faces flexed; D (5.1)'s force
    // at that cap against the faces' yield force F_y (the package's spring preload). The flex
    // is seen past F_y: 1 mm of the pair's error is k x 0.5 mm = 1 N more per face, plus the
    // cap's 2 N m/s ramp over the encoders' steps; (5.1) itself reads the lever's force, not
    // the face's (docs/manipulation.md "The static check of D (5.1)"). Band: -20 % .. +30 %.
    EXPECT_GT(o.clamp_nm, 3.0);
    for (const double f : o.clamp_n) {
      EXPECT_GT(f, 0.8 * s.packages[0].face_yield_n);
      EXPECT_LT(f, 1.3 * s.packages[0].face_yield_n);
    }
    ExpectLift(o, mass);
    // The multi-point pad (robots/generate.py): most samples of both pads on the faces have >= 3
    // contacts (the rest: the first touch, before the tilt hinge lays the pad flush), the
    // pressure centre near the pad's centre (the disc's one point sat up to 2.5 cm off it).
    EXPECT_GT(o.pad_multi_samples, 0.9 * 2 * o.pad_samples);
    EXPECT_LT(o.pad_centre_off_m, 0.005);
    EXPECT_LT(o.box_tilt_deg, 0.2);
    EXPECT_LT(o.clamp_slide_m, 0.0005);   // the slide watch's figure, far under its 1.5 mm
    EXPECT_FALSE(o.fell);
  }
}

// "Empty" is the cardboard alone, 0.1 kg (the loader's least mass for the faces' springs, 1 ms
// integrator stability, is 0.08 kg). Ground friction holds it with 0.6 N and its weight resists
// a roll about its bottom edge with 0.15 N m: the pads must press alike (the per-pad torque
// limit with the yaws' gravity term) and at the box's centre height (the multi-point pad), or it
// slides and rolls between them and a roll's closure reads as a flex (docs/manipulation.md "The
// empty box"). Checked in MuJoCo: the box's tilt from upright while both pads touch it.
TEST(ManipPickScenario, TheEmptyBox4IsScannedAndClampedWhereItsFacesFlexWithoutRolling) {
  Scenario s = PickBox4();
  const Vec3 p0(s.packages[0].pos_W_m[0], s.packages[0].pos_W_m[1], s.packages[0].pos_W_m[2]);
  SetPackage(&s, Vec3(0.215, 0.31, 0.14), 0.1, p0);
  const Outcome o = RunPick(s);
  std::printf("[figure] pick_box4 0.1 kg: %s, \"%s\"; scan X %.4f (%s) Y %.4f Z %.4f m; clamp cap %.2f N m, D (5.1) %.1f / %.1f N "
              "(face yield %.0f N); box moved %.4f m; fell %d\n",
              ToString(o.record.status), o.record.reason, o.scan.size_m.x(), o.scan.deduced[0] ? "deduced" : "measured",
              o.scan.size_m.y(), o.scan.size_m.z(), o.clamp_nm, o.clamp_n[0],
              o.clamp_n[1], s.packages[0].face_yield_n, o.box_moved_m, o.fell ? 1 : 0);
  std::printf("[figure] pick_box4 0.1 kg, first 0.3 s of both pads on the faces at the 3 N m cap (MuJoCo contacts): "
              "normal force %.3f / %.3f N, pressure centre height %.4f / %.4f m (box centre %.3f), %d of %d pad samples "
              "with >= 3 contacts, pressure centre on average %.1f mm off the pad's centre, box tilt up to %.2f deg "
              "(%.2f deg while clamped), faces pushed in up to %.2f mm (out past the limit up to %.2f mm), pad contacts up to %.2f mm deep, feet moved along X %.2f mm while the cap rose\n",
              o.pad_normal_n[0], o.pad_normal_n[1], o.pad_contact_z_m[0], o.pad_contact_z_m[1], p0.z(), o.pad_multi_samples,
              2 * o.pad_samples, 1e3 * o.pad_centre_off_m, o.box_tilt_deg, o.box_tilt_all_deg, 1e3 * o.face_in_max_m,
              1e3 * o.face_q_max_m, 1e3 * o.pad_depth_max_m, 1e3 * o.clamp_slide_m);
  ASSERT_EQ(o.pad_samples, 300);
  ASSERT_TRUE(o.scanned);
  EXPECT_NEAR(o.scan.size_m.y(), 0.31, 0.01);
  EXPECT_NEAR(o.scan.size_m.z(), 0.14, 0.01);
  // The pads press alike (to 2 %: before the gravity term 4.41 against 4.64 N, 5 %) and at the
  // box's centre height, to 5 mm (the disc's one point sat on opposite rims, 4.8 cm apart).
  EXPECT_NEAR(o.pad_normal_n[0] / o.pad_normal_n[1], 1.0, 0.02);
  for (const double z : o.pad_contact_z_m) EXPECT_NEAR(z, p0.z(), 0.005);
  // No roll: the box stays upright as the pads close (the roll that read as a flex was 0.7-1.3
  // deg); the lift then pitches it a few degrees on its way over.
  EXPECT_LT(o.box_tilt_deg, 0.2);
  // Clamped where its faces flex, as the loaded boxes (the same band), then lifted and latched.
  ExpectLift(o, 0.1);
  for (const double f : o.clamp_n) {
    EXPECT_GT(f, 0.8 * s.packages[0].face_yield_n);
    EXPECT_LT(f, 1.3 * s.packages[0].face_yield_n);
  }
  EXPECT_GT(o.pad_multi_samples, 0.9 * 2 * o.pad_samples);
  EXPECT_LT(o.clamp_slide_m, 0.0005);
  EXPECT_FALSE(o.fell);
}

TEST(ManipPickScenario, ABoxThePairCannotClampIsRefusedWithTheHipYawReason) {
  Scenario s = PickBox4();
  const Vec3 p0(0.5303, 0.5303, 0.07);   // 0.75 m out: clear of the faced limb's parked foot (box 5 is 26 cm long)
  SetPackage(&s, Vec3(0.26, 0.195, 0.14), 1.0, p0);   // D Table 5.1 box 5
  const Outcome o = RunPick(s);
  EXPECT_EQ(o.record.status, TaskStatus::kRefused);
  EXPECT_EQ(o.grasp.check.verdict, task::GraspVerdict::kNoFrontGrasp);
  EXPECT_EQ(o.grasp.check.front_reason, task::PadReach::kHipYawLimit);
  EXPECT_NE(std::string(o.record.reason).find("hip-yaw range"), std::string::npos) << o.record.reason;
  EXPECT_LT(o.box_moved_m, 0.002);
  EXPECT_FALSE(o.fell);
}

TEST(ManipPickScenario, Box4TurnedTheWrongWayIsRefusedForItsYaw) {
  Scenario s = PickBox4();
  s.packages[0].yaw_deg = 135.0;   // its 31 cm faces now face along the heading, not the pads
  s.tasks[0].request.package_yaw_rad = 135.0 * kPi / 180.0;
  s.packages[0].pos_W_m = {0.5303, 0.5303, 0.07};
  const Outcome o = RunPick(s);
  EXPECT_EQ(o.record.status, TaskStatus::kRefused);
  EXPECT_NEAR(o.placement.z(), 0.5 * kPi, 0.05);
  // Beyond reach is checked before the yaw: the reason names the first failing condition.
  EXPECT_NE(std::string(o.record.reason).find("refused before contact"), std::string::npos) << o.record.reason;
  EXPECT_FALSE(o.fell);
}

}  // namespace
}  // namespace alphred
