#include "render/footstep_plot.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../testing/plan_record_fixture.h"
#include "render/child_process.h"
#include "render_test_util.h"
#include "runtime/plan_record_io.h"
#include "testing/ipopt.h"

namespace alphred::render {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// The PNG decoded by ffmpeg (a project dependency, scripts/setup.sh) into a binary PPM, which
// is read here: an independent reader of what gnuplot wrote.
Image DecodePng(const fs::path& png, const fs::path& scratch) {
  Image img;
  const std::string ppm = (scratch / "decoded.ppm").string();
  std::string error;
  auto ffmpeg = ChildProcess::Start({"ffmpeg", "-v", "error", "-y", "-i", png.string(), "-frames:v", "1", "-f",
                                     "image2", "-vcodec", "ppm", "-pix_fmt", "rgb24", ppm},
                                    {}, &error);
  if (!ffmpeg || ffmpeg->Wait() != 0) {
    ADD_FAILURE() << "ffmpeg could not decode " << png << ": " << error;
    return img;
  }
  std::ifstream in(ppm, std::ios::binary);
  std::string magic;
  int maxval = 0;
  in >> magic >> img.width >> img.height >> maxval;
  in.get();
  if (magic != "P6" || maxval != 255 || img.width <= 0 || img.height <= 0) {
    ADD_FAILURE() << "not an 8-bit P6 PPM: " << magic << " " << maxval;
    return img;
  }
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  in.read(reinterpret_cast<char*>(img.rgb.data()), static_cast<std::streamsize>(img.rgb.size()));
  if (!in) ADD_FAILURE() << "short PPM";
  return img;
}

// Pixels within a small L1 distance of `rgb` (anti-aliasing blurs only the markers' rims).
int CountColour(const Image& img, const std::array<int, 3>& rgb) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3) {
    const int d = std::abs(img.rgb[i] - rgb[0]) + std::abs(img.rgb[i + 1] - rgb[1]) + std::abs(img.rgb[i + 2] - rgb[2]);
    n += d <= 24;
  }
  return n;
}

const PlanRecordW& World() {
  static const PlanRecordW w = ToWorld(testing::MakeTestPlanRecord());
  return w;
}

TEST(FootstepPlot, DrawsTheThreeFootholdKindsOverTheMap) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  TempDir dir;
  const std::string png = (dir.path() / "plots" / "plan_007.png").string();
  const PlotResult r = PlotFootsteps({World()}, {png});
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.written, std::vector<std::string>{png});
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // A blank 1000 x 900 canvas compresses to a few kB; the map, paths and markers are more.
  EXPECT_GT(fs::file_size(png), 30000u);
  const Image img = DecodePng(png, dir.path());
  ASSERT_EQ(img.width, 1000);
  ASSERT_EQ(img.height, 900);
  // 8 markers of each kind (and the key's sample): each at least a few dozen pixels.
  EXPECT_GT(CountColour(img, kNominalRgb), 200);
  EXPECT_GT(CountColour(img, kAdjustedRgb), 200);
  EXPECT_GT(CountColour(img, kOptimizedRgb), 100);
  // The map underneath: the palette's ends are the flat ground (h = 0) and the block's top.
  EXPECT_GT(CountColour(img, kMapLowRgb), 50000);
  EXPECT_GT(CountColour(img, kMapHighRgb), 3000);
}

TEST(FootstepPlot, WithoutStepsNoMarkerColourAppears) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  // The check above would pass on an image that has those colours anyway (palette, CoP
  // dots, paths): a plan without steps must show none of them.
  TempDir dir;
  PlanRecordW w = World();
  for (PlanFootW& f : w.feet) f.steps.clear();
  const std::string png = (dir.path() / "plan_000.png").string();
  const PlotResult r = PlotFootsteps({w}, {png});
  ASSERT_TRUE(r.ok()) << r.error;
  const Image img = DecodePng(png, dir.path());
  ASSERT_GT(img.width, 0);
  EXPECT_EQ(CountColour(img, kNominalRgb), 0);
  EXPECT_EQ(CountColour(img, kAdjustedRgb), 0);
  EXPECT_EQ(CountColour(img, kOptimizedRgb), 0);
}

TEST(FootstepPlot, PlanFolderDrawsEveryPlanFile) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  TempDir dir;
  const fs::path plans = dir.path() / "plans";
  fs::create_directories(plans);
  PlanRecordW a = World(), b = World();
  b.index = 8;
  b.map.clear();   // a plan made before the map knew anything
  ASSERT_TRUE(WritePlanRecordJson((plans / PlanFileName(a.index)).string(), a));
  ASSERT_TRUE(WritePlanRecordJson((plans / PlanFileName(b.index)).string(), b));
  const PlotResult r = PlotPlanFolder(plans.string(), (dir.path() / "plots").string());
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.written.size(), 2u);
  EXPECT_EQ(fs::path(r.written[0]).filename(), "plan_007.png");
  EXPECT_EQ(fs::path(r.written[1]).filename(), "plan_008.png");
  for (const std::string& f : r.written) EXPECT_GT(fs::file_size(f), 10000u) << f;
}

TEST(FootstepPlot, BadPlanFileIsReportedWithItsName) {
  TempDir dir;
  const fs::path plans = dir.path() / "plans";
  fs::create_directories(plans);
  std::ofstream(plans / "plan_001.json") << "{\"format\": \"alphred_plan_record_v1\"}";
  const PlotResult r = PlotPlanFolder(plans.string(), (dir.path() / "plots").string());
  EXPECT_EQ(r.status, PlotStatus::kBadLog);
  EXPECT_NE(r.error.find("plan_001.json"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("index"), std::string::npos) << r.error;
}

TEST(FootstepPlot, MissingGnuplotIsReported) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  TempDir dir;
  FootstepPlotOptions o;
  o.gnuplot = "alphred-no-such-gnuplot";
  const PlotResult r = PlotFootsteps({World()}, {(dir.path() / "p.png").string()}, o);
  EXPECT_EQ(r.status, PlotStatus::kGnuplotFailed);
  EXPECT_NE(r.error.find("gnuplot"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace alphred::render
