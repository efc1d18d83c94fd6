#pragma once
// Grasps and grasp sets (Koga et al. 1994 §3.2; docs/grasp-sets.md): the finite, predefined
// set of ways an object can be held. A grasp names every effector that must hold at once
// (one hand, two hands, two hands and the robot's gripper), each with its pose in the object
// frame and its finger posture. Plain values: app/ reads them from YAML, the planner
// enumerates grasp assignments (grasp x arms x IK posture) from them.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace intent::planner {

// How many effectors a grasp needs at once.
enum class GraspClass { kOneArm = 1, kTwoArm = 2, kThreeArm = 3 };

// Short stable name ("one_arm", "two_arm", "three_arm"), as the grasp files spell it.
const char* toString(GraspClass grasp_class);

// One effector's part of a grasp.
struct GraspEffector {
  std::string effector;  // "left_hand", "right_hand", "gripper": matched against arm effectors
  // Pose of the effector frame in the object frame: the effector must be at
  // world_from_object * object_from_effector (left/right_hand = the rig's hand-bone frame,
  // gripper = the URDF's tool link).
  Eigen::Isometry3d object_from_effector = Eigen::Isometry3d::Identity();
  std::string posture;                  // named finger posture ("pinch", "palm", "wrap_30mm", ...)
  std::map<std::string, double> fingers;  // finger joint values [rad] by side-less rig key or URDF joint
};

// One grasp of a set.
struct Grasp {
  int id = 0;                               // 0, 1, 2, ... in file order
  GraspClass grasp_class = GraspClass::kOneArm;  // == effectors.size()
  std::string family;                       // rule family ("temple_pinch", "handle_wrap", ...)
  std::vector<GraspEffector> effectors;     // each effector at most once
};

// The grasp set of one object, in the object's (scaled) frame.
struct GraspSet {
  std::string object;          // the object's name in the grasp file
  std::vector<Grasp> grasps;   // grasps[i].id == i
  double made_for_scale = 1.0;  // the uniform object scale the poses were made for
};

}  // namespace intent::planner
