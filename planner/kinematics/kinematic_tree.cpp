#include "planner/kinematics/kinematic_tree.hpp"

#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "planner/common/random.hpp"

namespace intent::planner {

namespace {

bool isMovable(JointType type) {
  return type != JointType::kFixed;
}

}  // namespace

KinematicTree::KinematicTree() : KinematicTree({"root"}, {}) {}

KinematicTree::KinematicTree(std::vector<std::string> link_names, std::vector<JointSpec> joints)
    : link_names_(std::move(link_names)), joints_(std::move(joints)) {
  const int links = static_cast<int>(link_names_.size());
  if (links == 0) throw std::invalid_argument("KinematicTree: at least one (root) link is needed");
  std::unordered_set<std::string> names;
  for (const std::string& name : link_names_) {
    if (!names.insert(name).second)
      throw std::invalid_argument("KinematicTree: duplicate link name '" + name + "'");
  }
  names.clear();

  // Parent joint of every link; the root has none.
  link_parent_joint_.assign(links, -1);
  joint_variable_.assign(joints_.size(), -1);
  for (int j = 0; j < jointCount(); ++j) {
    JointSpec& spec = joints_[j];
    if (!names.insert(spec.name).second)
      throw std::invalid_argument("KinematicTree: duplicate joint name '" + spec.name + "'");
    if (spec.parent_link < 0 || spec.parent_link >= links || spec.child_link < 0 ||
        spec.child_link >= links || spec.parent_link == spec.child_link)
      throw std::invalid_argument("KinematicTree: joint '" + spec.name +
                                  "' has invalid parent/child link indices");
    if (spec.child_link == 0)
      throw std::invalid_argument("KinematicTree: joint '" + spec.name +
                                  "' has the root link as its child");
    if (link_parent_joint_[spec.child_link] != -1)
      throw std::invalid_argument("KinematicTree: link '" + link_names_[spec.child_link] +
                                  "' has two parent joints");
    link_parent_joint_[spec.child_link] = j;
    if (isMovable(spec.type)) {
      const double norm = spec.axis.norm();
      if (!(norm > 1e-9))
        throw std::invalid_argument("KinematicTree: joint '" + spec.name + "' has a zero axis");
      spec.axis /= norm;
      if (!(spec.lower <= spec.upper))
        throw std::invalid_argument("KinematicTree: joint '" + spec.name +
                                    "' has lower limit above upper limit");
      joint_variable_[j] = static_cast<int>(variable_joint_.size());
      variable_joint_.push_back(j);
    }
  }
  for (int link = 1; link < links; ++link) {
    if (link_parent_joint_[link] == -1)
      throw std::invalid_argument("KinematicTree: link '" + link_names_[link] +
                                  "' is not connected to the root");
  }

  // Topological order: a joint is ready once its parent link is placed. Every link
  // but the root has one parent, so a cycle shows up as joints that never become ready.
  std::vector<char> placed(links, 0);
  placed[0] = 1;
  std::vector<char> done(joints_.size(), 0);
  order_.reserve(joints_.size());
  bool progress = true;
  while (progress && order_.size() < joints_.size()) {
    progress = false;
    for (int j = 0; j < jointCount(); ++j) {
      if (done[j] || !placed[joints_[j].parent_link]) continue;
      done[j] = 1;
      placed[joints_[j].child_link] = 1;
      order_.push_back(j);
      progress = true;
    }
  }
  if (order_.size() != joints_.size())
    throw std::invalid_argument("KinematicTree: the joints form a cycle");

  const int n = dof();
  lower_.resize(n);
  upper_.resize(n);
  max_velocity_.resize(n);
  max_acceleration_.resize(n);
  for (int v = 0; v < n; ++v) {
    const JointSpec& spec = joints_[variable_joint_[v]];
    lower_[v] = spec.lower;
    upper_[v] = spec.upper;
    max_velocity_[v] = spec.max_velocity;
    max_acceleration_[v] = spec.max_acceleration;
  }
}

int KinematicTree::findLink(const std::string& name) const {
  for (int i = 0; i < linkCount(); ++i)
    if (link_names_[i] == name) return i;
  return -1;
}

int KinematicTree::findJoint(const std::string& name) const {
  for (int j = 0; j < jointCount(); ++j)
    if (joints_[j].name == name) return j;
  return -1;
}

std::vector<int> KinematicTree::jointsToLink(int link) const {
  std::vector<int> chain;
  for (int j = link_parent_joint_.at(link); j != -1; j = link_parent_joint_[joints_[j].parent_link])
    chain.push_back(j);
  return {chain.rbegin(), chain.rend()};
}

std::vector<int> KinematicTree::variablesToLink(int link) const {
  std::vector<int> variables;
  for (int j : jointsToLink(link))
    if (joint_variable_[j] >= 0) variables.push_back(joint_variable_[j]);
  return variables;
}

Eigen::Isometry3d KinematicTree::jointTransform(int joint, double q) const {
  const JointSpec& spec = joints_[joint];
  switch (spec.type) {
    case JointType::kRevolute:
      return spec.origin * Eigen::AngleAxisd(q, spec.axis);
    case JointType::kPrismatic:
      return spec.origin * Eigen::Translation3d(q * spec.axis);
    case JointType::kFixed:
      break;
  }
  return spec.origin;
}

void KinematicTree::forwardKinematics(const Eigen::VectorXd& q,
                                      std::vector<Eigen::Isometry3d>& world_from_link,
                                      const Eigen::Isometry3d& world_from_root) const {
  if (q.size() != dof()) throw std::invalid_argument("KinematicTree::forwardKinematics: q size");
  world_from_link.resize(link_names_.size());
  world_from_link[0] = world_from_root;
  for (int j : order_) {
    const int v = joint_variable_[j];
    world_from_link[joints_[j].child_link] =
        world_from_link[joints_[j].parent_link] * jointTransform(j, v >= 0 ? q[v] : 0.0);
  }
}

Eigen::Isometry3d KinematicTree::linkPose(const Eigen::VectorXd& q, int link,
                                          const Eigen::Isometry3d& world_from_root) const {
  if (q.size() != dof()) throw std::invalid_argument("KinematicTree::linkPose: q size");
  Eigen::Isometry3d pose = world_from_root;
  for (int j : jointsToLink(link)) {
    const int v = joint_variable_[j];
    pose = pose * jointTransform(j, v >= 0 ? q[v] : 0.0);
  }
  return pose;
}

Eigen::MatrixXd KinematicTree::jacobian(const Eigen::VectorXd& q, int link,
                                        const Eigen::Vector3d& point_in_link) const {
  std::vector<Eigen::Isometry3d> poses;
  forwardKinematics(q, poses);
  return jacobian(poses, link, point_in_link);
}

Eigen::MatrixXd KinematicTree::jacobian(const std::vector<Eigen::Isometry3d>& world_from_link,
                                        int link, const Eigen::Vector3d& point_in_link) const {
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(6, dof());
  const Eigen::Vector3d point = world_from_link.at(link) * point_in_link;
  for (int j = link_parent_joint_.at(link); j != -1;
       j = link_parent_joint_[joints_[j].parent_link]) {
    const int v = joint_variable_[j];
    if (v < 0) continue;
    const JointSpec& spec = joints_[j];
    // The joint frame is placed by the parent's pose and the joint origin; the axis
    // does not move with the joint's own value.
    const Eigen::Isometry3d joint_frame = world_from_link[spec.parent_link] * spec.origin;
    const Eigen::Vector3d axis = joint_frame.linear() * spec.axis;
    if (spec.type == JointType::kRevolute) {
      jac.block<3, 1>(0, v) = axis.cross(point - joint_frame.translation());
      jac.block<3, 1>(3, v) = axis;
    } else {
      jac.block<3, 1>(0, v) = axis;
    }
  }
  return jac;
}

bool KinematicTree::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int v = 0; v < dof(); ++v) {
    if (!(q[v] >= lower_[v] - tolerance && q[v] <= upper_[v] + tolerance)) return false;
  }
  return true;
}

Eigen::VectorXd KinematicTree::clampToLimits(const Eigen::VectorXd& q) const {
  return q.cwiseMax(lower_).cwiseMin(upper_);
}

Eigen::VectorXd KinematicTree::randomConfiguration(Random& rng) const {
  Eigen::VectorXd q(dof());
  for (int v = 0; v < dof(); ++v) q[v] = rng.uniform(lower_[v], upper_[v]);
  return q;
}

double KinematicTree::distance(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  return (q1 - q0).norm();
}

Eigen::VectorXd KinematicTree::interpolate(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                           double t) {
  return q0 + t * (q1 - q0);
}

}  // namespace intent::planner
