#pragma once
// Plain triangle-mesh geometry, the input of the collision world. app/ builds these from
// assimp meshes; tests and benchmarks build boxes and capsules with the helpers below.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace intent::planner {

// A named triangle mesh in its own frame, metres. A value type: copy freely.
struct TriangleMesh {
  std::string name;                        // body name used in reports ("table", "forearm")
  std::vector<Eigen::Vector3d> vertices;   // vertex positions (m), mesh frame
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from outside
};

// An axis-aligned box of full extents `size` (m) centred on the mesh origin (12 triangles).
TriangleMesh makeBoxMesh(std::string name, const Eigen::Vector3d& size);

// A closed capsule-like convex hull around the segment from the origin to (0, 0, length_m):
// a `sides`-gon prism of circumradius radius_m with pyramid caps of height radius_m.
TriangleMesh makeCapsuleMesh(std::string name, double radius_m, double length_m, int sides = 8);

// The largest distance (m) from the mesh origin to any vertex (0 for an empty mesh).
double boundingRadius(const TriangleMesh& mesh);

// Throws std::invalid_argument naming the mesh when an index is out of range or it has no
// triangles.
void validateMesh(const TriangleMesh& mesh);

}  // namespace intent::planner
