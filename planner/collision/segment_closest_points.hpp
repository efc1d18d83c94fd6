#pragma once
// The closest points of two line segments (Ericson, Real-Time Collision Detection, 5.1.9):
// capsule distances in the grasp generator, the grasp contact check and the rig's capsule fit.

#include <Eigen/Core>

#include <algorithm>
#include <utility>

namespace intent::planner {

// The points of segments p1q1 and p2q2 nearest each other (first on p1q1, second on p2q2).
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> closestPointsOnSegments(
    const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
    const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-18 && e <= 1e-18) return {p1, p2};
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p1 + s * d1, p2 + t * d2};
}

// Their distance.
inline double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                              const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const auto [a, b] = closestPointsOnSegments(p1, q1, p2, q2);
  return (a - b).norm();
}

}  // namespace intent::planner
