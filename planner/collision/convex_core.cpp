#include "planner/collision/convex_core.hpp"

#include <algorithm>
#include <cmath>

namespace intent::planner {

std::optional<ConvexPlanes> convexPlanes(const TriangleMesh& mesh, int max_triangles) {
  if (mesh.triangles.empty() || static_cast<int>(mesh.triangles.size()) > max_triangles) {
    return std::nullopt;
  }
  ConvexPlanes shell;
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  shell.centre = 0.5 * (lo + hi);
  for (const auto& v : mesh.vertices) {
    shell.radius_m = std::max(shell.radius_m, (v - shell.centre).norm());
  }
  const double tolerance = 1e-9 * std::max(1.0, (hi - lo).norm());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
    if (n.norm() < 1e-15) continue;  // degenerate
    const Eigen::Vector3d unit = n.normalized();
    const double d = unit.dot(a);
    for (const auto& v : mesh.vertices) {
      if (unit.dot(v) > d + tolerance) return std::nullopt;  // a vertex outside a face: concave
    }
    const bool known = std::any_of(shell.planes.begin(), shell.planes.end(), [&](const auto& p) {
      return p.template head<3>().dot(unit) > 1 - 1e-12 && std::abs(p[3] - d) <= tolerance;
    });
    if (!known) shell.planes.emplace_back(unit.x(), unit.y(), unit.z(), d);
  }
  if (shell.planes.size() < 4) return std::nullopt;  // not a closed solid
  return shell;
}

bool reachesDeeperThan(const ConvexPlanes& shell, const Eigen::Isometry3d& world_from_shell,
                       const TriangleMesh& other, const Eigen::Isometry3d& world_from_other,
                       double depth_m) {
  // Work in the other mesh's frame: move the shell's planes there, shifted inward by depth_m.
  const Eigen::Isometry3d other_from_shell = world_from_other.inverse() * world_from_shell;
  const Eigen::Matrix3d r = other_from_shell.linear();
  const Eigen::Vector3d t = other_from_shell.translation();
  std::vector<Eigen::Vector4d> core;
  core.reserve(shell.planes.size());
  for (const auto& p : shell.planes) {
    const Eigen::Vector3d n = r * p.head<3>();
    core.emplace_back(n.x(), n.y(), n.z(), p[3] + n.dot(t) - depth_m);
  }
  const Eigen::Vector3d centre = other_from_shell * shell.centre;
  const double reach = std::max(0.0, shell.radius_m - depth_m);
  std::vector<Eigen::Vector3d> polygon, clipped;
  for (const auto& tri : other.triangles) {
    const Eigen::Vector3d& a = other.vertices[tri[0]];
    const Eigen::Vector3d& b = other.vertices[tri[1]];
    const Eigen::Vector3d& c = other.vertices[tri[2]];
    // Bounding-sphere rejection: the triangle's box misses the core's sphere.
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    if ((centre.cwiseMax(lo).cwiseMin(hi) - centre).norm() > reach) continue;
    // Sutherland-Hodgman: clip the triangle by every core half-space n . x < d.
    polygon = {a, b, c};
    for (const auto& p : core) {
      clipped.clear();
      const Eigen::Vector3d n = p.head<3>();
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Eigen::Vector3d& u = polygon[i];
        const Eigen::Vector3d& v = polygon[(i + 1) % polygon.size()];
        const double su = n.dot(u) - p[3], sv = n.dot(v) - p[3];
        if (su < 0) clipped.push_back(u);
        if ((su < 0) != (sv < 0)) clipped.push_back(u + (su / (su - sv)) * (v - u));
      }
      polygon.swap(clipped);
      if (polygon.empty()) break;
    }
    if (!polygon.empty()) return true;
  }
  return false;
}

}  // namespace intent::planner
