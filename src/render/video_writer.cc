#include "render/video_writer.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "render/child_process.h"

namespace alphred::render {
namespace {

std::string FormatFps(double fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", fps);
  return text;
}

// Debian's ffmpeg has libx264; a minimal build may not, and mpeg4 is always built in.
std::string PickCodec(const std::string& ffmpeg, const std::string& scratch_path) {
  std::string error;
  ChildProcess::Options options;
  options.stdout_path = scratch_path;
  auto probe = ChildProcess::Start({ffmpeg, "-hide_banner", "-encoders"}, options, &error);
  if (!probe || probe->Wait() != 0) return "mpeg4";
  std::ifstream in(scratch_path);
  std::stringstream listing;
  listing << in.rdbuf();
  return listing.str().find(" libx264 ") != std::string::npos ? "libx264" : "mpeg4";
}

}  // namespace

std::string_view to_string(VideoStatus status) {
  switch (status) {
    case VideoStatus::kOk:
      return "ok";
    case VideoStatus::kFinished:
      return "finished";
    case VideoStatus::kEncoderGone:
      return "encoder_gone";
    case VideoStatus::kEncoderFailed:
      return "encoder_failed";
    case VideoStatus::kRenameFailed:
      return "rename_failed";
    case VideoStatus::kNoFrames:
      return "no_frames";
    case VideoStatus::kNullFrame:
      return "null_frame";
  }
  return "unknown";
}

VideoWriter::VideoWriter(std::string path, int width, int height, double fps,
                         VideoWriterOptions options)
    : path_(std::move(path)),
      tmp_path_(path_ + ".tmp.mp4"),
      log_path_(path_ + ".ffmpeg.log"),
      frame_bytes_(0) {
  if (path_.empty()) throw std::invalid_argument("VideoWriter: path is empty");
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("VideoWriter: width and height must be positive and even, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  if (!(fps > 0.0)) {
    throw std::invalid_argument("VideoWriter: fps must be > 0, got " + std::to_string(fps));
  }
  frame_bytes_ = static_cast<std::size_t>(width) * height * 3;
  codec_ = options.codec.empty() ? PickCodec(options.ffmpeg, log_path_) : options.codec;

  std::vector<std::string> argv = {options.ffmpeg, "-y", "-hide_banner", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s",
                                   std::to_string(width) + "x" + std::to_string(height), "-r",
                                   FormatFps(fps), "-i", "-", "-c:v", codec_};
  if (codec_ == "libx264") {
    argv.insert(argv.end(), {"-preset", "veryfast", "-crf", "20"});
  } else if (codec_ == "mpeg4") {
    argv.insert(argv.end(), {"-q:v", "3"});
  }
  // yuv420p is what browsers and default players decode; faststart puts the index first so
  // the file plays while it is still being copied.
  argv.insert(argv.end(), {"-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4",
                           tmp_path_});

  ChildProcess::Options child;
  child.pipe_stdin = true;
  child.stdout_path = log_path_;
  child.stderr_path = log_path_;
  std::string error;
  auto process = ChildProcess::Start(argv, child, &error);
  if (!process) {
    throw std::runtime_error("VideoWriter: " + error + " (is ffmpeg installed?)");
  }
  ffmpeg_ = std::make_unique<ChildProcess>(std::move(*process));
}

VideoWriter::~VideoWriter() {
  if (!finished_ && ffmpeg_) {
    ffmpeg_->Wait();
    std::remove(tmp_path_.c_str());
  }
}

VideoStatus VideoWriter::AddFrame(const std::uint8_t* rgb) {
  if (finished_) return VideoStatus::kFinished;
  if (status_ != VideoStatus::kOk) return status_;
  if (rgb == nullptr) return VideoStatus::kNullFrame;
  if (!ffmpeg_->Write(rgb, frame_bytes_)) {
    status_ = VideoStatus::kEncoderGone;
    return status_;
  }
  ++frames_;
  return VideoStatus::kOk;
}

VideoStatus VideoWriter::Finish() {
  if (finished_) return status_;
  finished_ = true;
  exit_code_ = ffmpeg_->Wait();
  if (status_ == VideoStatus::kOk && exit_code_ != 0) status_ = VideoStatus::kEncoderFailed;
  if (status_ == VideoStatus::kOk && frames_ == 0) status_ = VideoStatus::kNoFrames;
  if (status_ == VideoStatus::kOk && std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    status_ = VideoStatus::kRenameFailed;
  }
  if (status_ != VideoStatus::kOk) std::remove(tmp_path_.c_str());
  return status_;
}

}  // namespace alphred::render
