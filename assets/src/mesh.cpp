#include "assets/src/mesh.hpp"

#include <cmath>
#include <numbers>

namespace intent::assets {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// Adds one flat quad (a, b, c, d counter-clockwise from outside) with its own vertices.
void addFlatQuad(Mesh& m, const Vector3d& a, const Vector3d& b, const Vector3d& c,
                 const Vector3d& d) {
  const Vector3d n = (b - a).cross(c - a).normalized();
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const Vector3d* p : {&a, &b, &c, &d}) {
    m.positions.push_back(*p);
    m.normals.push_back(n);
  }
  m.triangles.push_back({base, base + 1, base + 2});
  m.triangles.push_back({base, base + 2, base + 3});
}

// Adds a flat polygon fan around its centroid; `ring` is ordered counter-clockwise about `normal`.
void addCap(Mesh& m, const std::vector<Vector3d>& ring, const Vector3d& normal) {
  Vector3d centre = Vector3d::Zero();
  for (const auto& p : ring) centre += p;
  centre /= static_cast<double>(ring.size());
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(centre);
  m.normals.push_back(normal);
  for (const auto& p : ring) {
    m.positions.push_back(p);
    m.normals.push_back(normal);
  }
  const auto n = static_cast<std::uint32_t>(ring.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    m.triangles.push_back({base, base + 1 + i, base + 1 + (i + 1) % n});
  }
}

}  // namespace

void append(Mesh& mesh, const Mesh& other) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
  mesh.normals.insert(mesh.normals.end(), other.normals.begin(), other.normals.end());
  for (const auto& t : other.triangles)
    mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& pose) {
  Mesh out = mesh;
  for (auto& p : out.positions) p = pose * p;
  for (auto& n : out.normals) n = (pose.linear() * n).normalized();
  return out;
}

Mesh makeBox(const Vector3d& h, const std::string& material) {
  Mesh m;
  m.material = material;
  const double x = h.x(), y = h.y(), z = h.z();
  addFlatQuad(m, {x, -y, -z}, {x, y, -z}, {x, y, z}, {x, -y, z});      // +X
  addFlatQuad(m, {-x, y, -z}, {-x, -y, -z}, {-x, -y, z}, {-x, y, z});  // -X
  addFlatQuad(m, {x, y, -z}, {-x, y, -z}, {-x, y, z}, {x, y, z});      // +Y
  addFlatQuad(m, {-x, -y, -z}, {x, -y, -z}, {x, -y, z}, {-x, -y, z});  // -Y
  addFlatQuad(m, {-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z});      // +Z
  addFlatQuad(m, {-x, y, -z}, {x, y, -z}, {x, -y, -z}, {-x, -y, -z});  // -Z
  return m;
}

Mesh makeFrustum(double r0, double r1, double height, int segments, const std::string& material) {
  Mesh m;
  m.material = material;
  // Side: a smooth band; the normal tilts with the slope (r0 - r1) / height.
  const double slope = std::atan2(r0 - r1, height);
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * kPi * i / segments;
    const Vector3d radial(std::cos(a), std::sin(a), 0.0);
    const Vector3d n =
        (std::cos(slope) * radial + std::sin(slope) * Vector3d::UnitZ()).normalized();
    m.positions.push_back(r0 * radial);
    m.normals.push_back(n);
    m.positions.push_back(r1 * radial + Vector3d(0, 0, height));
    m.normals.push_back(n);
  }
  const auto s = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < s; ++i) {
    const std::uint32_t j = (i + 1) % s;
    const std::uint32_t a0 = base + 2 * i, a1 = base + 2 * i + 1, b0 = base + 2 * j,
                        b1 = base + 2 * j + 1;
    m.triangles.push_back({a0, b0, b1});
    m.triangles.push_back({a0, b1, a1});
  }
  std::vector<Vector3d> bottom, top;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * kPi * i / segments;
    top.emplace_back(r1 * std::cos(a), r1 * std::sin(a), height);
    const double b = -2.0 * kPi * i / segments;
    bottom.emplace_back(r0 * std::cos(b), r0 * std::sin(b), 0.0);
  }
  addCap(m, top, Vector3d::UnitZ());
  addCap(m, bottom, -Vector3d::UnitZ());
  return m;
}

Mesh makeCylinder(double radius, double height, int segments, const std::string& material) {
  return makeFrustum(radius, radius, height, segments, material);
}

