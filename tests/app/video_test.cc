// Issue 2 acceptance: "A five-second --video of the standing scenario is written and shows
// the robot (check a frame)". The frame at 4.5 s must hold a compact cluster of the body's
// orange (MJCF rgba 0.85 0.55 0.15) near the image centre.
#include <cmath>
#include <map>
#include <string>

#include "app_test_util.h"

namespace alphred::app_test {
namespace {

class Video : public ScratchTest {};

TEST_F(Video, StandVideoShowsTheRobot) {
  if (!HaveProgram("ffmpeg") || !HaveProgram("ffprobe")) GTEST_SKIP() << "ffmpeg / ffprobe not installed";
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"run", kStandScenario, "--video", "--out", out.string(), "--quiet"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  const fs::path video = out / "video.mp4";
  ASSERT_TRUE(fs::exists(video)) << Describe(r);
  ASSERT_TRUE(fs::exists(out / "summary.json"));

  // Rendering only reads the simulation: the log is the one a run without --video writes.
  const fs::path plain = dir_ / "plain";
  const RunResult rp = RunAlphred({"run", kStandScenario, "--out", plain.string(), "--quiet"}, cwd(), io());
  ASSERT_EQ(rp.exit_status, 0) << Describe(rp);
  EXPECT_TRUE(ReadFile(out / "log.csv") == ReadFile(plain / "log.csv")) << "--video changed log.csv";
  // The video is renamed into place when whole (src/render/video_writer.h): no temporary left.
  EXPECT_FALSE(fs::exists(out / "video.mp4.tmp.mp4"));

  const auto [probe_status, probe] =
      Shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
            "stream=codec_type,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
            video.string() + "'");
  ASSERT_EQ(probe_status, 0) << probe;
  std::map<std::string, std::string> info;
  for (std::size_t start = 0; start < probe.size();) {
    const std::size_t end = probe.find('\n', start);
    const std::string line = probe.substr(start, end - start);
    if (const std::size_t eq = line.find('='); eq != std::string::npos) info[line.substr(0, eq)] = line.substr(eq + 1);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  EXPECT_EQ(info["codec_type"], "video") << probe;
  EXPECT_EQ(info["width"], std::to_string(tol::kVideoWidth)) << probe;
  EXPECT_EQ(info["height"], std::to_string(tol::kVideoHeight)) << probe;
  const int frames = std::atoi(info["nb_read_frames"].c_str());
  EXPECT_NEAR(frames, tol::kVideoFrames, tol::kVideoFrameSlack) << probe;

  const auto [ff_status, rgb] = Shell("ffmpeg -v error -ss 4.5 -i '" + video.string() +
                                      "' -frames:v 1 -f rawvideo -pix_fmt rgb24 - 2>/dev/null");
  ASSERT_EQ(ff_status, 0);
  const int w = tol::kVideoWidth, h = tol::kVideoHeight;
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(w) * h * 3) << "expected one 640x480 rgb24 frame";
  auto orange = [&](int x, int y) {
    const auto* p = reinterpret_cast<const unsigned char*>(rgb.data()) + 3 * (static_cast<std::size_t>(y) * w + x);
    return p[0] > tol::kOrangeMinR && p[1] > tol::kOrangeMinG && p[1] < tol::kOrangeMaxG && p[2] < tol::kOrangeMaxB;
  };
  long count = 0;
  double sx = 0, sy = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!orange(x, y)) continue;
      ++count;
      sx += x;
      sy += y;
    }
  }
  const double fraction = static_cast<double>(count) / (w * h);
  ASSERT_GT(fraction, tol::kOrangeMinFraction) << "too few body-orange pixels in the frame at 4.5 s";
  const double cx = sx / count, cy = sy / count;
  EXPECT_LT(std::abs(cx - w / 2.0), tol::kCentreBoxFraction * w) << "orange centroid x " << cx;
  EXPECT_LT(std::abs(cy - h / 2.0), tol::kCentreBoxFraction * h) << "orange centroid y " << cy;
  // A cluster, not scattered pixels: most orange lies within a quarter-width of its centroid.
  long near = 0;
  const double radius = 0.25 * w;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (orange(x, y) && std::hypot(x - cx, y - cy) < radius) ++near;
    }
  }
  EXPECT_GT(static_cast<double>(near) / count, 0.9) << "the orange pixels are not one cluster";
}

}  // namespace
}  // namespace alphred::app_test
