#include "engine/media/frame_writer.hpp"

#include <chrono>

namespace intent::engine {

FrameWriter::FrameWriter(PngEffort effort, size_t max_queued)
    : effort_(effort), max_queued_(max_queued == 0 ? 1 : max_queued), worker_([this] { run(); }) {}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void FrameWriter::push(std::filesystem::path path, Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.emplace_back(std::move(path), std::move(image));
  changed_.notify_all();
}

void FrameWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

double FrameWriter::busySeconds() const {
  std::lock_guard lock(mutex_);
  return busy_seconds_;
}

void FrameWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping and drained
    auto job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    std::exception_ptr failure;
    try {
      writePng(job.first, job.second, effort_);
    } catch (...) {
      failure = std::current_exception();
    }
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    lock.lock();
    busy_ = false;
    busy_seconds_ += spent.count();
    if (failure && !error_) error_ = failure;
    changed_.notify_all();
  }
}

}  // namespace intent::engine
