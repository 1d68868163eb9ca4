// End to end: frames from OffscreenRenderer through VideoWriter, decoded back by ffmpeg, still
// show the robot (the acceptance check of `alphred run --video`).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "render/child_process.h"
#include "render/offscreen_renderer.h"
#include "render/video_writer.h"
#include "render_test_util.h"

namespace alphred::render {
namespace {

namespace fs = std::filesystem;

class VideoOfRobotTest : public test_util::StrictMujocoTest {};

TEST_F(VideoOfRobotTest, DecodedFrameShowsTheRobotBody) {
  if (!ProgramOnPath("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  constexpr int kW = 320;
  constexpr int kH = 240;
  constexpr int kFps = 10;
  test_util::TempDir dir;
  auto model = test_util::LoadArena(dir, kW, kH);
  auto data = test_util::StandingData(model.get());
  const fs::path video = dir.path() / "robot.mp4";
  {
    OffscreenRenderer renderer(model.get(), kW, kH);
    VideoWriter writer(video.string(), kW, kH, kFps);
    for (int i = 0; i < kFps; ++i) {
      data->qpos[0] = 0.05 * i;  // walk along x: the tracking camera keeps the robot centred
      mj_forward(model.get(), data.get());
      ASSERT_EQ(writer.AddFrame(renderer.Render(data.get())), VideoStatus::kOk);
    }
    ASSERT_EQ(writer.Finish(), VideoStatus::kOk) << "see " << writer.log_path();
  }

  // Decode the last frame back to raw RGB with ffmpeg, independently of the writer.
  const fs::path raw = dir.path() / "last.rgb";
  ChildProcess::Options options;
  std::string error;
  auto decode = ChildProcess::Start({"ffmpeg", "-v", "error", "-sseof", "-0.2", "-i",
                                     video.string(), "-frames:v", "1", "-f", "rawvideo",
                                     "-pix_fmt", "rgb24", "-y", raw.string()},
                                    options, &error);
  ASSERT_TRUE(decode.has_value()) << error;
  ASSERT_EQ(decode->Wait(), 0);
  std::ifstream in(raw, std::ios::binary);
  const std::vector<std::uint8_t> rgb((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(kW * kH * 3));
  // Lossy yuv420p coding blurs colours, so the orange test is looser than on the raw frame.
  int orange = 0;
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    const int r = rgb[i], g = rgb[i + 1], b = rgb[i + 2];
    if (r > 80 && r > g + 20 && g > b + 20) ++orange;
  }
  EXPECT_GT(orange, kW * kH / 300);
}

}  // namespace
}  // namespace alphred::render
