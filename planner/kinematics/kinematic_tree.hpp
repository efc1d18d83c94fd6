#pragma once
// Kinematic trees of revolute, prismatic and fixed joints (DESIGN.md "kinematics"):
// forward kinematics of every link, the geometric Jacobian, joint limits, and the
// joint-space metric used by the planners. Built from plain structs (URDF data parsed
// by app/, or the human arm model built from numbers); planner/ never reads files.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace intent::planner {

class Random;

// How a joint moves its child link relative to its parent link.
enum class JointType { kRevolute, kPrismatic, kFixed };

// One joint, as URDF describes it: child_from_parent = origin * motion(axis, q).
struct JointSpec {
  std::string name;                                          // unique joint name
  JointType type = JointType::kFixed;                        // revolute, prismatic or fixed
  int parent_link = 0;                                       // index into the link names
  int child_link = 0;                                        // index into the link names
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link -> joint frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit axis in the joint frame
  double lower = 0.0;                                        // lower limit [rad] or [m]
  double upper = 0.0;                                        // upper limit [rad] or [m]
  double max_velocity = 1.0;                                 // [rad/s] or [m/s]
  double max_acceleration = 2.0;                             // [rad/s^2] or [m/s^2]
};

// An immutable kinematic tree. Link 0 is the root; every other link has exactly one
// parent joint. Movable (revolute/prismatic) joints get consecutive variable indices
// in the order the joints were given; q has dof() entries in that order.
// Ownership: owns copies of its specs. Threading: immutable after construction, so all
// const methods may be called concurrently (callers own the output buffers).
class KinematicTree {
 public:
  // An empty tree with one link named "root" and no joints.
  KinematicTree();
  // Validates the specs (unique names, one parent per link, no cycles, unit axes,
  // lower <= upper) and throws std::invalid_argument naming the offending entry.
  KinematicTree(std::vector<std::string> link_names, std::vector<JointSpec> joints);

  // Number of movable joints (the size of q).
  int dof() const { return static_cast<int>(variable_joint_.size()); }
  // Number of links, root included.
  int linkCount() const { return static_cast<int>(link_names_.size()); }
  // Number of joints, fixed ones included.
  int jointCount() const { return static_cast<int>(joints_.size()); }

  // Name of link i.
  const std::string& linkName(int link) const { return link_names_[link]; }
  // All link names, indexed like forwardKinematics' output.
  const std::vector<std::string>& linkNames() const { return link_names_; }
  // Index of the link with this name, or -1.
  int findLink(const std::string& name) const;
  // Index of the joint with this name, or -1.
  int findJoint(const std::string& name) const;
  // Joint spec i (in the order given to the constructor).
  const JointSpec& joint(int joint) const { return joints_[joint]; }
  // All joint specs.
  const std::vector<JointSpec>& joints() const { return joints_; }
  // Joint index of movable variable v (0 <= v < dof()).
  int jointOfVariable(int variable) const { return variable_joint_[variable]; }
  // Variable index of joint j, or -1 for a fixed joint.
  int variableOfJoint(int joint) const { return joint_variable_[joint]; }
  // Index of the joint whose child is this link, or -1 for the root.
  int parentJoint(int link) const { return link_parent_joint_[link]; }
  // Joints from the root down to this link, root side first.
  std::vector<int> jointsToLink(int link) const;
  // Movable variables that move this link, root side first (a chain's q indices).
  std::vector<int> variablesToLink(int link) const;

  // world_from_link[i] for every link, given q (size dof()) and the root's placement.
  void forwardKinematics(
      const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& world_from_link,
      const Eigen::Isometry3d& world_from_root = Eigen::Isometry3d::Identity()) const;
  // world_from_link of one link (walks only that link's chain).
  Eigen::Isometry3d linkPose(
      const Eigen::VectorXd& q, int link,
      const Eigen::Isometry3d& world_from_root = Eigen::Isometry3d::Identity()) const;

  // Geometric Jacobian (6 x dof(), rows: linear velocity; angular velocity) of the point
  // point_in_link fixed to `link`, in the root frame. Columns of joints that do not
  // move the link are zero.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q, int link,
                           const Eigen::Vector3d& point_in_link = Eigen::Vector3d::Zero()) const;
  // Same, reusing world_from_link from forwardKinematics at q (with an identity root).
  Eigen::MatrixXd jacobian(const std::vector<Eigen::Isometry3d>& world_from_link, int link,
                           const Eigen::Vector3d& point_in_link = Eigen::Vector3d::Zero()) const;

  // Lower joint limits, one per variable.
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  // Upper joint limits, one per variable.
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  // Velocity limits [rad/s or m/s], one per variable.
  const Eigen::VectorXd& velocityLimits() const { return max_velocity_; }
  // Acceleration limits [rad/s^2 or m/s^2], one per variable.
  const Eigen::VectorXd& accelerationLimits() const { return max_acceleration_; }
  // True when every lower - tolerance <= q_i <= upper + tolerance.
  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 0) const;
  // q with every entry clamped into its limits.
  Eigen::VectorXd clampToLimits(const Eigen::VectorXd& q) const;
  // The middle of every joint range.
  Eigen::VectorXd midConfiguration() const { return 0.5 * (lower_ + upper_); }
  // A uniformly random configuration within the limits (deterministic given rng's state).
  Eigen::VectorXd randomConfiguration(Random& rng) const;

  // Joint-space distance: Euclidean norm of q1 - q0 (radians and metres as given).
  static double distance(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);
  // Linear interpolation q0 + t (q1 - q0), t in [0, 1] (limits are convex, so it stays inside).
  static Eigen::VectorXd interpolate(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                     double t);

 private:
  // child_from_parent of joint j at value q (q ignored for fixed joints).
  Eigen::Isometry3d jointTransform(int joint, double q) const;

  std::vector<std::string> link_names_;
  std::vector<JointSpec> joints_;
  std::vector<int> order_;              // joints in root-to-leaf (topological) order
  std::vector<int> link_parent_joint_;  // per link, -1 for the root
  std::vector<int> joint_variable_;     // per joint, -1 if fixed
  std::vector<int> variable_joint_;     // per variable
  Eigen::VectorXd lower_, upper_, max_velocity_, max_acceleration_;
};

}  // namespace intent::planner
