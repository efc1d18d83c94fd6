#pragma once
// The movable object's 6-D C-space (Koga et al. 1994 §3.2, the space of the object path):
// q = (x, y, z, rx, ry, rz), position in metres and orientation as a rotation vector (axis times
// angle, rad) in the world frame. Linear interpolation in these coordinates is a valid motion;
// since the exponential map does not lengthen curves, a vertex at distance r from the object
// origin moves at most |dp| + r |dr| along it, which is the certified displacement bound.

#include "planner/collision/configuration_space.hpp"
#include "planner/common/random.hpp"

namespace intent::planner {

// Immutable object space. Threading: as ConfigurationSpace. Throws std::invalid_argument when
// the world has no object.
class ObjectPoseSpace : public ConfigurationSpace {
 public:
  // position_lower/upper: workspace box (m) for the object origin; rotation bounds are +-pi.
  ObjectPoseSpace(const CollisionWorld& world, WorldState base,
                  const Eigen::Vector3d& position_lower, const Eigen::Vector3d& position_upper);

  // |dp| + r_max |dr|: metres of the farthest object vertex.
  double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  // Same as distance: certified bound on any object point's displacement.
  double displacementBound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const override;
  // One rigid moving body.
  double relativeMotionFactor() const override { return 1.0; }
  // Only the object moves: true when exactly one of a, b is the object.
  bool movesRelatively(BodyId a, BodyId b) const override;
  // Sets the object pose.
  void toWorldState(const Eigen::VectorXd& q, WorldState& state) const override;
  // x, y, z, rx, ry, rz.
  std::string coordinateName(int i) const override;

  // Largest distance (m) from the object origin to its vertices.
  double objectRadius() const { return radius_; }
  // The fixed part of the world state.
  const WorldState& baseState() const { return base_; }

  // Pose of configuration q.
  static Eigen::Isometry3d pose(const Eigen::VectorXd& q);
  // Configuration of a pose (rotation vector with angle in [0, pi]).
  static Eigen::VectorXd configuration(const Eigen::Isometry3d& pose);
  // A rotation vector (angle in [0, pi]) drawn uniformly over SO(3) (Haar measure; Shoemake's
  // uniform unit quaternion), unlike a uniform draw from the rotation-vector box.
  static Eigen::Vector3d uniformRotationVector(Random& random);

 private:
  WorldState base_;
  double radius_ = 0.0;
};

}  // namespace intent::planner
