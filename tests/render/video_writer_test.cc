#include "render/video_writer.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/child_process.h"
#include "render_test_util.h"

namespace alphred::render {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

constexpr int kWidth = 96;
constexpr int kHeight = 64;

// A frame that changes every step, so the encoder cannot drop or merge frames as duplicates.
std::vector<std::uint8_t> Frame(int index) {
  std::vector<std::uint8_t> rgb(kWidth * kHeight * 3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      std::uint8_t* p = &rgb[(y * kWidth + x) * 3];
      p[0] = static_cast<std::uint8_t>(x * 2 + index * 7);
      p[1] = static_cast<std::uint8_t>(y * 3);
      p[2] = static_cast<std::uint8_t>(index * 8);
    }
  }
  return rgb;
}

// ffprobe decodes every frame (-count_frames), independently of what ffmpeg reported.
std::string Probe(const fs::path& video, const fs::path& out) {
  ChildProcess::Options options;
  options.stdout_path = out.string();
  std::string error;
  auto probe = ChildProcess::Start({"ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                    "v:0", "-show_entries", "stream=nb_read_frames,width,height",
                                    "-of", "default=noprint_wrappers=1", video.string()},
                                   options, &error);
  if (!probe) return "ffprobe did not start: " + error;
  if (probe->Wait() != 0) return "ffprobe failed";
  std::FILE* f = std::fopen(out.c_str(), "r");
  std::string text;
  std::array<char, 256> buffer{};
  while (f != nullptr && std::fgets(buffer.data(), buffer.size(), f) != nullptr) {
    text += buffer.data();
  }
  if (f != nullptr) std::fclose(f);
  return text;
}

class VideoWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!ProgramOnPath("ffmpeg") || !ProgramOnPath("ffprobe")) {
      GTEST_SKIP() << "ffmpeg/ffprobe not installed";
    }
  }
  TempDir dir_;
};

TEST_F(VideoWriterTest, WritesOneSecondWithEveryFrame) {
  const fs::path video = dir_.path() / "run.mp4";
  constexpr int kFps = 30;
  {
    VideoWriter writer(video.string(), kWidth, kHeight, kFps);
    for (int i = 0; i < kFps; ++i) {
      ASSERT_EQ(writer.AddFrame(Frame(i).data()), VideoStatus::kOk) << "frame " << i;
    }
    // Until Finish, only the temporary file exists: a crash here leaves no run.mp4.
    EXPECT_FALSE(fs::exists(video));
    EXPECT_EQ(writer.AddFrame(nullptr), VideoStatus::kNullFrame);
    ASSERT_EQ(writer.Finish(), VideoStatus::kOk) << "see " << writer.log_path();
    EXPECT_EQ(writer.ffmpeg_exit_code(), 0);
    EXPECT_EQ(writer.frames_written(), kFps);
    EXPECT_FALSE(fs::exists(writer.temporary_path()));
    EXPECT_TRUE(fs::exists(writer.log_path()));
    EXPECT_EQ(writer.AddFrame(Frame(0).data()), VideoStatus::kFinished);
    EXPECT_EQ(writer.Finish(), VideoStatus::kOk);
  }
  ASSERT_TRUE(fs::exists(video));
  const std::string probe = Probe(video, dir_.path() / "probe.txt");
  EXPECT_NE(probe.find("width=" + std::to_string(kWidth)), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=" + std::to_string(kHeight)), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=" + std::to_string(kFps)), std::string::npos) << probe;
}

TEST_F(VideoWriterTest, AbandonedVideoLeavesNoFile) {
  const fs::path video = dir_.path() / "abandoned.mp4";
  std::string tmp;
  {
    VideoWriter writer(video.string(), kWidth, kHeight, 25);
    tmp = writer.temporary_path();
    ASSERT_EQ(writer.AddFrame(Frame(0).data()), VideoStatus::kOk);
  }
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(tmp));
}

TEST_F(VideoWriterTest, EncoderThatDiesIsAStatusNotACrash) {
  // `false` takes the place of ffmpeg: it exits at once with status 1 without reading its
  // input, so writes hit a closed pipe (SIGPIPE must not kill the test).
  const fs::path video = dir_.path() / "broken.mp4";
  VideoWriterOptions options;
  options.ffmpeg = "false";
  VideoWriter writer(video.string(), kWidth, kHeight, 30, options);
  VideoStatus status = VideoStatus::kOk;
  const std::vector<std::uint8_t> frame = Frame(0);
  for (int i = 0; i < 1000 && status == VideoStatus::kOk; ++i) status = writer.AddFrame(frame.data());
  EXPECT_EQ(status, VideoStatus::kEncoderGone);
  EXPECT_EQ(writer.AddFrame(frame.data()), VideoStatus::kEncoderGone);
  EXPECT_EQ(writer.Finish(), VideoStatus::kEncoderGone);
  EXPECT_EQ(writer.ffmpeg_exit_code(), 1);
  EXPECT_FALSE(fs::exists(video));
}

TEST_F(VideoWriterTest, ZeroFramesGivesNoVideo) {
  const fs::path video = dir_.path() / "empty.mp4";
  VideoWriter writer(video.string(), kWidth, kHeight, 30);
  EXPECT_EQ(writer.Finish(), VideoStatus::kNoFrames);
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(writer.temporary_path()));
}

TEST(VideoWriterArgs, RejectsBadArgumentsAndMissingFfmpeg) {
  TempDir dir;
  const std::string path = (dir.path() / "x.mp4").string();
  EXPECT_THROW(VideoWriter(path, 95, 64, 30), std::invalid_argument);
  EXPECT_THROW(VideoWriter(path, 96, 64, 0.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter("", 96, 64, 30), std::invalid_argument);
  VideoWriterOptions options;
  options.ffmpeg = (dir.path() / "no-such-ffmpeg").string();
  options.codec = "mpeg4";
  try {
    VideoWriter writer(path, 96, 64, 30, options);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-ffmpeg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace alphred::render
