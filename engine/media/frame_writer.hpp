#pragma once
// Writes rendered frames as PNG on a worker thread, so encoding the previous frame overlaps
// drawing the next one (REFERENCE.md §7: at 720p the encoder costs as much as the draw).

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "engine/media/image.hpp"

namespace intent::engine {

// A bounded queue of (path, image) jobs and one encoder thread. push() blocks while
// `max_queued` images wait. finish() (or the destructor) drains the queue; the first
// encoder error is rethrown from push() or finish(). Not copyable; one producer thread.
class FrameWriter {
 public:
  explicit FrameWriter(PngEffort effort = PngEffort::kFast, size_t max_queued = 2);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues `image` to be written atomically to `path`.
  void push(std::filesystem::path path, Image image);
  // Waits until every queued frame is on disk; rethrows the first write error.
  void finish();
  // Seconds the worker has spent encoding and writing so far.
  double busySeconds() const;

 private:
  void run();
  void rethrowIfFailed();

  PngEffort effort_;
  size_t max_queued_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::filesystem::path, Image>> queue_;
  bool stopping_ = false;
  bool busy_ = false;
  double busy_seconds_ = 0;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace intent::engine
