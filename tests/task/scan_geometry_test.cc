// The scan geometry on synthetic series built in closed form: a box of known size and place in
// the package frame, the two side sensors' beams intersected with its faces (a ray, or a spot
// of known half-width), range noise, dropouts, and far readings of the other limb once a beam
// clears the box. Dimensions within 1 cm (the brief's bound; in practice ~1 mm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "task/scan_geometry.h"
#include "tolerances.h"

namespace alphred::task {
namespace {

using test::kScanTolM;

// GP2Y0A21YK-like noise: 3 mm at 10-20 cm (its output is ~1/distance; a few mm there), and one
// reading in 20 lost (valid = false).
constexpr double kRangeNoiseM = 0.003;
constexpr double kDropout = 0.05;

struct Box {
  Vec3 size;     // length x, width y, height z
  Vec2 centre;   // x, y; the bottom at z = 0
};

struct SensorModel {
  double spot_half_width_m = 0.0;   // the face is seen while the beam axis is this close to it
  double far_m = 0.45;              // what a beam past the box sees (the other limb)
};

// One reading of a sensor at p looking along d at the face on its side (left: +Y face).
RangeSample Read(const Box& box, bool left, const Vec3& p, const Vec3& d, const SensorModel& model, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, kRangeNoiseM);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RangeSample s;
  s.p_KS_m = p;
  s.d_K = d;
  const double face_y = box.centre.y() + (left ? 0.5 : -0.5) * box.size.y();
  const double lambda = (face_y - p.y()) / d.y();
  const Vec3 h = p + lambda * d;
  const double b = model.spot_half_width_m;
  const bool on = lambda > 0 && h.z() >= -b && h.z() <= box.size.z() + b && std::abs(h.x() - box.centre.x()) <= 0.5 * box.size.x() + b;
  s.range_m = (on ? lambda : model.far_m) + noise(rng);
  s.valid = u(rng) > kDropout;
  return s;
}

struct Scan {
  std::vector<RangeSample> width_left, width_right, up_left, along_left;
};

// D 5.2.3's three phases, sensors `standoff_range_m` from their faces along Y, beams tilted
// down by `tilt_rad`: hold at mid height; rise 1 mm per reading; traverse 1 mm per reading.
Scan Record(const Box& box, double standoff_range_m, double tilt_rad, const SensorModel& model, std::mt19937& rng) {
  Scan s;
  const double yl = box.centre.y() + 0.5 * box.size.y() + standoff_range_m * std::cos(tilt_rad);
  const double yr = box.centre.y() - 0.5 * box.size.y() - standoff_range_m * std::cos(tilt_rad);
  const Vec3 dl(0, -std::cos(tilt_rad), -std::sin(tilt_rad)), dr(0, std::cos(tilt_rad), -std::sin(tilt_rad));
  const double z_mid = 0.5 * box.size.z() + standoff_range_m * std::sin(tilt_rad);
  for (int k = 0; k < 100; ++k) {
    s.width_left.push_back(Read(box, true, Vec3(box.centre.x(), yl, z_mid), dl, model, rng));
    s.width_right.push_back(Read(box, false, Vec3(box.centre.x(), yr, z_mid), dr, model, rng));
  }
  for (double z = z_mid; z < box.size.z() + 0.15; z += 0.001)
    s.up_left.push_back(Read(box, true, Vec3(box.centre.x(), yl, z), dl, model, rng));
  for (double x = box.centre.x() - 0.5 * box.size.x() - 0.06; x < box.centre.x() + 0.5 * box.size.x() + 0.06; x += 0.001)
    s.along_left.push_back(Read(box, true, Vec3(x, yl, z_mid), dl, model, rng));
  return s;
}

BoxScan Estimate(const Scan& s, const ScanParams& params, WidthScan* width_out = nullptr) {
  const WidthScan w = EstimateWidth(s.width_left, s.width_right, params);
  if (width_out) *width_out = w;
  const EdgeScan top = FindFaceEdge(s.up_left, w.left_face_y_m, 2, true, params);
  const EdgeScan front = FindFaceEdge(s.along_left, w.left_face_y_m, 0, false, params);
  const EdgeScan back = FindFaceEdge(s.along_left, w.left_face_y_m, 0, true, params);
  return CombineScan(w, top, front, back);
}

// D Table 5.1 (cm, read as edge lengths), in m.
const std::vector<Vec3> kTable51 = {{0.48, 0.345, 0.175}, {0.415, 0.33, 0.14}, {0.39, 0.32, 0.27},
                                    {0.31, 0.215, 0.14},  {0.26, 0.195, 0.14}, {0.254, 0.178, 0.133},
                                    {0.23, 0.23, 0.10},   {0.22, 0.21, 0.135}, {0.16, 0.132, 0.11}};

TEST(ScanGeometry, EveryBoxOfTable51WithinOneCentimetre) {
  std::mt19937 rng(3);
  ScanParams params;
  const double range = EndEffectorStandoff(params, 0.05, 0.03) + 0.05;   // 13 cm along the beam
  Vec3 worst = Vec3::Zero();
  for (const Vec3& size : kTable51) {
    for (double tilt : {0.0, 0.1}) {
      const Box box{size, Vec2(0.55, 0.01)};
      const BoxScan b = Estimate(Record(box, range, tilt, SensorModel{}, rng), params);
      for (int a = 0; a < 3; ++a) {
        ASSERT_TRUE(b.measured[a]) << "axis " << a << " of " << size.transpose();
        EXPECT_NEAR(b.size_m[a], size[a], kScanTolM) << "axis " << a << " of " << size.transpose() << " tilt " << tilt;
        worst[a] = std::max(worst[a], std::abs(b.size_m[a] - size[a]));
      }
      EXPECT_NEAR(b.centre_K_m.x(), box.centre.x(), kScanTolM);
      EXPECT_NEAR(b.centre_K_m.y(), box.centre.y(), kScanTolM);
      EXPECT_NEAR(b.centre_K_m.z(), 0.5 * size.z(), kScanTolM);
    }
  }
  std::printf("[figure] scan of Table 5.1's nine boxes, 3 mm range noise, 5 %% dropouts: max error length %.1f mm,"
              " width %.1f mm, height %.1f mm\n", 1e3 * worst.x(), 1e3 * worst.y(), 1e3 * worst.z());
}

TEST(ScanGeometry, BeamHalfWidthIsTakenOffTheEdges) {
  // A spot of 1.5 cm half-width sees the face 1.5 cm past each edge: uncorrected the length
  // reads 3 cm long and the height 1.5 cm high; with the half-width given, within 1 cm.
  std::mt19937 rng(4);
  const Box box{Vec3(0.31, 0.215, 0.14), Vec2(0.5, 0.0)};
  const Scan s = Record(box, 0.13, 0.0, SensorModel{0.015}, rng);
  ScanParams ray;
  const BoxScan raw = Estimate(s, ray);
  EXPECT_GT(raw.size_m.x() - box.size.x(), 0.02);
  EXPECT_GT(raw.size_m.z() - box.size.z(), 0.01);
  ScanParams spot;
  spot.beam_half_width_m = 0.015;
  const BoxScan b = Estimate(s, spot);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(b.size_m[a], box.size[a], kScanTolM) << "axis " << a;
}

TEST(ScanGeometry, ReadingsInsideTheFoldBackAreRejected) {
  // End-effectors 5 cm from the face with the sensor 5 cm behind: 10 cm and less with the
  // noise, under the window's 10 cm about half the time; at 3 cm from the face (8 cm range)
  // every reading is in the fold-back and the width is not measured.
  std::mt19937 rng(8);
  const Box box{Vec3(0.31, 0.215, 0.14), Vec2(0.5, 0.0)};
  ScanParams params;
  WidthScan w;
  Estimate(Record(box, 0.08, 0.0, SensorModel{}, rng), params, &w);
  EXPECT_EQ(w.status, ScanStatus::kTooFewHits);
  EXPECT_NEAR(EndEffectorStandoff(params, 0.05, 0.03), 0.08, 1e-12);
}

TEST(ScanGeometry, AnUnscannableSideIsDeducedFromKnownPackages) {
  // Height out of reach: length and width scanned, the height from Table 5.1's box 4.
  BoxScan b;
  b.size_m = Vec3(0.306, 0.218, 0.0);
  b.measured = {true, true, false};
  ASSERT_TRUE(DeduceFromKnownSizes(kTable51, 0.01, &b));
  EXPECT_DOUBLE_EQ(b.size_m.z(), 0.14);
  EXPECT_TRUE(b.deduced[2]);
  EXPECT_DOUBLE_EQ(b.centre_K_m.z(), 0.07);
  // The matched edges in another order (width read as 21.5, height 31: box lying on its side).
  BoxScan c;
  c.size_m = Vec3(0.0, 0.217, 0.309);
  c.measured = {false, true, true};
  ASSERT_TRUE(DeduceFromKnownSizes(kTable51, 0.01, &c));
  EXPECT_DOUBLE_EQ(c.size_m.x(), 0.14);
  // Box 8's 21 x 13.5 cm also lies within 1 cm of box 4's 21.5 x 14: the closer one is taken.
  BoxScan e;
  e.size_m = Vec3(0.0, 0.2102, 0.1341);
  e.measured = {false, true, true};
  ASSERT_TRUE(DeduceFromKnownSizes(kTable51, 0.01, &e));
  EXPECT_DOUBLE_EQ(e.size_m.x(), 0.22);
  // Nothing matches; or not exactly two measured.
  BoxScan d;
  d.size_m = Vec3(0.6, 0.6, 0.0);
  d.measured = {true, true, false};
  EXPECT_FALSE(DeduceFromKnownSizes(kTable51, 0.01, &d));
  d.measured = {true, false, false};
  EXPECT_FALSE(DeduceFromKnownSizes(kTable51, 0.01, &d));
}

TEST(ScanGeometry, SweepsThatNeverLeaveTheFaceHaveNoEdge) {
  std::mt19937 rng(1);
  const Box box{Vec3(0.31, 0.215, 0.14), Vec2(0.5, 0.0)};
  Scan s = Record(box, 0.13, 0.0, SensorModel{}, rng);
  s.up_left.resize(20);   // stopped below the top
  const ScanParams params;
  const WidthScan w = EstimateWidth(s.width_left, s.width_right, params);
  EXPECT_EQ(FindFaceEdge(s.up_left, w.left_face_y_m, 2, true, params).status, ScanStatus::kNoEdge);
  const BoxScan b = CombineScan(w, FindFaceEdge(s.up_left, w.left_face_y_m, 2, true, params), EdgeScan{}, EdgeScan{});
  EXPECT_TRUE(b.measured[1]);
  EXPECT_FALSE(b.measured[0]);
  EXPECT_FALSE(b.measured[2]);
}

}  // namespace
}  // namespace alphred::task
