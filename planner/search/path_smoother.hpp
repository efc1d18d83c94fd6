#pragma once
// Shortcut smoothing (Koga et al. 1994 §5: "attempting to shorten the path by interpolating
// between its points"), apart from the planners (OMPL's PathSimplifier split). Every segment the
// smoother creates is re-validated with the problem's MotionValidator, including the new
// waypoints it interpolates (ompl#746: simplified paths that skipped this were invalid).

#include <cstdint>
#include <vector>

#include "planner/search/path_planner.hpp"

namespace intent::planner {

// Parameters of shortcut smoothing.
struct PathSmootherSettings {
  int random_shortcuts = 100;  // attempts to join two random points of the path
  double time_limit_s = 0.0;   // stop early after this long (0: none; a limit costs determinism)
};

// Shortens paths by (1) greedily jumping from each waypoint to the farthest later waypoint it can
// see and (2) random shortcuts between points interpolated along the path. Immutable; thread-safe.
class PathSmoother {
 public:
  // Settings as above.
  explicit PathSmoother(PathSmootherSettings settings = {}) : settings_(settings) {}
  // A path with the same end points, never longer, every segment valid under `validator`.
  // The input path must itself be valid. Deterministic given `seed`.
  std::vector<Eigen::VectorXd> smooth(const MotionValidator& validator, CollisionContext& context,
                                      std::vector<Eigen::VectorXd> path, std::uint64_t seed) const;

 private:
  PathSmootherSettings settings_;
};

}  // namespace intent::planner
