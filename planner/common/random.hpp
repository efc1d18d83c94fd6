#pragma once
// Deterministic randomness (DESIGN.md conventions): one seeded std::mt19937_64 per
// planning run, with our own mapping to reals and integers, because the standard
// distributions produce different sequences on different standard libraries.

#include <cstdint>
#include <random>

namespace intent::planner {

// A seeded engine plus portable uniform draws. Not thread-safe: one per thread/run.
class Random {
 public:
  explicit Random(std::uint64_t seed = 0) : engine_(seed) {}

  // Uniform real in [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform real in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [lo, hi] (inclusive), unbiased by rejection.
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1u;
    if (span == 0) return static_cast<std::int64_t>(engine_());  // full 64-bit range
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
    std::uint64_t draw;
    do draw = engine_();
    while (draw >= limit);
    return lo + static_cast<std::int64_t>(draw % span);
  }
  // Standard normal by Box-Muller (portable, unlike std::normal_distribution).
  double normal();
  // The raw engine, for seeding child generators.
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace intent::planner
