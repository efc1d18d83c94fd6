#pragma once
// One termination condition for every planner (OMPL's PlannerTerminationCondition, reduced to the
// two limits this project uses): wall-clock time and an iteration count. An iteration limit makes a
// run deterministic regardless of machine speed.

#include <chrono>
#include <cstdint>

namespace intent::planner {

// When a planner must give up. A zero field means "no limit"; at least one should be set.
struct TerminationCondition {
  double time_limit_s = 1.0;        // wall-clock budget (s); 0 = unlimited
  std::int64_t max_iterations = 0;  // planner iterations (RPP moves, RRT extensions); 0 = unlimited
};

// The running state of a TerminationCondition inside one solve(). Not thread-safe.
class TerminationClock {
 public:
  // Starts the clock now.
  explicit TerminationClock(const TerminationCondition& condition)
      : condition_(condition), start_(std::chrono::steady_clock::now()) {}

  // Counts one iteration; true when a limit has been reached.
  bool tick() {
    ++iterations_;
    return expired();
  }
  // True when the iteration or time limit has been reached (time read every 16th call).
  bool expired() {
    if (condition_.max_iterations > 0 && iterations_ >= condition_.max_iterations) return true;
    if (condition_.time_limit_s > 0 && (++polls_ & 15) == 0) {
      timed_out_ = timed_out_ || elapsedSeconds() >= condition_.time_limit_s;
    }
    return timed_out_;
  }
  // Seconds since the clock started.
  double elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // Iterations counted so far.
  std::int64_t iterations() const { return iterations_; }

 private:
  TerminationCondition condition_;
  std::chrono::steady_clock::time_point start_;
  std::int64_t iterations_ = 0;
  std::int64_t polls_ = 0;
  bool timed_out_ = false;
};

}  // namespace intent::planner
