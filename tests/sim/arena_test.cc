#include "sim/arena.h"

#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "tolerances.h"

namespace alphred::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kRobot = std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2/alphred2.xml";

class ArenaTest : public alphred::testing::StrictMujocoTest {
 protected:
  void Load(const std::vector<TerrainItem>& terrain, double friction = 0.8) {
    GroundConfig g;
    g.friction = friction;
    m_.reset(LoadArena(kRobot, terrain, g));
    d_.reset(mj_makeData(m_.get()));
    // Lift the robot out of the way of the rays.
    d_->qpos[2] = 5.0;
    mj_forward(m_.get(), d_.get());
  }
  // Terrain height under (x, y) by MuJoCo's own ray cast from above (robot excluded).
  double HeightAt(double x, double y) {
    const mjtNum from[3] = {x, y, 3.0};
    const mjtNum dir[3] = {0, 0, -1};
    int geom = -1;
    const mjtByte groups[mjNGROUP] = {1, 1, 1, 1, 1, 1};
    const int robot_body = mj_name2id(m_.get(), mjOBJ_BODY, "body");
    // bodyexclude only excludes one body; the robot is 5 m up, above nothing at x, y < 3.
    const double dist = mj_ray(m_.get(), d_.get(), from, dir, groups, 1, robot_body, &geom);
    return 3.0 - dist;
  }
  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;
};

TEST_F(ArenaTest, BoxTopIsAtItsGivenHeight) {
  TerrainItem box;
  box.type = TerrainType::kBox;
  box.pos_W_m = {1.5, 0.0, 0.02};
  box.size_m = {0.4, 1.0, 0.04};
  Load({box});
  EXPECT_NEAR(HeightAt(1.5, 0.3), 0.04, tol::kExact);
  EXPECT_NEAR(HeightAt(1.71, 0.0), 0.0, tol::kExact);   // just past its edge: the plane
}

TEST_F(ArenaTest, StepIsAPlateauFromX) {
  TerrainItem step;
  step.type = TerrainType::kStep;
  step.x_m = 2.0;
  step.height_m = 0.14;
  Load({step});
  EXPECT_NEAR(HeightAt(1.99, 0.0), 0.0, tol::kExact);
  EXPECT_NEAR(HeightAt(2.01, 0.5), 0.14, tol::kExact);
  EXPECT_NEAR(HeightAt(9.0, -2.0), 0.14, tol::kExact);
}

TEST_F(ArenaTest, SlopeRisesAtItsAngleThenLevelsOff) {
  TerrainItem slope;
  slope.type = TerrainType::kSlope;
  slope.x_m = 1.0;
  slope.angle_deg = 15.0;
  slope.length_m = 2.0;
  Load({slope});
  const double a = 15.0 * kPi / 180.0;
  EXPECT_NEAR(HeightAt(0.99, 0.0), 0.0, tol::kExact);
  EXPECT_NEAR(HeightAt(1.5, 0.0), 0.5 * std::tan(a), 1e-9);
  EXPECT_NEAR(HeightAt(2.0, 1.0), 1.0 * std::tan(a), 1e-9);
  EXPECT_NEAR(HeightAt(3.5, 0.0), 2.0 * std::sin(a), 1e-9);   // plateau after the slope
}

TEST_F(ArenaTest, SlopeWithATopComesDownAgain) {
  TerrainItem slope;
  slope.type = TerrainType::kSlope;
  slope.x_m = 1.0;
  slope.angle_deg = 15.0;
  slope.length_m = 1.0;
  slope.top_m = 0.5;
  Load({slope});
  const double a = 15.0 * kPi / 180.0;
  const double x_top = 1.0 + std::cos(a), rise = std::sin(a), x_down = x_top + 0.5;
  EXPECT_NEAR(HeightAt(1.5, 0.0), 0.5 * std::tan(a), 1e-9);
  EXPECT_NEAR(HeightAt(x_top + 0.25, 0.3), rise, 1e-9);                       // the top
  EXPECT_NEAR(HeightAt(x_down + 0.4, 0.0), rise - 0.4 * std::tan(a), 1e-9);   // down again
  EXPECT_NEAR(HeightAt(x_down + std::cos(a) + 0.05, 0.0), 0.0, tol::kExact);  // back on the plane
}

