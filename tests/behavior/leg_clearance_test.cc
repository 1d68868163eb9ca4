// The tripod entry's clearance geometry (behavior/known_terrain.h, leg_clearance.h,
// tripod_placement.h) against independent references:
//   - the segment-box distance against MuJoCo's own capsule-box and sphere-box colliders
//     (mj_collision with a margin reports the surfaces' distance) and a dense scan of the
//     closed-form point-box distance;
//   - the leg's link points against MuJoCo's forward kinematics of the robot's MJCF (the femur
//     and tibia bodies' origins, the foot geom), and the envelope's radii against its geoms;
//   - the placement: no box near leaves the model pose untouched; mode_tour's wall in front of
//     limb 1 (the body where the trot ends at seed 2) turns the pose until every leg clears it
//     by the margin at every stop of the entry, which the untouched pose does not.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "../testing/default_robot.h"
#include "behavior/known_terrain.h"
#include "behavior/leg_clearance.h"
#include "behavior/tripod_placement.h"
#include "core/so3.h"
#include "sim/mujoco_robot.h"

namespace alphred {
namespace {

KnownBox Box(const Vec3& centre, const Vec3& size) { return {centre - 0.5 * size, centre + 0.5 * size}; }

double ScanDistance(const Vec3& a, const Vec3& b, const KnownBox& box) {
  double d = 1e9;
  for (int k = 0; k <= 20000; ++k) d = std::fmin(d, PointBoxDistance(a + (k / 20000.0) * (b - a), box));
  return d;
}

// MuJoCo's distance between a capsule (a -> b, radius r; r and a == b: a sphere) and a box,
// from its collider with a 1 m margin.
double MujocoDistance(const Vec3& a, const Vec3& b, double r, const KnownBox& box, bool sphere) {
  const Vec3 c = 0.5 * (box.min_W_m + box.max_W_m), h = 0.5 * (box.max_W_m - box.min_W_m);
  char xml[1024];
  if (sphere)
    std::snprintf(xml, sizeof xml,
                  "<mujoco><worldbody><geom type='box' pos='%.9f %.9f %.9f' size='%.9f %.9f %.9f' margin='1'/>"
                  "<body pos='%.9f %.9f %.9f'><freejoint/><geom type='sphere' size='%.9f' margin='1'/></body>"
                  "</worldbody></mujoco>",
                  c.x(), c.y(), c.z(), h.x(), h.y(), h.z(), a.x(), a.y(), a.z(), r);
  else
    std::snprintf(xml, sizeof xml,
                  "<mujoco><worldbody><geom type='box' pos='%.9f %.9f %.9f' size='%.9f %.9f %.9f' margin='1'/>"
                  "<body><freejoint/><geom type='capsule' fromto='%.9f %.9f %.9f %.9f %.9f %.9f' size='%.9f' margin='1'/></body>"
                  "</worldbody></mujoco>",
                  c.x(), c.y(), c.z(), h.x(), h.y(), h.z(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), r);
  const std::string path = ::testing::TempDir() + "leg_clearance_test.xml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(xml, f);
  std::fclose(f);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  if (!m) return NAN;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  double dist = 1e9;
  for (int i = 0; i < d->ncon; ++i) dist = std::fmin(dist, d->contact[i].dist);
  mj_deleteData(d);
  mj_deleteModel(m);
  return dist;
}

TEST(KnownTerrain, SegmentBoxDistanceMatchesMujocoAndAScan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  const KnownBox box = Box(Vec3(0.1, -0.05, 0.3), Vec3(0.1, 0.3, 0.6));
  int compared = 0;
  for (int k = 0; k < 40; ++k) {
    const Vec3 a(u(rng), u(rng), 0.3 + u(rng)), b(u(rng), u(rng), 0.3 + u(rng));
    const double r = 0.025;
    const double mine = SegmentBoxDistance(a, b, box);
    EXPECT_NEAR(mine, ScanDistance(a, b, box), 1e-4) << k;
    if (mine - r > 0.02 && mine - r < 0.5) {   // separated: MuJoCo's collider within its margin
      EXPECT_NEAR(mine - r, MujocoDistance(a, b, r, box, false), 1e-6) << k;
      EXPECT_NEAR(PointBoxDistance(a, box) - r, MujocoDistance(a, a, r, box, true), 1e-6) << k;
      ++compared;
    }
  }
  EXPECT_GE(compared, 10);
  EXPECT_EQ(SegmentBoxDistance(Vec3(0.1, -0.05, -1.0), Vec3(0.1, -0.05, 1.0), box), 0.0);   // through it
}

TEST(LegClearance, LegPointsAndRadiiAreTheMjcfs) {
  const RobotModel& model = testing::DefaultRobot();
  sim::SimConfig c;
  c.settle = false;
  sim::MujocoRobot robot(model, c);
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 p_WB(u(rng), u(rng), 0.4 + 0.1 * u(rng));
    const Mat3 R_WB = RotationFromRollPitchYaw(0.2 * u(rng), 0.2 * u(rng), 3.0 * u(rng));
    const Eigen::Quaterniond q_WB(R_WB);
    d->qpos[0] = p_WB.x();
    d->qpos[1] = p_WB.y();
    d->qpos[2] = p_WB.z();
    d->qpos[3] = q_WB.w();
    d->qpos[4] = q_WB.x();
    d->qpos[5] = q_WB.y();
    d->qpos[6] = q_WB.z();
    std::array<Vec3, kNumLimbs> q{};
    const char* joints[3] = {"hip_yaw", "hip_pitch", "knee"};
    for (int i = 0; i < kNumLimbs; ++i) {
      q[i] = Vec3(1.2 * u(rng), 1.2 * u(rng), 1.5 + 1.0 * u(rng));
      for (int j = 0; j < 3; ++j) {
        const std::string name = "limb" + std::to_string(i + 1) + "_" + joints[j];
        const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
        ASSERT_GE(id, 0) << name;
        d->qpos[m->jnt_qposadr[id]] = q[i][j];
      }
    }
    mj_kinematics(m, d);
    for (int i = 0; i < kNumLimbs; ++i) {
      const std::string limb = "limb" + std::to_string(i + 1);
      const LegPoints p = LegPointsInWorld(model, i, q[i], p_WB, R_WB);
      auto body = [&](const std::string& name) {
        const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
        return Vec3(d->xpos[3 * id], d->xpos[3 * id + 1], d->xpos[3 * id + 2]);
      };
      const int foot = mj_name2id(m, mjOBJ_GEOM, (limb + "_foot").c_str());
      EXPECT_LT((p.hip_W_m - body(limb + "_yaw_link")).norm(), 1e-9) << limb;
      EXPECT_LT((p.pitch_W_m - body(limb + "_femur")).norm(), 1e-9) << limb;
      EXPECT_LT((p.knee_W_m - body(limb + "_tibia")).norm(), 1e-9) << limb;
      EXPECT_LT((p.foot_W_m - Vec3(d->geom_xpos[3 * foot], d->geom_xpos[3 * foot + 1], d->geom_xpos[3 * foot + 2])).norm(), 1e-9)
          << limb;
    }
  }
  const LegEnvelope e;
  for (int i = 0; i < kNumLimbs; ++i) {
    const std::string limb = "limb" + std::to_string(i + 1);
    auto radius = [&](const std::string& g) { return m->geom_size[3 * mj_name2id(m, mjOBJ_GEOM, (limb + g).c_str())]; };
    EXPECT_DOUBLE_EQ(radius("_yaw_link"), e.yaw_link_radius_m);
    EXPECT_DOUBLE_EQ(radius("_femur"), e.femur_radius_m);
    EXPECT_DOUBLE_EQ(radius("_tibia"), e.tibia_radius_m);
    EXPECT_DOUBLE_EQ(radius("_foot"), model.foot_radius_m);
  }
}

// Standing in omni's stance at (x, y) with heading yaw, level, four feet down.
struct OmniStand {
  hal::SensorFrame sensors;
  BodyState state;
  ContactReport contacts;
  ControlInput in;
  OmniStand(const RobotModel& model, const Vec3& p_WB, double yaw) {
    const ModePose& omni = model.mode_pose(ModePoseId::kOmni);
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 q;
      EXPECT_EQ(model.kinematics().InverseKinematics(i, omni.foot_pos_B_m[i], &q), IkStatus::kOk);
      sensors.q_rad.segment<3>(3 * i) = q;
      contacts.contact[i] = true;
    }
    state.p_WB_m = p_WB;
    state.q_WB = Eigen::Quaterniond(RotationFromRollPitchYaw(0.0, 0.0, yaw));
    in.sensors = &sensors;
    in.state = &state;
    in.contacts = &contacts;
  }
};

