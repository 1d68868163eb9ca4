// Vision footstep adjuster on maps of exactly known terrain. References are closed forms of
// the safety rules of foothold_adjuster.h on that terrain (which cells an edge rules out, the
// plane-fit slope of an incline, the reach sphere), not the adjuster's own code.
#include "perception/foothold_adjuster.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "map_test_util.h"

namespace alphred::perception {
namespace {

using testing::FillMap;

constexpr double kFloatM = 1e-5;
constexpr double kFootR = 0.02;
constexpr double kNoStepLimit = std::numeric_limits<double>::quiet_NaN();

ElevationMapConfig NoiseFree() {
  ElevationMapConfig c;
  c.noise_frac_at_2m = 0.0;
  return c;
}

FootholdAdjusterConfig Config() {
  FootholdAdjusterConfig c;
  c.foot_radius_m = kFootR;
  return c;
}

FootholdRequest Request(double x, double y, double z_liftoff = kNoStepLimit) {
  FootholdRequest q;
  q.p_nominal_W_m = Vec3(x, y, 0.0);
  q.p_hip_W_m = Vec3(x, y, 0.4);   // straight above: reach is not what these tests are about
  q.reach_m = 1.0;
  q.z_liftoff_W_m = z_liftoff;
  return q;
}

// A block of height `top` for x >= 1.0 (|y| <= 0.6), floor elsewhere, mapped on [0, 2] x [-1, 1].
ElevationMap BlockMap(double top) {
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2(1.0, 0.0), -0.49, 2.49, -1.0, 1.0,
          [top](double x, double y) { return (x >= 1.0 && std::abs(y) <= 0.6) ? top : 0.0; });
  return map;
}

TEST(FootholdAdjuster, FlatGroundKeepsTheFootholdWithAlphaZero) {
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2::Zero(), -1.0, 1.0, -1.0, 1.0, [](double, double) { return 0.03; });
  FootholdAdjuster adjuster(Config(), map.resolution_m());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int k = 0; k < 50; ++k) {
    const double x = u(rng), y = u(rng);
    const FootholdResult r = adjuster.Adjust(map, Request(x, y));
    ASSERT_EQ(r.status, FootholdStatus::kKept);
    EXPECT_DOUBLE_EQ(r.p_W_m.x(), x);
    EXPECT_DOUBLE_EQ(r.p_W_m.y(), y);
    EXPECT_NEAR(r.p_W_m.z(), 0.03 + kFootR, kFloatM);
    EXPECT_EQ(r.alpha, 0.0);
    EXPECT_NEAR(r.slope_rad, 0.0, 1e-4);
    EXPECT_NEAR(r.roughness_m, 0.0, 1e-5);
  }
}

// Edge cells: centres 0.99 (floor) and 1.01 (top). With min_edge_distance 0.05 the cells
// centred at 0.95, 0.97, 1.03, 1.05 are ruled out (distance 0.04 or 0.02 < 0.05), so the
// safe cells nearest the edge are centred at 0.93 (floor) and 1.07 (top).
TEST(FootholdAdjuster, FootholdOnABlockEdgeMovesToTheCloserSafeSide) {
  for (double top : {0.04, 0.14}) {
    const ElevationMap map = BlockMap(top);
    FootholdAdjuster adjuster(Config(), map.resolution_m());
    // Just on the top: the top's first safe cell (6.5 cm) is closer than the floor's (7.5 cm).
    FootholdResult r = adjuster.Adjust(map, Request(1.005, 0.003));
    ASSERT_EQ(r.status, FootholdStatus::kMoved) << top;
    EXPECT_NEAR(r.p_W_m.x(), 1.07, 1e-9);
    EXPECT_NEAR(r.p_W_m.y(), 0.01, 1e-9);
    EXPECT_NEAR(r.p_W_m.z(), top + kFootR, kFloatM);
    EXPECT_NEAR(r.moved_m, std::hypot(0.065, 0.007), 1e-9);
    EXPECT_GE(r.alpha, 0.8);
    // Just on the floor: mirror image.
    r = adjuster.Adjust(map, Request(0.992, -0.004));
    ASSERT_EQ(r.status, FootholdStatus::kMoved) << top;
    EXPECT_NEAR(r.p_W_m.x(), 0.93, 1e-9);
    EXPECT_NEAR(r.p_W_m.y(), -0.01, 1e-9);
    EXPECT_NEAR(r.p_W_m.z(), kFootR, kFloatM);
    EXPECT_GE(r.alpha, 0.8);
    // Far from the edge on the top: kept, alpha 0.
    r = adjuster.Adjust(map, Request(1.4, 0.0));
    EXPECT_EQ(r.status, FootholdStatus::kKept);
    EXPECT_EQ(r.alpha, 0.0);
  }
}

