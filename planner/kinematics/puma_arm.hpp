#pragma once
// A PUMA-560-like 6R arm (spherical wrist) described by Craig's modified Denavit-
// Hartenberg parameters (Craig, Introduction to Robotics, §3.7), built as a
// KinematicTree. The closed-form IK (planner/ik/six_r_ik.hpp) does not use these numbers:
// it re-extracts the geometry from whatever tree it is given; this struct is how tests,
// benchmarks and users without a URDF describe such an arm.

#include <array>
#include <string>

#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::planner {

// One link transform of the modified DH convention:
// T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i).
struct ModifiedDhRow {
  double alpha = 0;                    // twist of the previous link [rad]
  double a = 0;                        // length of the previous link [m]
  double d = 0;                        // offset along the joint axis [m]
  double offset = 0;                   // joint angle at q = 0 [rad]
  double lower = -M_PI, upper = M_PI;  // joint limits [rad]
  double max_velocity = 2.0;           // [rad/s]
  double max_acceleration = 5.0;       // [rad/s^2]
};

// The whole arm: base height, six DH rows, flange offset along the last axis.
struct PumaParameters {
  std::array<ModifiedDhRow, 6> rows;  // joints 1..6
  double base_height_m = 0.0;         // base link -> joint 1 frame along z
  double flange_offset_m = 0.0;       // joint 6 frame -> flange along z
  std::string prefix = "arm";         // link/joint name prefix

  // The Unimation PUMA 560 (Craig Example 3.3 geometry; limits from the PUMA manual).
  static PumaParameters puma560();
};

// Builds root "<prefix>_base" -> joint_1..joint_6 -> "<prefix>_link6" -> fixed "<prefix>_flange".
KinematicTree buildPumaTree(const PumaParameters& parameters);

}  // namespace intent::planner
