#include "render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "render_test_util.h"

namespace alphred::render {
namespace {

using test_util::LoadArena;
using test_util::StandingData;
using test_util::TempDir;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

struct Rgb {
  int r, g, b;
};

Rgb Pixel(const std::uint8_t* image, int x, int y) {
  const std::uint8_t* p = image + (static_cast<std::size_t>(y) * kWidth + x) * 3;
  return {p[0], p[1], p[2]};
}

// The body's rgba 0.85 0.55 0.15 under any lighting keeps red > green > blue with green at
// 0.4-0.9 of red; nothing else in the scene (grey links, black feet, green floor) does.
bool IsOrange(Rgb c) {
  return c.r > 60 && c.r > c.g && c.g > c.b && c.g > 0.4 * c.r && c.g < 0.9 * c.r &&
         c.r - c.b > 40;
}
// The floor's rgba 0.1 0.8 0.2: green dominates.
bool IsFloor(Rgb c) { return c.g > c.r + 60 && c.g > c.b + 60; }
// No skybox in the arena: MuJoCo clears to black.
bool IsBackground(Rgb c) { return c.r + c.g + c.b < 30; }

class OffscreenRendererTest : public test_util::StrictMujocoTest {
 protected:
  void SetUp() override {
    StrictMujocoTest::SetUp();
    model_ = LoadArena(dir_, kWidth, kHeight);
    data_ = StandingData(model_.get());
  }
  TempDir dir_;
  test_util::ModelPtr model_;
  test_util::DataPtr data_;
};

TEST_F(OffscreenRendererTest, StandingPoseHasFeetOnTheFloor) {
  // Guards the fixture the image checks rely on: the robot stands on the plane z = 0.
  for (int limb = 1; limb <= 4; ++limb) {
    const int site =
        mj_name2id(model_.get(), mjOBJ_SITE, ("limb" + std::to_string(limb) + "_foot").c_str());
    ASSERT_GE(site, 0);
    EXPECT_NEAR(data_->site_xpos[3 * site + 2], 0.02, 0.005) << "limb " << limb;
  }
}

TEST_F(OffscreenRendererTest, FrameShowsTheRobotTheRightWayUp) {
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  EXPECT_NE(renderer.backend(), GlBackend::kAuto);
  const std::uint8_t* image = renderer.Render(data_.get());
  ASSERT_NE(image, nullptr);

  // The tracking camera centres the robot: its orange body is in the frame, around the middle.
  int orange = 0;
  double orange_x = 0.0;
  double orange_y = 0.0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (IsOrange(Pixel(image, x, y))) {
        ++orange;
        orange_x += x;
        orange_y += y;
      }
    }
  }
  ASSERT_GT(orange, kWidth * kHeight / 200) << "the robot's body is not visible";
  EXPECT_NEAR(orange_x / orange, kWidth / 2.0, kWidth / 8.0);
  EXPECT_NEAR(orange_y / orange, kHeight / 2.0, kHeight / 3.0);

  // The centre of the image is robot, not floor or sky.
  int robot_in_centre = 0;
  int centre_pixels = 0;
  for (int y = kHeight / 4; y < 3 * kHeight / 4; ++y) {
    for (int x = 3 * kWidth / 8; x < 5 * kWidth / 8; ++x) {
      const Rgb c = Pixel(image, x, y);
      ++centre_pixels;
      if (!IsFloor(c) && !IsBackground(c)) ++robot_in_centre;
    }
  }
  EXPECT_GT(robot_in_centre, centre_pixels / 10);

  // Looking down at the robot: background above the horizon in the top rows, the green floor
  // in the bottom rows. A bottom-up image (mjr_readPixels' order) fails both.
  int background_top = 0;
  int floor_bottom = 0;
  const int band = 3;
  for (int x = 0; x < kWidth; ++x) {
    for (int y = 0; y < band; ++y) {
      if (IsBackground(Pixel(image, x, y))) ++background_top;
      if (IsFloor(Pixel(image, x, kHeight - 1 - y))) ++floor_bottom;
    }
  }
  EXPECT_GT(background_top, 0.9 * band * kWidth);
  EXPECT_GT(floor_bottom, 0.9 * band * kWidth);
}

TEST_F(OffscreenRendererTest, CameraFollowsTheTrackedBody) {
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  const std::uint8_t* at_origin = renderer.Render(data_.get());
  std::vector<std::uint8_t> first(at_origin, at_origin + kWidth * kHeight * 3);
  // The floor is uniform, so a pure translation of the robot leaves the tracked view
  // unchanged up to rasterisation of the shadow and floor shading.
  data_->qpos[0] += 3.0;
  data_->qpos[1] -= 2.0;
  mj_forward(model_.get(), data_.get());
  const std::uint8_t* moved = renderer.Render(data_.get());
  int orange_first = 0;
  int orange_moved = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      orange_first += IsOrange(Pixel(first.data(), x, y));
      orange_moved += IsOrange(Pixel(moved, x, y));
    }
  }
  ASSERT_GT(orange_first, 0);
  EXPECT_NEAR(orange_moved, orange_first, 0.1 * orange_first);
}

TEST_F(OffscreenRendererTest, RejectsSizesBeyondTheModelsOffscreenBuffer) {
  try {
    OffscreenRenderer renderer(model_.get(), kWidth * 2, kHeight);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("offwidth"), std::string::npos) << e.what();
  }
}

TEST_F(OffscreenRendererTest, RejectsUnknownBodyAndBadSizes) {
  RendererOptions options;
  options.camera.body = "no_such_body";
  EXPECT_THROW(OffscreenRenderer(model_.get(), kWidth, kHeight, options), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(model_.get(), 0, kHeight), std::invalid_argument);
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  TrackingCamera bad;
  bad.distance_m = 0.0;
  EXPECT_THROW(renderer.SetCamera(bad), std::invalid_argument);
}

TEST_F(OffscreenRendererTest, OneBackendPerProcess) {
  OffscreenRenderer first(model_.get(), kWidth, kHeight);
  const GlBackend other =
      first.backend() == GlBackend::kOsmesa ? GlBackend::kEgl : GlBackend::kOsmesa;
  RendererOptions options;
  options.backend = other;
  try {
    OffscreenRenderer second(model_.get(), kWidth, kHeight, options);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("once per process"), std::string::npos) << e.what();
  }
  options.backend = first.backend();
  OffscreenRenderer same(model_.get(), kWidth, kHeight, options);
  EXPECT_NE(same.Render(data_.get()), nullptr);
}

TEST(GlBackendTest, ParsesNamesAndRejectsOthers) {
  for (GlBackend b : {GlBackend::kAuto, GlBackend::kOsmesa, GlBackend::kEgl}) {
    EXPECT_EQ(ParseGlBackend(to_string(b)), b);
  }
  try {
    ParseGlBackend("glx");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'glx'"), std::string::npos);
  }
}

}  // namespace
}  // namespace alphred::render
