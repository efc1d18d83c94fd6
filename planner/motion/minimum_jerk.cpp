#include "planner/motion/minimum_jerk.hpp"

#include <algorithm>
#include <cmath>

namespace intent::planner {

double minimumJerk(double tau) {
  if (tau <= 0) return 0;
  if (tau >= 1) return 1;
  const double t3 = tau * tau * tau;
  return t3 * (10 + tau * (-15 + 6 * tau));
}

double minimumJerkVelocity(double tau) {
  if (tau <= 0 || tau >= 1) return 0;
  const double t2 = tau * tau;
  return t2 * (30 + tau * (-60 + 30 * tau));
}

double minimumJerkAcceleration(double tau) {
  if (tau <= 0 || tau >= 1) return 0;
  return tau * (60 + tau * (-180 + 120 * tau));
}

double minimumJerkDuration(double distance, double max_velocity, double max_acceleration) {
  if (distance <= 0) return 0;
  const double peak_acceleration = 10.0 / std::sqrt(3.0);
  return std::max(1.875 * distance / max_velocity,
                  std::sqrt(peak_acceleration * distance / max_acceleration));
}

}  // namespace intent::planner
