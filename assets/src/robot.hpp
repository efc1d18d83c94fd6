#pragma once
// The robot of the paper's Fig. 6: six revolute joints with PUMA-560 link geometry
// (Craig's parameters a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 m; a spherical
// wrist whose three axes meet at one point) and a three-finger gripper with one joint per
// finger (3 DOF). The zero configuration stands vertically: the named non-obstructive
// configuration "vertical". Written as URDF with STL visual and collision meshes.

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "assets/src/mesh.hpp"

namespace intent::assets {

// Gripper dimensions shared with the grasp-set rules (gripper "tool" frame: Z = approach,
// origin on the axis kToolDepth beyond the palm face; finger i sits at angle 120 i deg about Z
// from +X, and closes towards the axis as its joint angle grows).
struct GripperGeometry {
  double palm_radius = 0.045;            // finger pivots lie on this circle, in the palm face
  double finger_length = 0.075;          // pivot to fingertip centre
  double finger_radius = 0.008;          // half thickness of a finger
  double tool_depth = 0.065;             // palm face to tool-frame origin
  double min_rad = -0.6, max_rad = 1.2;  // finger joint limits
};
// The gripper's dimensions.
GripperGeometry gripperGeometry();
// Finger joint angle that brings the fingertip (surface) to `radius` from the axis.
double gripperAngleForRadius(double radius);

// The gripper as arm6.urdf describes it, for grasp making: the collision meshes of the palm
// and of a finger (link frames), each finger joint's origin on the palm (axis (0, -1, 0) in it:
// positive angles close), and the tool frame on the palm.
struct GripperCollision {
  Mesh palm, finger;                                 // collision meshes, link frames
  std::array<Eigen::Isometry3d, 3> palm_from_joint;  // finger1..3 joint origins
  Eigen::Vector3d axis = Eigen::Vector3d(0, -1, 0);  // finger joint axis, joint frame
  Eigen::Isometry3d palm_from_tool = Eigen::Isometry3d::Identity();
  double min_rad = 0.0, max_rad = 0.0;  // finger joint limits
};
GripperCollision gripperCollision();

// Generates assets/robots/arm6/{arm6.urdf, arm6.limits.yaml, meshes/*.stl}.
std::string generateRobot(const std::string& assets_dir, std::string& report);

}  // namespace intent::assets
