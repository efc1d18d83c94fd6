#include "planner/motion/trapezoid_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace intent::planner {
namespace {

// Samples u(t) at 10 kHz and returns the largest joint speed and acceleration per limit.
void measure(const TrapezoidProfile& p, const Eigen::VectorXd& dq, double& speed_ratio,
             double& acceleration_ratio, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  const double h = 1e-4;
  speed_ratio = acceleration_ratio = 0;
  for (double t = 0; t <= p.duration_s; t += h) {
    const double du = (p.progress(t + h) - p.progress(t - h)) / (2 * h);
    const double ddu = (p.progress(t + h) - 2 * p.progress(t) + p.progress(t - h)) / (h * h);
    for (Eigen::Index i = 0; i < dq.size(); ++i) {
      speed_ratio = std::max(speed_ratio, std::abs(dq[i] * du) / v[i]);
      acceleration_ratio = std::max(acceleration_ratio, std::abs(dq[i] * ddu) / a[i]);
    }
  }
}

TEST(TrapezoidProfile, LongMoveCruisesAtTheTightestVelocityLimit) {
  Eigen::VectorXd dq(3), v(3), a(3);
  dq << 2.0, -1.0, 0.5;
  v << 1.0, 2.0, 2.0;
  a << 4.0, 4.0, 1.0;
  const TrapezoidProfile p = TrapezoidProfile::fastest(dq, v, a);
  // Joint 0 limits speed (du/dt <= 0.5), joints 0 and 2 acceleration (<= 2): trapezoid.
  EXPECT_NEAR(p.duration_s, 1 / 0.5 + 0.5 / 2.0, 1e-12);
  double speed = 0, acceleration = 0;
  measure(p, dq, speed, acceleration, v, a);
  EXPECT_NEAR(speed, 1.0, 1e-3);  // saturated: nothing faster is allowed
  EXPECT_LE(acceleration, 1.0 + 1e-3);
  EXPECT_GT(acceleration, 0.99);
  EXPECT_NEAR(p.progress(p.duration_s), 1.0, 1e-12);
  EXPECT_NEAR(p.progress(0.5 * p.duration_s), 0.5, 1e-12);  // symmetric
}

TEST(TrapezoidProfile, ShortMoveIsATriangle) {
  Eigen::VectorXd dq(1), v(1), a(1);
  dq << 0.1;
  v << 2.0;
  a << 5.0;
  const TrapezoidProfile p = TrapezoidProfile::fastest(dq, v, a);
  EXPECT_NEAR(p.duration_s, 2 * std::sqrt(0.1 / 5.0), 1e-12);  // bang-bang
  double speed = 0, acceleration = 0;
  measure(p, dq, speed, acceleration, v, a);
  EXPECT_LT(speed, 1.0);
  EXPECT_NEAR(acceleration, 1.0, 1e-3);
  EXPECT_EQ(TrapezoidProfile::fastest(Eigen::VectorXd::Zero(1), v, a).duration_s, 0);
}

}  // namespace
}  // namespace intent::planner
