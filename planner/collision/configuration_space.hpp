#pragma once
// A configuration space over a CollisionWorld: the coordinates a planner moves in, their bounds
// (joint limits count as obstacles), a metric, linear interpolation, the state validity check and
// a certified bound on how far any point of a moving body travels between two configurations
// (REFERENCE §5). Subclasses: ArmJointSpace (transit/transfer motions of arms) and
// ObjectPoseSpace (the object's 6-D C-space, Koga et al. 1994 §3.2).

#include <Eigen/Core>
#include <string>

#include "planner/collision/collision_context.hpp"
#include "planner/common/status.hpp"

namespace intent::planner {

// Abstract, immutable space. Ownership: borrows the world (which must outlive it).
// Threading: const methods are thread-safe; each thread passes its own CollisionContext.
class ConfigurationSpace {
 public:
  virtual ~ConfigurationSpace() = default;

  // The world the space is checked against.
  const CollisionWorld& world() const { return world_; }
  // Number of coordinates.
  int dimension() const { return static_cast<int>(lower_.size()); }
  // Lower bound per coordinate (joint limits, workspace box, rotation-vector range).
  const Eigen::VectorXd& lowerBounds() const { return lower_; }
  // Upper bound per coordinate.
  const Eigen::VectorXd& upperBounds() const { return upper_; }
  // True when every coordinate lies within its bounds.
  bool withinBounds(const Eigen::VectorXd& q) const;

  // Planner metric between configurations (symmetric, triangle inequality holds).
  virtual double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const = 0;
  // Certified upper bound (m) on the displacement of any point of any moving body along the
  // straight segment a -> b (linear interpolation in coordinates).
  virtual double displacementBound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const = 0;
  // Relative displacement of two moving bodies is bounded by this factor times
  // displacementBound (1 with a single rigid moving body, 2 with articulated ones).
  virtual double relativeMotionFactor() const = 0;
  // False when bodies a and b keep their relative pose along every motion of this space (both
  // fixed, or both carried by one rigid part). Motion validation must sample allowed contacts
  // whose bodies move relative to each other; the default, true, is always safe.
  virtual bool movesRelatively(BodyId a, BodyId b) const;
  // Writes configuration q into a full world state (the space keeps the rest fixed).
  virtual void toWorldState(const Eigen::VectorXd& q, WorldState& state) const = 0;
  // A full world state at q.
  WorldState worldState(const Eigen::VectorXd& q) const;
  // Name of coordinate i ("shoulder_yaw", "x", "rot_z"), for messages.
  virtual std::string coordinateName(int i) const = 0;

  // Linear interpolation a + t (b - a).
  Eigen::VectorXd interpolate(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t) const {
    return a + t * (b - a);
  }
  // State validity: within bounds and no forbidden contact.
  bool isValid(CollisionContext& context, const Eigen::VectorXd& q) const;
  // Success when q is valid; else `code` with a message naming the bounds or bodies violated
  // (e.g. "goal configuration in collision: forearm / table").
  Status explain(CollisionContext& context, const Eigen::VectorXd& q, StatusCode code,
                 const std::string& what) const;

 protected:
  ConfigurationSpace(const CollisionWorld& world, Eigen::VectorXd lower, Eigen::VectorXd upper);

 private:
  const CollisionWorld& world_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace intent::planner
