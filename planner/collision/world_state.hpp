#pragma once
// The mutable part of a collision query: where every arm and the object are, and which contacts
// the task allows at this moment (Koga et al. 1994 §3.1: the object may touch its support while
// it rests and the grasping end-effectors while it is held; nothing else may touch).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "planner/collision/collision_world.hpp"

namespace intent::planner {

// Contacts allowed for one query on top of the world's static pair filter. A value type.
struct AllowedContacts {
  std::vector<std::pair<BodyId, BodyId>> pairs;  // unordered pairs that may touch

  // True when a/b may touch.
  bool allows(BodyId a, BodyId b) const {
    for (const auto& [x, y] : pairs) {
      if ((x == a && y == b) || (x == b && y == a)) return true;
    }
    return false;
  }
  // The object resting on `support`: object / support may touch.
  static AllowedContacts objectRestingOn(const CollisionWorld& world, BodyId support) {
    return AllowedContacts{{{world.objectBody(), support}}};
  }
  // The object held by these end-effector (hand, finger, gripper) bodies.
  static AllowedContacts objectHeldBy(const CollisionWorld& world,
                                      const std::vector<BodyId>& grasping_bodies) {
    AllowedContacts allowed;
    for (BodyId b : grasping_bodies) allowed.pairs.emplace_back(world.objectBody(), b);
    return allowed;
  }
};

// Configuration of every movable body. arm_q[i] has arm(i).tree->dof() entries.
struct WorldState {
  std::vector<Eigen::VectorXd> arm_q;                                   // per arm joint values
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();  // object pose
  AllowedContacts allowed;                                              // contacts allowed now
};

}  // namespace intent::planner
