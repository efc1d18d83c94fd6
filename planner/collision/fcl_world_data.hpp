#pragma once
// Internal to planner/collision: the FCL geometry a CollisionWorld owns. Not a public header.

#include <fcl/fcl.h>

#include <memory>
#include <mutex>
#include <vector>

namespace intent::planner {

// BVHs per body, shared read-only with every CollisionContext.
struct FclWorldData {
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;  // per BodyId
  // fcl::CollisionObject's constructor recomputes the geometry's local AABB (a write); contexts
  // take this lock while they build their objects so concurrent construction is race-free.
  mutable std::mutex construction_mutex;
};

}  // namespace intent::planner
