#include "planner/collision/motion_validator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace intent::planner {

MotionValidator::MotionValidator(const ConfigurationSpace& space, MotionValidatorSettings settings)
    : space_(space), settings_(settings) {
  if (!(settings_.resolution_m > 0.0 && settings_.resolution_m <= kMaxResolutionM)) {
    throw std::invalid_argument("MotionValidator: resolution_m must be in (0, 0.001] m");
  }
}

bool MotionValidator::checkMotion(CollisionContext& context, const Eigen::VectorXd& a,
                                  const Eigen::VectorXd& b) const {
  if (!space_.isValid(context, b)) return false;
  if (!settings_.use_clearance || allowedContactsMove(context, a)) {
    return checkSampled(context, a, b);
  }
  return checkAdvancing(context, a, b);
}

bool MotionValidator::allowedContactsMove(CollisionContext& context,
                                          const Eigen::VectorXd& q) const {
  WorldState& state = context.scratchState();
  space_.toWorldState(q, state);
  for (const AllowedContact& c : state.allowed.pairs) {
    if (space_.movesRelatively(c.a, c.b)) return true;
  }
  return false;
}

bool MotionValidator::checkSampled(CollisionContext& context, const Eigen::VectorXd& a,
                                   const Eigen::VectorXd& b) const {
  // n pieces of bound B / n <= resolution each; the interior samples i / n are checked in
  // coarse-to-fine (bisection) order, so that a collision in the middle is found early.
  const double bound = space_.displacementBound(a, b);
  const int segments = std::max(1, static_cast<int>(std::ceil(bound / settings_.resolution_m)));
  if (segments == 1) return true;  // both ends checked, the piece moves no point > resolution
  int stride = 1;
  while (stride * 2 < segments) stride *= 2;
  std::vector<char> done(segments + 1, 0);
  done[0] = done[segments] = 1;
  for (; stride >= 1; stride /= 2) {
    for (int i = stride; i < segments; i += stride) {
      if (done[i]) continue;
      done[i] = 1;
      if (!space_.isValid(context, space_.interpolate(a, b, static_cast<double>(i) / segments))) {
        return false;
      }
    }
  }
  return true;
}

bool MotionValidator::checkAdvancing(CollisionContext& context, const Eigen::VectorXd& a,
                                     const Eigen::VectorXd& b) const {
  const double bound = space_.displacementBound(a, b);  // B: any point moves <= t B by t
  if (bound <= settings_.resolution_m) return true;     // both ends checked
  const double factor = space_.relativeMotionFactor();
  WorldState& state = context.scratchState();
  auto clearance_at = [&](double t) {
    space_.toWorldState(space_.interpolate(a, b, t), state);
    return context.clearance(state);
  };
  // Two fronts, lo from a and hi from b; [0, lo] and [hi, 1] are proven.
  double lo = 0.0, hi = 1.0;
  double clearance_lo = clearance_at(0.0), clearance_hi = clearance_at(1.0);
  const double min_step = settings_.resolution_m / bound;  // one resolution, as a fraction
  while (true) {
    // The gap's points are within (t - lo) B of the lo end and (hi - t) B of the hi end.
    const double gap = (hi - lo) * bound;
    if (factor * gap < clearance_lo + clearance_hi) return true;
    if (gap <= settings_.resolution_m) return true;  // both ends of the gap checked
    // Advance the front with more clearance (the larger certified step).
    const bool from_lo = clearance_lo >= clearance_hi;
    const double clearance = from_lo ? clearance_lo : clearance_hi;
    // A step of fraction s is certified when factor * s * B < clearance; under one resolution
    // of clearance the step is one resolution, proven by checking its end.
    const double step = std::max(0.999 * clearance / (factor * bound), min_step);
    if (step >= hi - lo) return true;  // certified up to the other, checked, front
    const double t = from_lo ? lo + step : hi - step;
    const Eigen::VectorXd q = space_.interpolate(a, b, t);
    if (!space_.isValid(context, q)) return false;
    space_.toWorldState(q, state);
    const double c = context.clearance(state);
    if (from_lo) {
      lo = t;
      clearance_lo = c;
    } else {
      hi = t;
      clearance_hi = c;
    }
  }
}

}  // namespace intent::planner
