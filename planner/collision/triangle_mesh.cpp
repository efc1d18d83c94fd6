#include "planner/collision/triangle_mesh.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace intent::planner {

TriangleMesh makeBoxMesh(std::string name, const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  mesh.name = std::move(name);
  const Eigen::Vector3d h = 0.5 * size;
  // Vertex i has coordinate signs from its bits: bit 0 -> x, bit 1 -> y, bit 2 -> z.
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.emplace_back(f[0], f[1], f[2]);
    mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return mesh;
}

TriangleMesh makeCapsuleMesh(std::string name, double radius_m, double length_m, int sides) {
  if (sides < 3 || radius_m <= 0.0 || length_m < 0.0) {
    throw std::invalid_argument("makeCapsuleMesh(" + name + "): need sides >= 3, radius > 0");
  }
  TriangleMesh mesh;
  mesh.name = std::move(name);
  // Two rings (z = 0 and z = length) plus the two cap apices.
  for (int ring = 0; ring < 2; ++ring) {
    for (int i = 0; i < sides; ++i) {
      const double a = 2.0 * std::numbers::pi * i / sides;
      mesh.vertices.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), ring * length_m);
    }
  }
  const int bottom = 2 * sides, top = 2 * sides + 1;
  mesh.vertices.emplace_back(0.0, 0.0, -radius_m);
  mesh.vertices.emplace_back(0.0, 0.0, length_m + radius_m);
  for (int i = 0; i < sides; ++i) {
    const int j = (i + 1) % sides;
    mesh.triangles.emplace_back(i, j, sides + j);
    mesh.triangles.emplace_back(i, sides + j, sides + i);
    mesh.triangles.emplace_back(bottom, j, i);
    mesh.triangles.emplace_back(top, sides + i, sides + j);
  }
  return mesh;
}

double boundingRadius(const TriangleMesh& mesh) {
  double r = 0.0;
  for (const auto& v : mesh.vertices) r = std::max(r, v.norm());
  return r;
}

void validateMesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty())
    throw std::invalid_argument("mesh '" + mesh.name + "' has no triangles");
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) {
        throw std::invalid_argument("mesh '" + mesh.name + "' has a triangle index out of range");
      }
    }
  }
}

}  // namespace intent::planner
