#pragma once
// Writes frames to an H.264 video by piping raw RGB to an ffmpeg child process (Debian's
// ffmpeg, libx264, yuv420p): no temporary images. The file appears atomically: ffmpeg writes a
// registered temporary beside the target, renamed onto it when the encoder has succeeded.
//
// Ownership/threading: a VideoWriter owns its child process and the temporary; use it from
// one thread. The destructor of an unfinished writer stops the child and removes the temporary.

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/media/atomic_file.hpp"
#include "engine/media/image.hpp"

namespace intent::engine {

// Thrown when ffmpeg cannot be started, dies, or reports an error; what() quotes its log.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Encoder settings (the defaults are the shot defaults).
struct VideoSettings {
  std::string ffmpeg = "ffmpeg";    // executable, looked up on PATH
  int crf = 18;                     // x264 constant rate factor: 0 lossless .. 51 worst
  std::string preset = "veryfast";  // x264 speed/size trade-off
};

class VideoWriter {
 public:
  // Starts ffmpeg for `width` x `height` frames at `fps` frames/s into `target` (.mp4).
  // Throws VideoError when ffmpeg cannot be started.
  VideoWriter(const std::filesystem::path& target, int width, int height, double fps,
              const VideoSettings& settings = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Sends one frame (must be width x height). Throws VideoError when ffmpeg has died.
  void push(const Image& frame);
  // Ends the stream, waits for ffmpeg and renames the video onto the target.
  // Throws VideoError (with ffmpeg's log) when it failed.
  void finish();
  // Frames sent so far.
  int framesWritten() const { return frames_; }

 private:
  [[noreturn]] void failWithLog(const std::string& what);
  void stopChild();

  std::filesystem::path target_;
  int width_, height_;
  AtomicTemporary temporary_;
  std::filesystem::path log_path_;
  int input_fd_ = -1;  // our end of ffmpeg's stdin
  pid_t child_ = -1;
  int frames_ = 0;
};

}  // namespace intent::engine
