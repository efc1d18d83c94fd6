#pragma once
// URDF robots (liburdfdom) as plain structs and as planner::KinematicTree. app/ is the
// only layer that reads URDF; planner/ receives the tree. Errors are InputError with the
// file name and, where the element can be found in the text, its line and column.
//
// Conventions: URDF is Z-up metres like the world frame (DESIGN.md), so poses are taken
// as they are. Joints keep the file's order (planner variables follow it). Continuous
// joints become revolute joints limited to [-pi, pi]; URDF has no acceleration limits, so
// max_acceleration = 2 x the velocity limit (full speed in half a second); a missing or
// zero velocity limit becomes 1 rad/s (or m/s). Floating and planar joints are rejected.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::app {

// A visual or collision shape of a link.
struct UrdfGeometry {
  enum class Kind { kMesh, kBox, kCylinder, kSphere };
  Kind kind = Kind::kMesh;                          // which shape
  std::string mesh_uri;                             // as written in the file (meshes)
  std::string mesh_path;                            // resolved file path (meshes)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // mesh scale
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   // box: x, y, z; cylinder: radius, length, 0;
                                                    // sphere: radius, 0, 0 [m]
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // link -> shape
  Eigen::Vector4d color{0.8, 0.8, 0.8, 1.0};  // visuals: the <material> colour (linear RGBA), else grey
};

// One link.
struct UrdfLink {
  std::string name;                      // link name
  std::vector<UrdfGeometry> visuals;     // what is drawn
  std::vector<UrdfGeometry> collisions;  // what is collision-checked
};

// One joint, limits included.
struct UrdfJoint {
  std::string name;                                          // joint name
  planner::JointType type = planner::JointType::kFixed;      // revolute, prismatic, fixed
  bool continuous = false;                                   // was a URDF continuous joint
  std::string parent, child;                                 // link names
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit axis (URDF default x)
  double lower = 0, upper = 0;                               // [rad] or [m]
  double max_velocity = 1.0;                                 // [rad/s] or [m/s]
  double max_effort = 0;                                     // [N m] or [N], informational
};

// A whole robot.
struct UrdfRobot {
  std::string name;               // <robot name=...>
  std::string file;               // where it came from (for messages)
  std::string root_link;          // the tree's root
  std::vector<UrdfLink> links;    // root first, then in file order
  std::vector<UrdfJoint> joints;  // in file order
};

// Reads and parses a URDF file; mesh paths are resolved against the file's folder
// (package://PKG/rest is looked up as rest relative to it) and must exist.
UrdfRobot parseUrdfFile(const std::string& path);
// Parses URDF text; `file` names it in messages, `base_dir` resolves relative mesh paths
// (mesh existence is not checked when base_dir is empty).
UrdfRobot parseUrdfString(const std::string& xml, const std::string& file,
                          const std::string& base_dir = "");
// The robot as a kinematic tree (link 0 = root link, joints and variables in file order).
planner::KinematicTree toKinematicTree(const UrdfRobot& robot);

}  // namespace intent::app
