#include "planner/kinematics/kinematic_chain.hpp"

#include <stdexcept>

namespace intent::planner {

KinematicChain::KinematicChain(const KinematicTree& tree, int base_link, int tip_link)
    : tree_(&tree), base_link_(base_link), tip_link_(tip_link) {
  if (base_link < 0 || base_link >= tree.linkCount() || tip_link < 0 ||
      tip_link >= tree.linkCount())
    throw std::invalid_argument("KinematicChain: link index out of range");
  // Walk up from the tip until the base is met.
  std::vector<int> reversed;
  int link = tip_link;
  while (link != base_link) {
    const int j = tree.parentJoint(link);
    if (j < 0)
      throw std::invalid_argument("KinematicChain: '" + tree.linkName(base_link) +
                                  "' is not an ancestor of '" + tree.linkName(tip_link) + "'");
    reversed.push_back(j);
    link = tree.joint(j).parent_link;
  }
  joints_.assign(reversed.rbegin(), reversed.rend());
  for (int j : joints_) {
    const int v = tree.variableOfJoint(j);
    joint_chain_variable_.push_back(v >= 0 ? static_cast<int>(variables_.size()) : -1);
    if (v >= 0) variables_.push_back(v);
  }
  lower_.resize(dof());
  upper_.resize(dof());
  for (int i = 0; i < dof(); ++i) {
    lower_[i] = tree.lowerLimits()[variables_[i]];
    upper_[i] = tree.upperLimits()[variables_[i]];
  }
}

bool KinematicChain::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i)
    if (!(q[i] >= lower_[i] - tolerance && q[i] <= upper_[i] + tolerance)) return false;
  return true;
}

Eigen::Isometry3d KinematicChain::tipPose(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const JointSpec& spec = tree_->joint(joints_[k]);
    pose = pose * spec.origin;
    const int v = joint_chain_variable_[k];
    if (v < 0) continue;
    if (spec.type == JointType::kRevolute)
      pose = pose * Eigen::AngleAxisd(q[v], spec.axis);
    else
      pose = pose * Eigen::Translation3d(q[v] * spec.axis);
  }
  return pose;
}

void KinematicChain::tipPoseAndJacobian(const Eigen::VectorXd& q, Eigen::Isometry3d& pose,
                                        Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian) const {
  // Forward pass: remember each movable joint's world axis and position, then fill the
  // columns once the tip position is known.
  jacobian.setZero(6, dof());
  Eigen::Matrix<double, 3, Eigen::Dynamic> axes(3, dof()), origins(3, dof());
  pose.setIdentity();
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const JointSpec& spec = tree_->joint(joints_[k]);
    pose = pose * spec.origin;
    const int v = joint_chain_variable_[k];
    if (v < 0) continue;
    axes.col(v) = pose.linear() * spec.axis;
    origins.col(v) = pose.translation();
    if (spec.type == JointType::kRevolute)
      pose = pose * Eigen::AngleAxisd(q[v], spec.axis);
    else
      pose = pose * Eigen::Translation3d(q[v] * spec.axis);
  }
  const Eigen::Vector3d tip = pose.translation();
  for (std::size_t k = 0; k < joints_.size(); ++k) {
    const int v = joint_chain_variable_[k];
    if (v < 0) continue;
    if (tree_->joint(joints_[k]).type == JointType::kRevolute) {
      jacobian.block<3, 1>(0, v) = axes.col(v).cross(tip - origins.col(v));
      jacobian.block<3, 1>(3, v) = axes.col(v);
    } else {
      jacobian.block<3, 1>(0, v) = axes.col(v);
    }
  }
}

Eigen::VectorXd KinematicChain::fromTree(const Eigen::VectorXd& tree_q) const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = tree_q[variables_[i]];
  return q;
}

void KinematicChain::toTree(const Eigen::VectorXd& q, Eigen::VectorXd& tree_q) const {
  for (int i = 0; i < dof(); ++i) tree_q[variables_[i]] = q[i];
}

Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target,
                                      const Eigen::Isometry3d& actual) {
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = target.translation() - actual.translation();
  const Eigen::AngleAxisd rotation(target.linear() * actual.linear().transpose());
  error.tail<3>() = rotation.angle() * rotation.axis();
  return error;
}

}  // namespace intent::planner
