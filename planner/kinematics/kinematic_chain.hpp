#pragma once
// A serial chain cut out of a KinematicTree: the joints from a base link down to a tip
// link. IK solvers work on chains; their q holds only the chain's movable joints.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::planner {

// The joints between base_link and tip_link (base_link must be an ancestor of tip_link).
// Poses are expressed in the base link's frame. Ownership: keeps a pointer to the tree,
// which must outlive the chain. Threading: immutable; const methods are thread-safe.
class KinematicChain {
 public:
  // Throws std::invalid_argument when base_link is not an ancestor of tip_link.
  KinematicChain(const KinematicTree& tree, int base_link, int tip_link);

  // Number of movable joints on the chain.
  int dof() const { return static_cast<int>(variables_.size()); }
  // The tree this chain was cut from.
  const KinematicTree& tree() const { return *tree_; }
  // Base and tip link indices in the tree.
  int baseLink() const { return base_link_; }
  int tipLink() const { return tip_link_; }
  // Tree joint indices on the chain, base side first (fixed joints included).
  const std::vector<int>& joints() const { return joints_; }
  // Tree variable index of chain variable i.
  const std::vector<int>& variables() const { return variables_; }
  // Lower/upper limits of the chain variables.
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  // True when every chain variable is within limits (+- tolerance).
  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 0) const;

  // base_from_tip at chain configuration q (size dof()).
  Eigen::Isometry3d tipPose(const Eigen::VectorXd& q) const;
  // base_from_tip and the 6 x dof() geometric Jacobian (linear; angular) of the tip
  // frame's origin, both in the base frame.
  void tipPoseAndJacobian(const Eigen::VectorXd& q, Eigen::Isometry3d& pose,
                          Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian) const;

  // Chain configuration taken from a full tree configuration.
  Eigen::VectorXd fromTree(const Eigen::VectorXd& tree_q) const;
  // Writes the chain configuration into a full tree configuration.
  void toTree(const Eigen::VectorXd& q, Eigen::VectorXd& tree_q) const;

 private:
  const KinematicTree* tree_;
  int base_link_, tip_link_;
  std::vector<int> joints_;
  std::vector<int> variables_;
  std::vector<int> joint_chain_variable_;  // per chain joint, -1 if fixed
  Eigen::VectorXd lower_, upper_;
};

// Pose error of `actual` towards `target` (both in one frame): (position; rotation vector
// of target * actual^-1), the 6-vector the Jacobian maps joint steps onto.
Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target,
                                      const Eigen::Isometry3d& actual);

}  // namespace intent::planner
