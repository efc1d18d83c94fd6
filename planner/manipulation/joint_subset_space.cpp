#include "planner/manipulation/joint_subset_space.hpp"

#include <algorithm>
#include <stdexcept>

namespace intent::planner {
namespace {

Eigen::VectorXd bound(const CollisionWorld& world, const std::vector<JointRef>& coordinates,
                      bool upper) {
  Eigen::VectorXd out(coordinates.size());
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const JointRef& c = coordinates[i];
    if (c.arm < 0 || c.arm >= world.armCount() || c.variable < 0 ||
        c.variable >= world.arm(c.arm).tree->dof())
      throw std::invalid_argument("JointSubsetSpace: no variable " + std::to_string(c.variable) +
                                  " of arm " + std::to_string(c.arm));
    const KinematicTree& tree = *world.arm(c.arm).tree;
    out[i] = upper ? tree.upperLimits()[c.variable] : tree.lowerLimits()[c.variable];
  }
  return out;
}

}  // namespace

JointSubsetSpace::JointSubsetSpace(const CollisionWorld& world, std::vector<JointRef> coordinates,
                                   WorldState base)
    : ConfigurationSpace(world, bound(world, coordinates, false), bound(world, coordinates, true)),
      coordinates_(std::move(coordinates)),
      base_(std::move(base)) {
  if (static_cast<int>(base_.arm_q.size()) != world.armCount())
    throw std::invalid_argument("JointSubsetSpace: base state has the wrong number of arms");
}

double JointSubsetSpace::distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return (b - a).norm();
}

double JointSubsetSpace::displacementBound(const Eigen::VectorXd& a,
                                           const Eigen::VectorXd& b) const {
  std::vector<double> per_arm(world().armCount(), 0.0);
  for (std::size_t i = 0; i < coordinates_.size(); ++i) {
    const JointRef& c = coordinates_[i];
    per_arm[c.arm] += world().arm(c.arm).displacement_radius_m[c.variable] * std::abs(b[i] - a[i]);
  }
  return *std::max_element(per_arm.begin(), per_arm.end());
}

void JointSubsetSpace::toWorldState(const Eigen::VectorXd& q, WorldState& state) const {
  if (q.size() != dimension())
    throw std::invalid_argument("JointSubsetSpace: configuration of size " +
                                std::to_string(q.size()) + ", expected " +
                                std::to_string(dimension()));
  state = base_;
  for (std::size_t i = 0; i < coordinates_.size(); ++i)
    state.arm_q[coordinates_[i].arm][coordinates_[i].variable] = q[i];
}

std::string JointSubsetSpace::coordinateName(int i) const {
  const JointRef& c = coordinates_[i];
  const ArmModel& arm = world().arm(c.arm);
  return arm.name + "." + arm.tree->joint(arm.tree->jointOfVariable(c.variable)).name;
}

Eigen::VectorXd JointSubsetSpace::project(const WorldState& state) const {
  Eigen::VectorXd q(coordinates_.size());
  for (std::size_t i = 0; i < coordinates_.size(); ++i)
    q[i] = state.arm_q[coordinates_[i].arm][coordinates_[i].variable];
  return q;
}

}  // namespace intent::planner
