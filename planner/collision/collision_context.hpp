#pragma once
// Per-thread scratch for collision queries against a const CollisionWorld (the shape of Drake's
// CollisionChecker / CollisionCheckerContext): FCL collision objects carrying the poses, the
// broadphase managers, request/result objects and query counters.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/collision/world_state.hpp"

namespace intent::planner {

// One pair of bodies found in contact.
struct Contact {
  BodyId a = -1;          // first body
  BodyId b = -1;          // second body
  bool too_deep = false;  // an allowed contact, overlapping more than its tolerance
};

// Outcome of a collision query.
struct CollisionReport {
  std::vector<Contact> contacts;  // empty when collision-free

  // True when any forbidden contact was found.
  bool inCollision() const { return !contacts.empty(); }
  // "forearm / table, hand / glasses" (empty when free).
  std::string describe(const CollisionWorld& world) const;
};

// Scratch for queries on one world. Ownership: borrows the world (which must outlive it) and
// shares its geometry. Threading: one context per thread; never shared.
class CollisionContext {
 public:
  // Builds FCL objects and broadphase managers for every body of `world`.
  explicit CollisionContext(const CollisionWorld& world);
  ~CollisionContext();
  CollisionContext(const CollisionContext&) = delete;
  CollisionContext& operator=(const CollisionContext&) = delete;

  // The world queried.
  const CollisionWorld& world() const { return world_; }

  // True when some forbidden pair touches at `state`, or an allowed pair overlaps deeper than
  // its tolerance (stops at the first such contact).
  bool inCollision(const WorldState& state);
  // Every forbidden contact at `state` (for start/goal diagnostics).
  CollisionReport collisionReport(const WorldState& state);
  // Smallest distance (m) between any checked pair at `state` that is not an allowed contact
  // (0 when touching);
  // `limit_m` lets the query stop refining pairs farther apart than that.
  double clearance(const WorldState& state, double limit_m = 1e9);

  // Collision queries run so far (one per inCollision/collisionReport call).
  std::int64_t collisionChecks() const { return collision_checks_; }
  // Distance queries run so far.
  std::int64_t distanceQueries() const { return distance_queries_; }
  // A WorldState buffer that configuration spaces reuse between queries on this thread.
  WorldState& scratchState() { return scratch_state_; }

 private:
  struct Impl;
  // Moves the FCL objects of arms and object to `state` and refreshes the dynamic broadphase.
  void place(const WorldState& state);

  const CollisionWorld& world_;
  std::unique_ptr<Impl> impl_;
  std::int64_t collision_checks_ = 0;
  std::int64_t distance_queries_ = 0;
  WorldState scratch_state_;
};

}  // namespace intent::planner
