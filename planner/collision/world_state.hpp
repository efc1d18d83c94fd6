#pragma once
// The mutable part of a collision query: where every arm and the object are, and which contacts
// the task allows at this moment (Koga et al. 1994 §3.1: the object may touch its support while
// it rests and the grasping end-effectors while it is held; nothing else may touch). An allowed
// contact means "may touch", never "may pass through": the two bodies may interpenetrate by at
// most max_penetration_m (docs/planning.md "Allowed contacts"). The contacts allowed change along
// a plan (resting, held by A, held by A and B, resting again), so they travel with every query.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "planner/collision/collision_world.hpp"

namespace intent::planner {

// Default penetration a touching contact may have (m): a resting object on its support, a
// contact pad on the object it holds (the grasp sets place pads within 1 mm of the surface).
inline constexpr double kContactPenetrationM = 0.001;

// One pair of bodies that may touch. A value type; `{a, b}` gives the defaults.
// Penetration is measured (CollisionContext) as follows:
// - separation non-zero: translating `a` by max_penetration_m along `separation` (a unit world
//   direction) must separate the pair (a resting object lifted off its support);
// - otherwise, for each convex body of the pair: no point of the other body lies deeper than
//   max_penetration_m inside it (a finger capsule, a palm box, a box support);
// - neither convex: as the first rule with separation = world +z.
struct AllowedContact {
  BodyId a = -1;                                         // first body (the one lifted)
  BodyId b = -1;                                         // second body
  double max_penetration_m = kContactPenetrationM;       // deepest allowed overlap (m)
  Eigen::Vector3d separation = Eigen::Vector3d::Zero();  // world direction a leaves b by
};

// Contacts allowed for one query on top of the world's static pair filter. A value type.
struct AllowedContacts {
  std::vector<AllowedContact> pairs;  // unordered pairs that may touch (each with its tolerance)

  // True when a/b may touch.
  bool allows(BodyId a, BodyId b) const { return find(a, b) != nullptr; }
  // The contact rule of a/b, or nullptr when they may not touch.
  const AllowedContact* find(BodyId a, BodyId b) const {
    for (const AllowedContact& c : pairs) {
      if ((c.a == a && c.b == b) || (c.a == b && c.b == a)) return &c;
    }
    return nullptr;
  }
  // These contacts and those of `other` (a later rule for the same pair replaces nothing: the
  // first listed wins in find()).
  AllowedContacts operator+(const AllowedContacts& other) const {
    AllowedContacts sum = *this;
    sum.pairs.insert(sum.pairs.end(), other.pairs.begin(), other.pairs.end());
    return sum;
  }

  // The object resting on `support`: it may touch it, sunk at most max_penetration_m, measured
  // along `up` (the support's top normal; world +z).
  static AllowedContacts objectRestingOn(const CollisionWorld& world, BodyId support,
                                         double max_penetration_m = kContactPenetrationM,
                                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ()) {
    return AllowedContacts{{{world.objectBody(), support, max_penetration_m, up}}};
  }
  // The object held by these end-effector (hand, finger, gripper) bodies: only they may touch
  // it, each at most max_penetration_m deep (measured by the convex core of the body).
  static AllowedContacts objectHeldBy(const CollisionWorld& world,
                                      const std::vector<BodyId>& grasping_bodies,
                                      double max_penetration_m = kContactPenetrationM) {
    AllowedContacts allowed;
    for (BodyId b : grasping_bodies) {
      allowed.pairs.push_back({world.objectBody(), b, max_penetration_m});
    }
    return allowed;
  }
  // The object held by the bodies on `contact_links` (tree link indices) of arm `arm`
  // (ActorModel::contact_links: palm and phalanges, gripper fingers).
  static AllowedContacts objectHeldByLinks(const CollisionWorld& world, int arm,
                                           const std::vector<int>& contact_links,
                                           double max_penetration_m = kContactPenetrationM) {
    std::vector<BodyId> bodies;
    for (BodyId id : world.arm(arm).bodies) {
      for (int link : contact_links) {
        if (world.body(id).link == link) bodies.push_back(id);
      }
    }
    return objectHeldBy(world, bodies, max_penetration_m);
  }
};

// Configuration of every movable body. arm_q[i] has arm(i).tree->dof() entries.
struct WorldState {
  std::vector<Eigen::VectorXd> arm_q;                                   // per arm joint values
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();  // object pose
  AllowedContacts allowed;                                              // contacts allowed now
};

}  // namespace intent::planner