TEST(TripodPlacement, TurnsThePoseClearOfModeToursWallAndOnlyThen) {
  const RobotModel& model = testing::DefaultRobot();
  const ModePose& pose = model.mode_pose(ModePoseId::kTripod);
  FootReposition reposition(model);
  TripodPlacement placement(model);
  const TripodPlacementConfig config;
  // Where mode_tour's trot ended at seed 2 (log.csv, 25 s): the body at (1.00, -0.15), heading -0.144 rad.
  OmniStand stand(model, Vec3(1.00, -0.15, 0.40), -0.144);
  KnownTerrain wall;
  wall.Add(Box(Vec3(1.6, -0.25, 0.3), Vec3(0.1, 0.3, 0.6)));
  ModePose placed = pose;
  ASSERT_GE(wall.count, 1);
  // The model pose's limb 1 leg enters the wall on the entry's way.
  EXPECT_LT(placement.CheckEntry(reposition.Frame(stand.in, pose), reposition, wall).clearance_m, 0.0);
  const TripodPlacementResult r = placement.Place(stand.in, pose, reposition, wall, &placed);
  ASSERT_TRUE(r.ok);
  EXPECT_GT(std::abs(r.turn_rad), 0.0);
  EXPECT_LE(std::abs(r.turn_rad), config.max_turn_rad + 1e-12);
  EXPECT_GE(placement.CheckEntry(reposition.Frame(stand.in, placed), reposition, wall).clearance_m, config.margin_m);
  // The turned pose is the model's turned by psi: every foot at the same radius and height, psi further round.
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3& a = pose.foot_pos_B_m[i];
    const Vec3& b = placed.foot_pos_B_m[i];
    EXPECT_NEAR(a.head<2>().norm(), b.head<2>().norm(), 1e-12);
    EXPECT_EQ(a.z(), b.z());
    EXPECT_NEAR(std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()) - r.turn_rad, 2 * M_PI), 0.0, 1e-12);
  }
  // A smaller turn of the same sign does not clear (the smallest is taken).
  const double smaller = r.turn_rad - std::copysign(config.turn_step_rad, r.turn_rad);
  ModePose s = pose;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3& a = pose.foot_pos_B_m[i];
    s.foot_pos_B_m[i] = Vec3(std::cos(smaller) * a.x() - std::sin(smaller) * a.y(),
                             std::sin(smaller) * a.x() + std::cos(smaller) * a.y(), a.z());
  }
  const TripodPlacement::EntryCheck c = placement.CheckEntry(reposition.Frame(stand.in, s), reposition, wall);
  EXPECT_TRUE(c.clearance_m < config.margin_m || !c.reachable || c.min_hip_radial_m < config.min_hip_radial_m);
  const TripodPlacement::EntryCheck c0 = placement.CheckEntry(reposition.Frame(stand.in, pose), reposition, wall);
  const TripodPlacement::EntryCheck c1 = placement.CheckEntry(reposition.Frame(stand.in, placed), reposition, wall);
  std::printf("model pose: clearance %.3f m, hip radial %.3f m; turned %.1f deg: clearance %.3f m, hip radial %.3f m\n",
              c0.clearance_m, c0.min_hip_radial_m, r.turn_rad * 180.0 / M_PI, c1.clearance_m, c1.min_hip_radial_m);

  // The wall moved 0.5 m aside, a box under the feet (ground), no terrain: the model pose untouched.
  for (const KnownBox& b : {Box(Vec3(1.6, -0.75, 0.3), Vec3(0.1, 0.3, 0.6)), Box(Vec3(1.0, -0.15, -0.05), Vec3(3, 3, 0.1))}) {
    KnownTerrain t;
    t.Add(b);
    const TripodPlacementResult q = placement.Place(stand.in, pose, reposition, t, &placed);
    EXPECT_TRUE(q.ok);
    EXPECT_EQ(q.turn_rad, 0.0);
    for (int i = 0; i < kNumLimbs; ++i) EXPECT_EQ(placed.foot_pos_B_m[i], pose.foot_pos_B_m[i]);
  }
  EXPECT_TRUE(placement.Place(stand.in, pose, reposition, KnownTerrain{}, &placed).ok);
  // Boxed in on every side: no turn clears, the entry is refused.
  KnownTerrain pen;
  pen.Add(Box(Vec3(1.0, -0.15, 0.3), Vec3(1.0, 1.0, 0.02)));   // a plank through the legs at 0.3 m
  EXPECT_FALSE(placement.Place(stand.in, pose, reposition, pen, &placed).ok);
}

}  // namespace
}  // namespace alphred