Mesh makeSphere(double radius, int segments, int rings, const std::string& material) {
  Mesh m;
  m.material = material;
  for (int r = 0; r <= rings; ++r) {
    const double phi = kPi * r / rings;  // from +Z down
    for (int s = 0; s < segments; ++s) {
      const double th = 2.0 * kPi * s / segments;
      const Vector3d n(std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi));
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
    }
  }
  const auto S = static_cast<std::uint32_t>(segments);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
    for (std::uint32_t s = 0; s < S; ++s) {
      const std::uint32_t a = r * S + s, b = r * S + (s + 1) % S;
      const std::uint32_t c = (r + 1) * S + s, d = (r + 1) * S + (s + 1) % S;
      if (r > 0) m.triangles.push_back({a, c, b});
      if (r + 1 < static_cast<std::uint32_t>(rings)) m.triangles.push_back({b, c, d});
    }
  }
  // The pole rows are degenerate rings of coincident points; they still close the surface.
  return m;
}

Mesh makeTube(const std::vector<Vector3d>& path, double radius, int sides, bool closed_loop,
              const std::string& material) {
  Mesh m;
  m.material = material;
  const std::size_t n = path.size();
  auto tangentAt = [&](std::size_t i) -> Vector3d {
    if (closed_loop) return (path[(i + 1) % n] - path[(i + n - 1) % n]).normalized();
    if (i == 0) return (path[1] - path[0]).normalized();
    if (i + 1 == n) return (path[n - 1] - path[n - 2]).normalized();
    return (path[i + 1] - path[i - 1]).normalized();
  };
  // Parallel transport of a normal along the path.
  Vector3d t0 = tangentAt(0);
  Vector3d normal = t0.unitOrthogonal();
  std::vector<Vector3d> normals_along(n), binormals_along(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d t = tangentAt(i);
    normal = (normal - normal.dot(t) * t).normalized();
    normals_along[i] = normal;
    binormals_along[i] = t.cross(normal);
  }
  if (closed_loop) {
    // Spread the holonomy twist evenly so the loop closes without a seam.
    const Vector3d t = tangentAt(0);
    Vector3d end = (normals_along[n - 1] - normals_along[n - 1].dot(t) * t).normalized();
    const double twist = std::atan2(end.cross(normals_along[0]).dot(t), end.dot(normals_along[0]));
    for (std::size_t i = 0; i < n; ++i) {
      const Vector3d ti = tangentAt(i);
      const double a = twist * static_cast<double>(i) / static_cast<double>(n);
      const Eigen::AngleAxisd rot(a, ti);
      normals_along[i] = rot * normals_along[i];
      binormals_along[i] = ti.cross(normals_along[i]);
    }
  }
  std::vector<std::vector<Vector3d>> rings(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int s = 0; s < sides; ++s) {
      const double a = 2.0 * kPi * s / sides;
      const Vector3d dir = std::cos(a) * normals_along[i] + std::sin(a) * binormals_along[i];
      m.positions.push_back(path[i] + radius * dir);
      m.normals.push_back(dir);
      rings[i].push_back(path[i] + radius * dir);
    }
  }
  const auto S = static_cast<std::uint32_t>(sides);
  const std::size_t segs = closed_loop ? n : n - 1;
  for (std::size_t i = 0; i < segs; ++i) {
    const auto r0 = static_cast<std::uint32_t>(i) * S;
    const auto r1 = static_cast<std::uint32_t>((i + 1) % n) * S;
    for (std::uint32_t s = 0; s < S; ++s) {
      const std::uint32_t s1 = (s + 1) % S;
      m.triangles.push_back({r0 + s, r0 + s1, r1 + s1});
      m.triangles.push_back({r0 + s, r1 + s1, r1 + s});
    }
  }
  if (!closed_loop) {
    // The ring is counter-clockwise about +tangent; the end cap keeps that order, the start
    // reverses.
    std::vector<Vector3d> start(rings[0].rbegin(), rings[0].rend());
    addCap(m, start, -tangentAt(0));
    addCap(m, rings[n - 1], tangentAt(n - 1));
  }
  return m;
}

Mesh makePrism(const std::vector<Vector2d>& outline, double z0, double z1,
               const std::string& material) {
  Mesh m;
  m.material = material;
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& a = outline[i];
    const Vector2d& b = outline[(i + 1) % n];
    addFlatQuad(m, {a.x(), a.y(), z0}, {b.x(), b.y(), z0}, {b.x(), b.y(), z1}, {a.x(), a.y(), z1});
  }
  std::vector<Vector3d> top, bottom;
  for (std::size_t i = 0; i < n; ++i) top.emplace_back(outline[i].x(), outline[i].y(), z1);
  for (std::size_t i = n; i-- > 0;) bottom.emplace_back(outline[i].x(), outline[i].y(), z0);
  addCap(m, top, Vector3d::UnitZ());
  addCap(m, bottom, -Vector3d::UnitZ());
  return m;
}

std::pair<Vector3d, Vector3d> bounds(const std::vector<Mesh>& meshes) {
  Vector3d lo = Vector3d::Constant(1e30), hi = Vector3d::Constant(-1e30);
  for (const auto& m : meshes) {
    for (const auto& p : m.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  return {lo, hi};
}

}  // namespace intent::assets
