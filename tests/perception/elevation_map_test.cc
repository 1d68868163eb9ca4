// Elevation map: the Kalman fusion against its closed form (N equal-variance measurements
// give their mean and variance / N), the gate rules, the sensor model's variance, and
// recentring that keeps world-fixed cells.
#include "perception/elevation_map.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <map>
#include <memory>
#include <utility>

#include <gtest/gtest.h>

#include "map_test_util.h"
#include "../testing/elevation_map_csv.h"

namespace alphred::perception {
namespace {

using testing::FillMap;
using testing::StraightDown;

constexpr double kFloatM = 1e-6;   // heights are stored as float

ElevationMapConfig NoiseFree() {
  ElevationMapConfig c;
  c.noise_frac_at_2m = 0.0;
  return c;
}

// A one-pixel frame looking straight down from (x, y, 2) seeing height z.
struct Probe {
  std::unique_ptr<hal::DepthImage> img = std::make_unique<hal::DepthImage>();
  BodyState body;
  Probe() {
    img->intrinsics = {1, 1, 1.0, 1.0, 0.5, 0.5, 0.0, 100.0};
    img->q_BC = StraightDown();
    img->t_s = 0.0;
    body.valid = true;
  }
  MapUpdateResult See(ElevationMap* map, double x, double y, double z, bool new_frame = true) {
    img->p_BC_m = Vec3(x, y, 2.0);
    img->depth_m[0] = static_cast<float>(2.0 - z);
    if (new_frame) ++img->sequence;
    return map->Update(*img, body);
  }
};

TEST(ElevationMap, UnknownUntilSeen) {
  ElevationMap map(NoiseFree());
  EXPECT_FALSE(map.Known(0, 0));
  EXPECT_TRUE(std::isnan(map.HeightAt(0.01, 0.01)));
  Probe p;
  p.See(&map, 0.011, 0.013, 0.05);
  EXPECT_TRUE(map.Known(0, 0));
  EXPECT_NEAR(map.HeightAt(0.019, 0.001), 0.05, kFloatM);
  EXPECT_FALSE(map.Known(1, 0));
  EXPECT_FALSE(map.Known(-1, 0));
}

TEST(ElevationMap, KalmanFusionIsTheMeanWithVarianceOverN) {
  ElevationMapConfig c = NoiseFree();
  c.min_sigma_m = 0.01;   // every measurement has variance 1e-4
  ElevationMap map(c);
  Probe p;
  const double z[] = {0.100, 0.112, 0.095, 0.104, 0.089, 0.108};
  double sum = 0;
  for (double zi : z) {
    p.See(&map, 0.5, 0.5, zi);
    sum += zi;
  }
  const MapCell& cell = map.Cell(map.CellX(0.5), map.CellY(0.5));
  EXPECT_NEAR(cell.height_m, sum / 6, kFloatM);
  EXPECT_NEAR(cell.variance_m2, 1e-4 / 6, 1e-10);
}

TEST(ElevationMap, VarianceFollowsTheSensorModel) {
  // sigma_z = k d^2 |ray_z| with k = 0.02 / 2 m; straight down, |ray_z| = 1 per unit depth.
  ElevationMapConfig c;
  c.min_sigma_m = 0.002;
  ElevationMap map(c);
  Probe p;
  p.See(&map, 0.3, 0.2, 0.0);   // depth 2 m: sigma 4 cm
  const MapCell& cell = map.Cell(map.CellX(0.3), map.CellY(0.2));
  EXPECT_NEAR(cell.variance_m2, 0.04 * 0.04 + 0.002 * 0.002, 1e-9);
}

TEST(ElevationMap, GateKeepsTheTopOfACell) {
  ElevationMapConfig c = NoiseFree();
  c.min_sigma_m = 0.002;
  ElevationMap map(c);
  Probe p;
  p.See(&map, 0.5, 0.5, 0.0);
  // 5 cm above at sigma 2.8 mm combined: outside the gate, the higher point takes the cell.
  MapUpdateResult r = p.See(&map, 0.5, 0.5, 0.05);
  EXPECT_EQ(r.points_replaced, 1);
  EXPECT_NEAR(map.HeightAt(0.5, 0.5), 0.05, kFloatM);
  // A lower point of the same frame (a box's side face below its top edge) is ignored.
  r = p.See(&map, 0.5, 0.5, 0.0, /*new_frame=*/false);
  EXPECT_EQ(r.points_rejected, 1);
  const MapCell& cell = map.Cell(map.CellX(0.5), map.CellY(0.5));
  EXPECT_NEAR(cell.height_m, 0.05, kFloatM);
  EXPECT_NEAR(cell.variance_m2, 4e-6, 1e-12);
  // From a later frame it inflates the variance by multi_height_noise instead.
  p.See(&map, 0.5, 0.5, 0.0);
  EXPECT_NEAR(map.Cell(map.CellX(0.5), map.CellY(0.5)).variance_m2, 4e-6 + c.multi_height_noise_m2, 1e-10);
  EXPECT_NEAR(map.HeightAt(0.5, 0.5), 0.05, kFloatM);
}

TEST(ElevationMap, RejectsFramesAndPosesItCannotUse) {
  ElevationMap map;
  auto img = std::make_unique<hal::DepthImage>();
  BodyState body;
  EXPECT_EQ(map.Update(*img, body).status, MapUpdateStatus::kNoFrame);
  img->t_s = 0.0;
  img->intrinsics = {hal::kMaxDepthWidthPx + 1, hal::kMaxDepthHeightPx, 100.0, 100.0, 0.0, 0.0, 0.0, 4.0};
  EXPECT_EQ(map.Update(*img, body).status, MapUpdateStatus::kInvalidFrame);   // would read past the pixels
  img->intrinsics = {16, 9, 8.0, 8.0, 8.0, 4.5, 0.0, 4.0};
  body.p_WB_m.x() = std::nan("");
  EXPECT_EQ(map.Update(*img, body).status, MapUpdateStatus::kInvalidPose);
}

// Every known cell as world index -> (height, variance).
std::map<std::pair<int, int>, std::pair<float, float>> Snapshot(const ElevationMap& m) {
  std::map<std::pair<int, int>, std::pair<float, float>> out;
  for (int iy = m.origin_y(); iy < m.origin_y() + m.size_cells(); ++iy)
    for (int ix = m.origin_x(); ix < m.origin_x() + m.size_cells(); ++ix)
      if (m.Known(ix, iy)) out[{ix, iy}] = {m.Cell(ix, iy).height_m, m.Cell(ix, iy).variance_m2};
  return out;
}

TEST(ElevationMap, RecentringKeepsWorldFixedHeights) {
  ElevationMap map(NoiseFree());
  // Heights that identify their cell: h = 0.01 ix + 0.001 iy (no two cells alike nearby).
  auto h = [&](double x, double y) { return 0.01 * map.CellX(x) + 0.001 * map.CellY(y); };
  FillMap(&map, Vec2::Zero(), -1.49, 1.49, -1.49, 1.49, h);
  const auto before = Snapshot(map);
  ASSERT_EQ(before.size(), 150u * 150u);
  for (const Vec2& shift : {Vec2(0.37, -0.21), Vec2(-0.9, 0.05), Vec2(0.02, 1.3), Vec2(-1.1, -1.1)}) {
    map.Recentre(shift);
    const auto after = Snapshot(map);
    int kept = 0;
    for (int iy = map.origin_y(); iy < map.origin_y() + map.size_cells(); ++iy)
      for (int ix = map.origin_x(); ix < map.origin_x() + map.size_cells(); ++ix) {
        const auto it = before.find({ix, iy});
        if (it == before.end()) {
          EXPECT_FALSE(map.Known(ix, iy)) << "entering cell " << ix << ", " << iy << " not cleared";
        } else {
          ASSERT_TRUE(map.Known(ix, iy)) << ix << ", " << iy;
          EXPECT_EQ(map.Cell(ix, iy).height_m, it->second.first);
          EXPECT_EQ(map.Cell(ix, iy).variance_m2, it->second.second);
          ++kept;
        }
      }
    EXPECT_EQ(static_cast<std::size_t>(kept), after.size());
    map.Recentre(Vec2::Zero());   // back: what left is forgotten, what stayed is unchanged
    for (const auto& [cell, value] : Snapshot(map)) EXPECT_EQ(before.at(cell), value);
    map.Clear();
    FillMap(&map, Vec2::Zero(), -1.49, 1.49, -1.49, 1.49, h);
  }
  // A jump farther than the map forgets everything.
  map.Recentre(Vec2(10.0, 0.0));
  EXPECT_TRUE(Snapshot(map).empty());
}

TEST(ElevationMap, CsvHasOneRowPerKnownCell) {
  ElevationMap map(NoiseFree());
  FillMap(&map, Vec2::Zero(), 0.0, 0.1, 0.0, 0.05, [](double x, double y) { return x + 2 * y; });
  const std::string csv = ElevationMapCsv(map);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x_m,y_m,height_m,sigma_m");
  int rows = 0;
  while (std::getline(in, line)) {
    double x, y, h, sigma;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &x, &y, &h, &sigma), 4) << line;
    EXPECT_NEAR(h, x + 2 * y, 1e-5) << line;
    EXPECT_NEAR(sigma, map.config().min_sigma_m, 1e-5) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 5 * 3);   // centres x 0.01..0.09, y 0.01..0.05
}

}  // namespace
}  // namespace alphred::perception
