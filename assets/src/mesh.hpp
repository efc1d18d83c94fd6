#pragma once
// Triangle meshes and the primitive shapes the asset generators build from (boxes,
// cylinders, spheres, swept tubes). Plain values: a Mesh owns its arrays; functions
// return new meshes. Single-threaded use; no global state.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace intent::assets {

// An indexed triangle mesh with per-vertex normals and one material name.
struct Mesh {
  std::vector<Eigen::Vector3d> positions;               // metres, in the asset's frame
  std::vector<Eigen::Vector3d> normals;                 // unit, one per position
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::string material;                                 // key into the asset's material table
};

// Appends `other` to `mesh` (same material assumed).
void append(Mesh& mesh, const Mesh& other);
// Returns `mesh` transformed rigidly by `pose` (normals rotated).
Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& pose);
// Axis-aligned box centred at the origin with the given half extents; flat-shaded, closed.
Mesh makeBox(const Eigen::Vector3d& half_extents, const std::string& material);
// Closed cylinder along +Z from z = 0 to z = height, `segments` around; smooth sides.
Mesh makeCylinder(double radius, double height, int segments, const std::string& material);
// Closed frustum along +Z from radius r0 at z = 0 to r1 at z = height.
Mesh makeFrustum(double r0, double r1, double height, int segments, const std::string& material);
// UV sphere centred at the origin.
Mesh makeSphere(double radius, int segments, int rings, const std::string& material);
// A circular tube of `radius` swept along `path` (parallel-transport frames). Open paths get
// flat end caps, so the result is closed either way.
Mesh makeTube(const std::vector<Eigen::Vector3d>& path, double radius, int sides, bool closed_loop,
              const std::string& material);
// A prism: the closed planar polygon `outline` (counter-clockwise in XY, convex or star-shaped
// around its centroid) extruded along +Z from z0 to z1.
Mesh makePrism(const std::vector<Eigen::Vector2d>& outline, double z0, double z1,
               const std::string& material);
// Axis-aligned bounds of all positions: min and max corners.
std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds(const std::vector<Mesh>& meshes);

// A pose from a translation, and from a translation and a rotation.
inline Eigen::Isometry3d at(const Eigen::Vector3d& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = t;
  return p;
}
inline Eigen::Isometry3d at(const Eigen::Vector3d& t, const Eigen::Matrix3d& r) {
  Eigen::Isometry3d p = at(t);
  p.linear() = r;
  return p;
}

}  // namespace intent::assets