TEST_F(ArenaTest, RandomBlocksHaveHeightsInRangeAndAreReproducible) {
  TerrainItem blocks;
  blocks.type = TerrainType::kRandomBlocks;
  blocks.min_xy_m = {0.5, -1.0};
  blocks.max_xy_m = {4.5, 1.0};
  blocks.size_m = {0.2, 0.2, 0.04};
  blocks.height_range_m = {0.02, 0.04};
  blocks.seed = 3;
  const std::vector<TerrainBox> a = ExpandTerrain({blocks});
  const std::vector<TerrainBox> b = ExpandTerrain({blocks});
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].half_size_m[2], b[i].half_size_m[2]);
    EXPECT_GE(2 * a[i].half_size_m[2], 0.02);
    EXPECT_LE(2 * a[i].half_size_m[2], 0.04);
  }
  Load({blocks});
  // Each block's top, seen by a ray, is exactly its drawn height.
  for (std::size_t i = 0; i < a.size(); i += 7)
    EXPECT_NEAR(HeightAt(a[i].pos_W_m[0], a[i].pos_W_m[1]), 2 * a[i].half_size_m[2], tol::kExact);
  // The blocks cover [0.5, 4.5] in x.
  double x_min = 1e9, x_max = -1e9;
  for (const auto& box : a) {
    x_min = std::min(x_min, box.pos_W_m[0] - box.half_size_m[0]);
    x_max = std::max(x_max, box.pos_W_m[0] + box.half_size_m[0]);
  }
  EXPECT_NEAR(x_min, 0.5, 1e-9);
  EXPECT_GE(x_max, 4.1);
}

// The ground's priority is above the feet's, so its friction (the scenario's) is the feet's.
// The caster balls share the ground's priority: MuJoCo then takes each friction component's
// maximum and the larger condim, so a ball grips with the floor's sliding friction and rolls
// against its own rolling friction c_rr r (robots/generate.py), in all six dimensions.
TEST_F(ArenaTest, TerrainFrictionWinsAndCastersRollAgainstTheirRollingFriction) {
  Load({}, 0.3);
  const int ground = mj_name2id(m_.get(), mjOBJ_GEOM, "ground");
  const int foot = mj_name2id(m_.get(), mjOBJ_GEOM, "limb1_foot");
  const int caster = mj_name2id(m_.get(), mjOBJ_GEOM, "caster1");
  EXPECT_DOUBLE_EQ(m_->geom_friction[3 * ground], 0.3);
  EXPECT_GT(m_->geom_priority[ground], m_->geom_priority[foot]);
  EXPECT_EQ(m_->geom_priority[caster], m_->geom_priority[ground]);
  EXPECT_EQ(m_->geom_condim[caster], 6);
  const RobotModel& robot = alphred::testing::DefaultRobot();
  ASSERT_NE(robot.casters(), nullptr);
  EXPECT_NEAR(m_->geom_friction[3 * caster + 2], robot.casters()->rolling_resistance * robot.casters()->radius_m, 1e-12);
  EXPECT_GT(m_->geom_friction[3 * caster + 2], m_->geom_friction[3 * ground + 2]);   // the ball's, not the floor's
}

// The plane and the terrain carry the scenario's soft-contact parameters; with priority 1
// above the feet, MuJoCo uses theirs for every foot contact.
TEST_F(ArenaTest, TerrainCarriesTheContactTimeConstant) {
  GroundConfig g;
  g.contact_time_constant_s = 0.007;
  g.contact_damping_ratio = 0.8;
  TerrainItem box;
  box.type = TerrainType::kBox;
  box.pos_W_m = {1.0, 0.0, 0.05};
  box.size_m = {0.4, 0.4, 0.1};
  m_.reset(LoadArena(kRobot, {box}, g));
  for (const char* name : {"ground", "terrain0"}) {
    const int id = mj_name2id(m_.get(), mjOBJ_GEOM, name);
    ASSERT_GE(id, 0) << name;
    EXPECT_DOUBLE_EQ(m_->geom_solref[mjNREF * id], 0.007) << name;
    EXPECT_DOUBLE_EQ(m_->geom_solref[mjNREF * id + 1], 0.8) << name;
  }
}

}  // namespace
}  // namespace alphred::sim
