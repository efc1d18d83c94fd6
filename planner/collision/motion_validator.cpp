#include "planner/collision/motion_validator.hpp"

#include <cmath>
#include <stdexcept>

namespace intent::planner {

MotionValidator::MotionValidator(const ConfigurationSpace& space, MotionValidatorSettings settings)
    : space_(space), settings_(settings) {
  if (!(settings_.resolution_m > 0.0 && settings_.resolution_m <= 0.005)) {
    throw std::invalid_argument("MotionValidator: resolution_m must be in (0, 0.005] m");
  }
}

bool MotionValidator::checkMotion(CollisionContext& context, const Eigen::VectorXd& a,
                                  const Eigen::VectorXd& b) const {
  if (!space_.isValid(context, b)) return false;
  if (!settings_.use_clearance) return checkSampled(context, a, b);
  WorldState& state = context.scratchState();
  space_.toWorldState(a, state);
  const double clearance_a = context.clearance(state);
  space_.toWorldState(b, state);
  const double clearance_b = context.clearance(state);
  return checkCertified(context, a, clearance_a, b, clearance_b, 0);
}

bool MotionValidator::checkSampled(CollisionContext& context, const Eigen::VectorXd& a,
                                   const Eigen::VectorXd& b) const {
  const double bound = space_.displacementBound(a, b);
  const int segments = std::max(1, static_cast<int>(std::ceil(bound / settings_.resolution_m)));
  if (segments == 1) return true;
  // Interior samples i / segments in coarse-to-fine (bisection) order, so that a collision in the
  // middle of a segment is usually found after a few checks.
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

bool MotionValidator::checkCertified(CollisionContext& context, const Eigen::VectorXd& a,
                                     double clearance_a, const Eigen::VectorXd& b,
                                     double clearance_b, int depth) const {
  // A point at parameter t has moved at most t B from a and (1 - t) B from b, so the piece is free
  // when factor * B < clearance_a + clearance_b; pieces under the resolution are accepted as in
  // sampled mode.
  const double bound = space_.displacementBound(a, b);
  if (space_.relativeMotionFactor() * bound < clearance_a + clearance_b) return true;
  if (bound <= settings_.resolution_m || depth > 40) return true;
  const Eigen::VectorXd mid = space_.interpolate(a, b, 0.5);
  if (!space_.isValid(context, mid)) return false;
  WorldState& state = context.scratchState();
  space_.toWorldState(mid, state);
  const double clearance_mid = context.clearance(state);
  return checkCertified(context, a, clearance_a, mid, clearance_mid, depth + 1) &&
         checkCertified(context, mid, clearance_mid, b, clearance_b, depth + 1);
}

}  // namespace intent::planner
