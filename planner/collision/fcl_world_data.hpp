#pragma once
// Internal to planner/collision: the FCL geometry a CollisionWorld owns. Not a public header.

#include <fcl/fcl.h>

#include <memory>
#include <shared_mutex>
#include <vector>

namespace intent::planner {

// BVHs per body, shared read-only with every CollisionContext.
struct FclWorldData {
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;  // per BodyId
  // fcl::CollisionObject's constructor recomputes the geometry's local AABB in place
  // (BVHModel::computeLocalAABB zeroes aabb_radius, then grows it vertex by vertex), while every
  // query reads it (CollisionObject::computeAABB, the broadphase). So a context building its
  // objects takes this lock exclusively and a context querying holds it shared: a query in one
  // thread never sees the half-recomputed radius of a context being built in another (which
  // made ContextsPerThreadShareOneWorld miss collisions, about once in a few hundred runs under
  // load). Queries never wait for each other.
  mutable std::shared_mutex geometry_mutex;
};

}  // namespace intent::planner
