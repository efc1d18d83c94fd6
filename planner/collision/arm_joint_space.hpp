#pragma once
// The joint space of one or more arms moving together (transit and transfer motions, Koga et
// al. 1994 §3.2 and §5): coordinates are the concatenated joint values of the moving arms, bounds
// are their joint limits, every other body stays where the base state puts it. An arm may carry
// the object rigidly (a transfer motion); the carried object then counts in the displacement bound.

#include <optional>
#include <utility>
#include <vector>

#include "planner/collision/configuration_space.hpp"

namespace intent::planner {

// The object held rigidly by one link of a moving arm.
struct HeldObject {
  int arm = 0;                                                         // world arm index
  int link = 0;                                                        // tree link index
  Eigen::Isometry3d link_from_object = Eigen::Isometry3d::Identity();  // grasp transform
};

// Immutable joint space of the arms `arms` (world arm indices, in coordinate order).
// Threading: as ConfigurationSpace. Throws std::invalid_argument for unknown arms or a base
// state of the wrong shape.
class ArmJointSpace : public ConfigurationSpace {
 public:
  // base: configuration of every body (the moving arms' entries are overwritten by q).
  ArmJointSpace(const CollisionWorld& world, std::vector<int> arms, WorldState base,
                std::optional<HeldObject> held = std::nullopt);

  // Euclidean joint distance (rad).
  double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  // max over moving arms of sum_i r_i |b_i - a_i| (REFERENCE §5).
  double displacementBound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  // Links of an arm move relative to each other: factor 2.
  double relativeMotionFactor() const override { return 2.0; }
  // Bodies move together when both are fixed (static, or on an arm that does not move) or on
  // one link of a moving arm; the held object moves with its holding link.
  bool movesRelatively(BodyId a, BodyId b) const override;
  // Copies q into the moving arms' joints (and carries the held object).
  void toWorldState(const Eigen::VectorXd& q, WorldState& state) const override;
  // "<arm>.<joint name>".
  std::string coordinateName(int i) const override;

  // The moving arms.
  const std::vector<int>& arms() const { return arms_; }
  // Certified radius per coordinate (m per rad; 1 for prismatic joints).
  const Eigen::VectorXd& displacementRadii() const { return radius_; }
  // The fixed part of the world state.
  const WorldState& baseState() const { return base_; }

 private:
  std::vector<int> arms_;
  std::vector<int> offset_;  // first coordinate of each moving arm
  WorldState base_;
  std::optional<HeldObject> held_;
  Eigen::VectorXd radius_;

  // (arm, link) a body moves with; (-1, -1) when it does not move in this space.
  std::pair<int, int> carrier(BodyId id) const;
};

}  // namespace intent::planner
