#pragma once
// Incremental construction of a KinematicTree from plain numbers (human arm, hand,
// body, PUMA-like arm). Links are added by name, joints by parent/child name.

#include <string>
#include <vector>

#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::planner {

// Collects link names and joint specs, then builds the immutable tree.
// Ownership: owns what it collects. Threading: not thread-safe (a local helper).
class TreeBuilder {
 public:
  // Starts a tree whose root link has this name.
  explicit TreeBuilder(std::string root_link) { links_.push_back(std::move(root_link)); }

  // Index of the link with this name, or -1.
  int findLink(const std::string& name) const {
    for (int i = 0; i < static_cast<int>(links_.size()); ++i)
      if (links_[i] == name) return i;
    return -1;
  }
  // Adds a joint from an existing parent link to a new child link; returns the joint index.
  // The spec's parent/child indices are filled in from the names.
  int addJoint(JointSpec spec, const std::string& parent, const std::string& child) {
    spec.parent_link = findLink(parent);
    links_.push_back(child);
    spec.child_link = static_cast<int>(links_.size()) - 1;
    joints_.push_back(std::move(spec));
    return static_cast<int>(joints_.size()) - 1;
  }
  // Copies every joint of `subtree` below the existing link `at` (the subtree's root is
  // identified with `at`; its other links keep their names).
  void attach(const KinematicTree& subtree, const std::string& at) {
    for (const JointSpec& spec : subtree.joints()) {
      const std::string parent = spec.parent_link == 0 ? at : subtree.linkName(spec.parent_link);
      addJoint(spec, parent, subtree.linkName(spec.child_link));
    }
  }
  // Joints collected so far (for callers that mirror or adjust them before building).
  std::vector<JointSpec>& joints() { return joints_; }
  // Builds the tree (throws std::invalid_argument like KinematicTree's constructor).
  KinematicTree build() const { return KinematicTree(links_, joints_); }

 private:
  std::vector<std::string> links_;
  std::vector<JointSpec> joints_;
};

// A revolute joint spec with the given origin, axis and limits.
inline JointSpec revoluteJoint(std::string name, const Eigen::Isometry3d& origin,
                               const Eigen::Vector3d& axis, double lower, double upper,
                               double max_velocity = 2.0, double max_acceleration = 6.0) {
  JointSpec spec;
  spec.name = std::move(name);
  spec.type = JointType::kRevolute;
  spec.origin = origin;
  spec.axis = axis;
  spec.lower = lower;
  spec.upper = upper;
  spec.max_velocity = max_velocity;
  spec.max_acceleration = max_acceleration;
  return spec;
}

// A fixed joint spec with the given origin.
inline JointSpec fixedJoint(std::string name, const Eigen::Isometry3d& origin) {
  JointSpec spec;
  spec.name = std::move(name);
  spec.type = JointType::kFixed;
  spec.origin = origin;
  return spec;
}

// A pure translation as an isometry.
inline Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

}  // namespace intent::planner
