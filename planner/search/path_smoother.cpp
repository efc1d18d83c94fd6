#include "planner/search/path_smoother.hpp"

#include <algorithm>

#include "planner/common/random.hpp"

namespace intent::planner {
namespace {

// Cumulative arc length at each waypoint.
std::vector<double> arcLengths(const ConfigurationSpace& space,
                               const std::vector<Eigen::VectorXd>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    s[i] = s[i - 1] + space.distance(path[i - 1], path[i]);
  return s;
}

}  // namespace

std::vector<Eigen::VectorXd> PathSmoother::smooth(const MotionValidator& validator,
                                                  CollisionContext& context,
                                                  std::vector<Eigen::VectorXd> path,
                                                  std::uint64_t seed) const {
  const ConfigurationSpace& space = validator.space();
  const TerminationClock clock({.time_limit_s = settings_.time_limit_s, .max_iterations = 0});
  auto out_of_time = [&] {
    return settings_.time_limit_s > 0 && clock.elapsedSeconds() >= settings_.time_limit_s;
  };
  // (1) Greedy visibility pass: from waypoint i, try the last waypoint, then ones halfway closer.
  if (path.size() > 2) {
    std::vector<Eigen::VectorXd> reduced{path.front()};
    std::size_t i = 0;
    while (i + 1 < path.size()) {
      std::size_t next = i + 1;
      for (std::size_t gap = path.size() - 1 - i; gap > 1 && !out_of_time(); gap /= 2) {
        if (validator.checkMotion(context, path[i], path[i + gap])) {
          next = i + gap;
          break;
        }
      }
      reduced.push_back(path[next]);
      i = next;
    }
    path = std::move(reduced);
  }
  // (2) Random shortcuts between two points on different segments.
  Random rng(seed);
  for (int attempt = 0; attempt < settings_.random_shortcuts && path.size() > 2; ++attempt) {
    if (out_of_time()) break;
    const std::vector<double> s = arcLengths(space, path);
    if (s.back() <= 0) break;
    double s1 = rng.uniform(0, s.back()), s2 = rng.uniform(0, s.back());
    if (s1 > s2) std::swap(s1, s2);
    const auto seg = [&](double v) {
      const auto it = std::upper_bound(s.begin(), s.end(), v);
      return std::min<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin(), 1) - 1,
                                   path.size() - 2);
    };
    const std::size_t i = seg(s1), j = seg(s2);
    if (i == j) continue;
    auto point = [&](std::size_t k, double v) {
      const double len = s[k + 1] - s[k];
      return space.interpolate(path[k], path[k + 1], len > 0 ? (v - s[k]) / len : 0.0);
    };
    const Eigen::VectorXd a = point(i, s1), b = point(j, s2);
    // The new waypoints lie on checked segments but between samples: check them, then the
    // shortcut. The two short pieces that join them to the remaining waypoints (path[i] -> a,
    // b -> path[j + 1]) lie on segments already proven: every point of a proven segment is
    // within one resolution of a checked sample, and so is every point of a piece of it. So
    // they are not checked again (the manipulation planner re-validates every smoothed
    // segment anyway).
    if (!space.isValid(context, a) || !space.isValid(context, b)) continue;
    const double old_length = s2 - s1;
    const double new_length = space.distance(a, b);
    if (new_length >= old_length - 1e-9) continue;
    if (!validator.checkMotion(context, a, b)) continue;
    std::vector<Eigen::VectorXd> next(path.begin(), path.begin() + i + 1);
    if (space.distance(path[i], a) > 1e-12) next.push_back(a);
    if (space.distance(b, path[j + 1]) > 1e-12) next.push_back(b);
    next.insert(next.end(), path.begin() + j + 1, path.end());
    path = std::move(next);
  }
  return path;
}

}  // namespace intent::planner
