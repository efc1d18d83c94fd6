#include "engine/media/video_writer.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace intent::engine {

namespace {

// fps as ffmpeg's rational "N/D" (exact for integers and for 23.976-style rates).
std::string rational(double fps) {
  const long scaled = std::lround(fps * 1000.0);
  if (scaled % 1000 == 0) return std::to_string(scaled / 1000) + "/1";
  return std::to_string(scaled) + "/1000";
}

}  // namespace

VideoWriter::VideoWriter(const std::filesystem::path& target, int width, int height, double fps,
                         const VideoSettings& settings)
    : target_(target), width_(width), height_(height), temporary_(target) {
  if (width <= 0 || height <= 0 || !(fps > 0))
    throw VideoError("video " + target.string() + ": bad size or frame rate");
  // The output: our own temporary, handed to ffmpeg as fd 3 and opened by it through
  // /dev/fd/3 (seekable, so the mp4 index can be written at the end). The name is registered
  // before it exists, so an interrupt can never leave it behind.
  const int output_fd =
      open(temporary_.path().c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (output_fd < 0)
    throw VideoError("cannot create " + temporary_.path().string() + ": " + std::strerror(errno));
  char log_template[] = "/tmp/intent-ffmpeg-XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd < 0) {
    close(output_fd);
    throw VideoError(std::string("cannot create ffmpeg's log file: ") + std::strerror(errno));
  }
  log_path_ = log_template;
  // A socket rather than a pipe: send(MSG_NOSIGNAL) reports a dead encoder as an error
  // instead of raising SIGPIPE in the whole process.
  int sockets[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
    close(output_fd);
    close(log_fd);
    throw VideoError(std::string("socketpair: ") + std::strerror(errno));
  }
  // Odd sizes are padded by one pixel: yuv420p needs even dimensions.
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  std::vector<std::string> args = {settings.ffmpeg,
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pixel_format",
                                   "rgb24",
                                   "-video_size",
                                   size,
                                   "-framerate",
                                   rational(fps),
                                   "-i",
                                   "pipe:0",
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   settings.preset,
                                   "-crf",
                                   std::to_string(settings.crf),
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-r",
                                   rational(fps),
                                   "-f",
                                   "mp4",
                                   "file:/dev/fd/3"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  posix_spawn_file_actions_adddup2(&actions, output_fd, 3);
  const int spawned = posix_spawnp(&child_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(sockets[1]);
  close(output_fd);
  close(log_fd);
  if (spawned != 0) {
    child_ = -1;
    close(sockets[0]);
    std::filesystem::remove(log_path_);
    throw VideoError("cannot start '" + settings.ffmpeg + "' for " + target.string() + ": " +
                     std::strerror(spawned) + " (install Debian's ffmpeg)");
  }
  input_fd_ = sockets[0];
}

VideoWriter::~VideoWriter() {
  stopChild();
  if (!log_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(log_path_, ec);
  }
}

void VideoWriter::stopChild() {
  if (input_fd_ >= 0) close(input_fd_);
  input_fd_ = -1;
  if (child_ > 0) {
    kill(child_, SIGTERM);
    int status = 0;
    while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
    }
    child_ = -1;
  }
}

void VideoWriter::failWithLog(const std::string& what) {
  std::ifstream log(log_path_);
  std::stringstream text;
  text << log.rdbuf();
  std::string message = "video " + target_.string() + ": " + what;
  if (!text.str().empty()) message += "; ffmpeg said: " + text.str();
  while (!message.empty() && message.back() == '\n') message.pop_back();
  stopChild();
  throw VideoError(message);
}

void VideoWriter::push(const Image& frame) {
  if (input_fd_ < 0) throw VideoError("video " + target_.string() + ": already finished");
  if (frame.width != width_ || frame.height != height_)
    throw VideoError("video " + target_.string() + ": frame is " + std::to_string(frame.width) +
                     "x" + std::to_string(frame.height) + ", the video " + std::to_string(width_) +
                     "x" + std::to_string(height_));
  size_t sent = 0;
  while (sent < frame.rgb.size()) {
    const ssize_t n =
        send(input_fd_, frame.rgb.data() + sent, frame.rgb.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) failWithLog(std::string("ffmpeg stopped reading (") + std::strerror(errno) + ")");
    sent += static_cast<size_t>(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (input_fd_ < 0) throw VideoError("video " + target_.string() + ": already finished");
  close(input_fd_);
  input_fd_ = -1;
  int status = 0;
  while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    failWithLog(WIFEXITED(status)
                    ? "ffmpeg exited with status " + std::to_string(WEXITSTATUS(status))
                    : "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status)));
  if (frames_ == 0) failWithLog("no frames were written");
  try {
    temporary_.commit();
  } catch (const std::filesystem::filesystem_error& e) {
    throw VideoError(e.what());
  }
}

}  // namespace intent::engine
