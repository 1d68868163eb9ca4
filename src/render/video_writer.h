// MP4 video from raw RGB frames, encoded by an ffmpeg child process (no libav linking, so the
// build needs no codec headers and a crashing encoder cannot take the simulation down).
//
// The video is written to `path + ".tmp.mp4"` and renamed to `path` only when ffmpeg exits
// with status 0, so a run that dies half way never leaves a truncated file under the final
// name. ffmpeg's own messages go to `path + ".ffmpeg.log"`, not to the terminal, where they
// would break the progress bar.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace alphred::render {

enum class VideoStatus {
  kOk,
  kFinished,       // AddFrame after Finish
  kEncoderGone,    // ffmpeg closed its input (it crashed or rejected the stream); see the log
  kEncoderFailed,  // ffmpeg exited with a nonzero status; see ffmpeg_exit_code() and the log
  kRenameFailed,   // encoded, but the temporary file could not be renamed to path
  kNoFrames,       // Finish without a frame: ffmpeg would exit 0 with an unplayable file
  kNullFrame,      // AddFrame(nullptr), e.g. from a failed OffscreenRenderer::Render; not sticky
};

std::string_view to_string(VideoStatus status);

struct VideoWriterOptions {
  std::string ffmpeg = "ffmpeg";  // program name (looked up on PATH) or path
  // Encoder: empty picks libx264 when this ffmpeg has it, else mpeg4 (always built in).
  std::string codec;
};

class ChildProcess;

class VideoWriter {
 public:
  // Starts ffmpeg for frames of width x height pixels (both even: H.264 and MPEG-4 in
  // yuv420p subsample chroma by 2) at fps frames per second (> 0). Throws
  // std::invalid_argument for bad sizes, fps or an empty path, and std::runtime_error when
  // ffmpeg cannot be started.
  VideoWriter(std::string path, int width, int height, double fps,
              VideoWriterOptions options = {});
  // Without Finish the video is abandoned: ffmpeg is stopped and the temporary file removed.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame of width * height * 3 bytes, RGB, top row first (what
  // OffscreenRenderer::Render returns). Blocks while ffmpeg catches up. After an encoder
  // failure every later call returns the same status.
  VideoStatus AddFrame(const std::uint8_t* rgb);

  // Ends the stream, waits for ffmpeg and, on success, renames the temporary file to path().
  // Calling it again returns the first result.
  VideoStatus Finish();

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return tmp_path_; }
  const std::string& log_path() const { return log_path_; }
  const std::string& codec() const { return codec_; }
  int frames_written() const { return frames_; }
  // ffmpeg's exit status once Finish has waited for it, else -1.
  int ffmpeg_exit_code() const { return exit_code_; }

 private:
  std::string path_;
  std::string tmp_path_;
  std::string log_path_;
  std::string codec_;
  std::size_t frame_bytes_;
  int frames_ = 0;
  int exit_code_ = -1;
  VideoStatus status_ = VideoStatus::kOk;
  bool finished_ = false;
  std::unique_ptr<ChildProcess> ffmpeg_;
};

}  // namespace alphred::render
