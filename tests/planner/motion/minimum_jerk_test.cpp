#include "planner/motion/minimum_jerk.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace intent::planner {
namespace {

// Flash & Hogan's profile, checked against its published landmarks (REFERENCE §3) with finite
// differences of s itself, so the derivative functions are checked independently.
TEST(MinimumJerk, PublishedLandmarks) {
  EXPECT_DOUBLE_EQ(minimumJerk(0), 0);
  EXPECT_DOUBLE_EQ(minimumJerk(1), 1);
  EXPECT_NEAR(minimumJerk(0.5), 0.5, 1e-12);
  EXPECT_NEAR(minimumJerk(0.1893), 0.05, 2e-4);
  EXPECT_NEAR(minimumJerk(0.8107), 0.95, 2e-4);
  const double h = 1e-6;
  double peak = 0, peak_at = 0;
  for (int i = 1; i < 1000; ++i) {
    const double tau = i / 1000.0;
    const double v = (minimumJerk(tau + h) - minimumJerk(tau - h)) / (2 * h);
    EXPECT_NEAR(minimumJerkVelocity(tau), v, 1e-6);
    const double k = 1e-4;  // a wider step for the second difference (round-off ~ eps / k^2)
    const double a = (minimumJerk(tau + k) - 2 * minimumJerk(tau) + minimumJerk(tau - k)) / (k * k);
    EXPECT_NEAR(minimumJerkAcceleration(tau), a, 1e-5);
    if (v > peak) {
      peak = v;
      peak_at = tau;
    }
  }
  EXPECT_NEAR(peak, 1.875, 1e-6);
  EXPECT_NEAR(peak_at, 0.5, 1e-9);
  EXPECT_NEAR(minimumJerkAcceleration(0.5 - std::sqrt(3.0) / 6), 10 / std::sqrt(3.0), 1e-9);
}

TEST(MinimumJerk, RestToRestOutsideTheMove) {
  EXPECT_EQ(minimumJerkVelocity(0), 0);
  EXPECT_EQ(minimumJerkVelocity(1), 0);
  EXPECT_EQ(minimumJerkAcceleration(1.5), 0);
  EXPECT_EQ(minimumJerk(-1), 0);
  EXPECT_EQ(minimumJerk(2), 1);
}

TEST(MinimumJerk, DurationMeetsBothBounds) {
  // 1 rad under 2 rad/s and 5 rad/s^2: speed needs 0.9375 s, acceleration 1.0746 s.
  const double T = minimumJerkDuration(1.0, 2.0, 5.0);
  EXPECT_NEAR(T, std::sqrt(10 / std::sqrt(3.0) / 5.0), 1e-12);
  EXPECT_LE(1.875 / T, 2.0);
  EXPECT_NEAR(10 / std::sqrt(3.0) / (T * T), 5.0, 1e-9);
  EXPECT_EQ(minimumJerkDuration(0, 1, 1), 0);
}

}  // namespace
}  // namespace intent::planner
