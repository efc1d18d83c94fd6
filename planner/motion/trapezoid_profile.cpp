#include "planner/motion/trapezoid_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intent::planner {

TrapezoidProfile TrapezoidProfile::fastest(const Eigen::VectorXd& dq,
                                           const Eigen::VectorXd& max_velocity,
                                           const Eigen::VectorXd& max_acceleration) {
  TrapezoidProfile profile;
  double rate = std::numeric_limits<double>::infinity();
  double rate_change = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < dq.size(); ++i) {
    const double d = std::abs(dq[i]);
    if (d <= 0) continue;
    rate = std::min(rate, max_velocity[i] / d);
    rate_change = std::min(rate_change, max_acceleration[i] / d);
  }
  if (!std::isfinite(rate)) return profile;  // nothing moves
  profile.max_rate_change = rate_change;
  if (rate * rate / rate_change >= 1.0) {
    // Triangle: the cruise speed is never reached; accelerate over half the line.
    profile.accelerate_s = std::sqrt(1.0 / rate_change);
    profile.max_rate = rate_change * profile.accelerate_s;
    profile.duration_s = 2 * profile.accelerate_s;
  } else {
    profile.max_rate = rate;
    profile.accelerate_s = rate / rate_change;
    profile.duration_s = 1.0 / rate + profile.accelerate_s;
  }
  return profile;
}

double TrapezoidProfile::progress(double t) const {
  if (duration_s <= 0 || t >= duration_s) return 1.0;
  if (t <= 0) return 0.0;
  const double ta = accelerate_s;
  if (t < ta) return 0.5 * max_rate_change * t * t;
  const double remaining = duration_s - t;
  if (remaining < ta) return 1.0 - 0.5 * max_rate_change * remaining * remaining;
  return 0.5 * max_rate_change * ta * ta + max_rate * (t - ta);
}

}  // namespace intent::planner
