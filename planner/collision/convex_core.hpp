#pragma once
// How deep one body reaches into a convex body: the convex body's face planes, shifted inward by
// a depth, bound its core (the points farther than that depth from its surface: for a convex
// polytope the distance to the boundary is the smallest distance to a face plane). A triangle of
// the other body that keeps a piece after clipping by every shifted plane reaches deeper than
// that depth. This is the penetration measure of allowed contacts (world_state.hpp): FCL 0.7's
// mesh-mesh contact depths are per triangle pair and were measured here to miss deep overlaps
// of finely tessellated meshes (docs/planning.md "Allowed contacts").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "planner/collision/triangle_mesh.hpp"

namespace intent::planner {

// The face planes of a convex mesh in its own frame. A value type.
struct ConvexPlanes {
  std::vector<Eigen::Vector4d> planes;               // (n, d), |n| = 1: inside is n . x <= d
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // centre of the vertices' bounding box
  double radius_m = 0.0;                             // farthest vertex from `centre`
};

// The face planes of `mesh` when it is convex (every vertex on the inner side of every face
// plane, within 1e-9 of the mesh size) and has at most `max_triangles` triangles; otherwise
// std::nullopt. Degenerate triangles are ignored, coincident planes kept once.
std::optional<ConvexPlanes> convexPlanes(const TriangleMesh& mesh, int max_triangles = 4096);

// True when some point of `other` (a closed surface mesh, placed at world_from_other) lies more
// than depth_m inside the convex body `shell` (placed at world_from_shell). Only surface points
// are tested: `other` wholly containing the shell's core is not detected (as with FCL's own
// surface-based mesh collision; a path reaching that state crosses detected states first).
bool reachesDeeperThan(const ConvexPlanes& shell, const Eigen::Isometry3d& world_from_shell,
                       const TriangleMesh& other, const Eigen::Isometry3d& world_from_other,
                       double depth_m);

}  // namespace intent::planner