TEST(FootholdAdjuster, AlphaGrowsAsUnsafeGroundComesCloser) {
  // alpha = clamp(1 - (C - res) / (alpha_radius - res)), C the distance to the nearest unsafe
  // cell centre; unsafe cells on the top side end at 1.05, so a kept foothold in the cell
  // centred at 1.05 + C has exactly clearance C along x.
  const ElevationMap map = BlockMap(0.04);
  FootholdAdjuster adjuster(Config(), map.resolution_m());
  for (double c : {0.02, 0.04, 0.06, 0.08, 0.10, 0.12}) {
    const FootholdResult r = adjuster.Adjust(map, Request(1.05 + c, 0.0));
    ASSERT_EQ(r.status, FootholdStatus::kKept) << c;
    const double expected = std::clamp(1.0 - (std::min(c, 0.10) - 0.02) / 0.08, 0.0, 1.0);
    EXPECT_NEAR(r.alpha, expected, 1e-9) << c;
  }
}

TEST(FootholdAdjuster, UnknownCellsAreUnsafe) {
  // Known only for x < 1.0: unknown cells count as edges, and so does the known cell that
  // borders them (the rim, centred at 0.99), so the last safe cell is the first at least
  // min_edge_distance = 0.05 from the rim: 0.93 (0.95 is 0.04 from it).
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2(1.0, 0.0), 0.0, 0.999, -1.0, 1.0, [](double, double) { return 0.0; });
  FootholdAdjuster adjuster(Config(), map.resolution_m());
  FootholdResult r = adjuster.Adjust(map, Request(1.052, 0.0));
  ASSERT_EQ(r.status, FootholdStatus::kMoved);
  EXPECT_NEAR(r.p_W_m.x(), 0.93, 1e-9);
  EXPECT_GE(r.alpha, 0.8);
  // Deep in the unknown (more than the 0.15 m search radius from known ground): nothing safe,
  // and no step seen near: not seen yet.
  r = adjuster.Adjust(map, Request(1.2, 0.0));
  EXPECT_EQ(r.status, FootholdStatus::kUnseen);
  EXPECT_EQ(r.alpha, 1.0);
  // An empty map has no safe cell anywhere.
  ElevationMap empty(NoiseFree());
  EXPECT_EQ(adjuster.Adjust(empty, Request(0.1, 0.1)).status, FootholdStatus::kUnseen);
}

TEST(FootholdAdjuster, UnseenGroundBehindAnEdgeIsNoSafeCell) {
  // A 0.14 m top known for x < 1.0 with its far side unseen (the camera's shadow), the floor
  // known again from 1.26 on. At 1.12 the last safe top cell (0.93, min_edge_distance from
  // the rim) is 0.19 m away and the floor's first (1.33) 0.21 m, beyond the 0.15 m search
  // radius: nothing safe. Top and floor cells both lie within the radius: a drop, not level
  // ground not seen yet.
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2(1.0, 0.0), 0.0, 0.999, -1.0, 1.0, [](double, double) { return 0.14; });
  FillMap(&map, Vec2(1.0, 0.0), 1.26, 2.0, -1.0, 1.0, [](double, double) { return 0.0; });
  FootholdAdjuster adjuster(Config(), map.resolution_m());
  FootholdResult r = adjuster.Adjust(map, Request(1.12, 0.0));
  EXPECT_EQ(r.status, FootholdStatus::kNoSafeCell);
  EXPECT_EQ(r.alpha, 1.0);
  // Without the floor seen, only the top is known near: level ground not seen yet.
  ElevationMap top_only(NoiseFree());
  FillMap(&top_only, Vec2(1.0, 0.0), 0.0, 0.999, -1.0, 1.0, [](double, double) { return 0.14; });
  r = adjuster.Adjust(top_only, Request(1.12, 0.0));
  EXPECT_EQ(r.status, FootholdStatus::kUnseen);
}

TEST(FootholdAdjuster, ReachIsRespected) {
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2::Zero(), -1.0, 1.0, -1.0, 1.0, [](double, double) { return 0.0; });
  FootholdAdjuster adjuster(Config(), map.resolution_m());
  // Hip 0.4 m above the origin, reach 0.45 m: foot centres at z = 0.02 reach
  // x <= sqrt(0.45^2 - 0.38^2) = 0.241, so from a nominal at (0.3, 0.005) the closest cell in
  // reach is the one centred at (0.23, 0.01).
  FootholdRequest q = Request(0.3, 0.005);
  q.p_hip_W_m = Vec3(0.0, 0.0, 0.4);
  q.reach_m = 0.45;
  FootholdResult r = adjuster.Adjust(map, q);
  ASSERT_EQ(r.status, FootholdStatus::kMoved);
  EXPECT_NEAR(r.p_W_m.x(), 0.23, 1e-9);
  EXPECT_NEAR(r.p_W_m.y(), 0.01, 1e-9);
  // Random nominals and reaches: every result is within reach.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.4, 0.4), reach(0.38, 0.6);
  int moved = 0;
  for (int k = 0; k < 200; ++k) {
    q = Request(u(rng), u(rng));
    q.p_hip_W_m = Vec3(0.0, 0.0, 0.4);
    q.reach_m = reach(rng);
    r = adjuster.Adjust(map, q);
    if (r.status == FootholdStatus::kNoSafeCell) continue;
    EXPECT_LE((r.p_W_m - q.p_hip_W_m).norm(), q.reach_m + 1e-12);
    moved += r.status == FootholdStatus::kMoved;
  }
  EXPECT_GT(moved, 20);   // the limit was active
  // Out of reach altogether.
  q = Request(0.0, 0.0);
  q.p_hip_W_m = Vec3(0.0, 0.0, 0.4);
  q.reach_m = 0.3;
  EXPECT_EQ(adjuster.Adjust(map, q).status, FootholdStatus::kNoSafeCell);
}

