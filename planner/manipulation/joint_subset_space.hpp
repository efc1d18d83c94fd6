#pragma once
// A configuration space over some variables of some mechanisms of a CollisionWorld (the arm and
// finger joints of the arms that move in a transit, Koga et al. 1994 §3.2, and the swivel chair
// when it turns), every other variable and the object fixed where the base state puts them.
// Certified displacement bound as ArmJointSpace's (REFERENCE §5): per mechanism the sum over its
// moving variables of r_i |dq_i|, the largest over mechanisms.

#include <string>
#include <vector>

#include "planner/collision/configuration_space.hpp"

namespace intent::planner {

// One coordinate: variable `variable` of world arm (mechanism) `arm`.
struct JointRef {
  int arm = 0;       // world arm index
  int variable = 0;  // variable index in that arm's tree
};

// Immutable subset space. Ownership: borrows the world. Threading: as ConfigurationSpace.
// Throws std::invalid_argument for unknown arms or variables, or a base state of the wrong shape.
class JointSubsetSpace : public ConfigurationSpace {
 public:
  JointSubsetSpace(const CollisionWorld& world, std::vector<JointRef> coordinates, WorldState base);

  // Euclidean joint distance (rad).
  double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  // max over mechanisms of sum_i r_i |b_i - a_i|.
  double displacementBound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  // Links move relative to each other: factor 2.
  double relativeMotionFactor() const override { return 2.0; }
  // Writes q into the base state.
  void toWorldState(const Eigen::VectorXd& q, WorldState& state) const override;
  // "<arm>.<joint name>".
  std::string coordinateName(int i) const override;

  // The coordinates.
  const std::vector<JointRef>& coordinates() const { return coordinates_; }
  // Coordinates of a full world state.
  Eigen::VectorXd project(const WorldState& state) const;
  // The fixed part of the world state.
  const WorldState& baseState() const { return base_; }

 private:
  std::vector<JointRef> coordinates_;
  WorldState base_;
};

}  // namespace intent::planner