TEST(FootholdAdjuster, BadInputIsReportedNotThrown) {
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2::Zero(), -0.5, 0.5, -0.5, 0.5, [](double, double) { return 0.0; });
  FootholdAdjuster adjuster(Config(), map.resolution_m());
  FootholdRequest q = Request(std::nan(""), 0.0);
  EXPECT_EQ(adjuster.Adjust(map, q).status, FootholdStatus::kBadInput);
  q = Request(0.0, 0.0);
  q.reach_m = 0.0;
  EXPECT_EQ(adjuster.Adjust(map, q).status, FootholdStatus::kBadInput);
  ElevationMapConfig coarse = NoiseFree();
  coarse.resolution_m = 0.04;
  EXPECT_EQ(adjuster.Adjust(ElevationMap(coarse), Request(0.0, 0.0)).status, FootholdStatus::kBadInput);
}

TEST(FootholdAdjuster, LegLengthIsTheSumOfTheLinks) {
  RobotModel robot;
  robot.link_lengths = {0.065, 0.3, 0.3};
  EXPECT_DOUBLE_EQ(LegLengthM(robot), 0.665);
}

TEST(FootholdAdjuster, StepHeightLimitsWhereAFootMayGo) {
  // A 0.3 m wall top is out of step range from the floor (limit 0.16 m).
  const ElevationMap map = BlockMap(0.3);
  FootholdAdjuster adjuster(Config(), map.resolution_m());
  FootholdResult r = adjuster.Adjust(map, Request(1.06, 0.0, /*z_liftoff=*/kFootR));
  ASSERT_EQ(r.status, FootholdStatus::kMoved);
  EXPECT_NEAR(r.p_W_m.x(), 0.93, 1e-9);
  EXPECT_NEAR(r.p_W_m.z(), kFootR, kFloatM);
  // From the top itself the top is fine.
  r = adjuster.Adjust(map, Request(1.3, 0.0, /*z_liftoff=*/0.3 + kFootR));
  EXPECT_EQ(r.status, FootholdStatus::kKept);
}

TEST(FootholdAdjuster, SlopeIsThePlaneFitAngle) {
  for (double deg : {10.0, 20.0, 30.0}) {
    const double t = std::tan(deg * M_PI / 180.0);
    ElevationMap map(NoiseFree());
    FillMap(&map, Vec2::Zero(), -0.5, 0.5, -0.5, 0.5, [t](double x, double) { return t * (x + 0.5); });
    FootholdAdjuster adjuster(Config(), map.resolution_m());
    const FootholdResult r = adjuster.Adjust(map, Request(0.0, 0.0));
    if (deg <= 25.0) {   // max_slope_deg
      ASSERT_EQ(r.status, FootholdStatus::kKept) << deg;
      EXPECT_NEAR(r.slope_rad, deg * M_PI / 180.0, 1e-4) << deg;
      EXPECT_NEAR(r.p_W_m.z(), t * (0.01 + 0.5) + kFootR, 1e-5);   // the cell centre's height
    } else {
      EXPECT_EQ(r.status, FootholdStatus::kNoSafeCell) << deg;
    }
  }
}

TEST(FootholdAdjuster, RoughGroundIsUnsafe) {
  // A checkerboard of +-1 cm: rms residual 1 cm > 8 mm everywhere.
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2::Zero(), -0.5, 0.5, -0.5, 0.5, [&map](double x, double y) {
    return ((map.CellX(x) + map.CellY(y)) % 2 == 0) ? 0.01 : -0.01;
  });
  FootholdAdjusterConfig c = Config();
  c.edge_height_m = 0.05;   // so that only roughness rules the cells out
  FootholdAdjuster adjuster(c, map.resolution_m());
  EXPECT_EQ(adjuster.Adjust(map, Request(0.0, 0.0)).status, FootholdStatus::kNoSafeCell);
}

}  // namespace
}  // namespace alphred::perception
