#pragma once
// The 19-DOF human hand of Koga et al. §6 (REFERENCE §2): thumb 3 flexion joints, and
// four fingers with 1 spread + 3 flexion joints each, driven by grasp postures (19
// values). Links carry the VRM 1.0 humanoid bone names (rightThumbMetacarpal,
// rightIndexProximal, rightIndexIntermediate, ...), so app/ can bind them to a skeleton.
// The hand frame is the arm's hand link: origin at the wrist centre, fingers along -z,
// palm facing -x (right hand), thumb towards +y. The left hand is the mirror image.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "planner/kinematics/human_arm.hpp"
#include "planner/kinematics/kinematic_tree.hpp"
#include "planner/kinematics/tree_builder.hpp"

namespace intent::planner {

// One finger segment as a capsule for the collision checker: from the link origin along
// the link's -z for length_m.
struct FingerSegment {
  int link = 0;         // link index in the hand (or body) tree
  double length_m = 0;  // segment length
  double radius_m = 0;  // capsule radius
};

// A hand: a tree rooted at the hand link with 19 movable joints in grasp-posture order
// (thumb metacarpal/proximal/distal; then index, middle, ring, little, each spread,
// proximal, intermediate, distal). Ownership: owns its tree. Threading: immutable.
class HandModel {
 public:
  // Number of posture values.
  static constexpr int kDof = 19;

  // A hand of the given side and length (wrist centre to middle fingertip).
  HandModel(ArmSide side, double hand_length_m, std::string prefix = "");

  // Adds the finger links and joints of a hand below the existing link `hand_link` of a
  // builder (used by the human body tree). Returns the segments' link names and sizes.
  static std::vector<std::pair<std::string, FingerSegment>> appendTo(TreeBuilder& builder,
                                                                     const std::string& hand_link,
                                                                     ArmSide side,
                                                                     double hand_length_m,
                                                                     const std::string& prefix);

  // The hand as a tree (root = hand link).
  const KinematicTree& tree() const { return tree_; }
  // Capsules of the 15 phalanges (link indices into tree()).
  const std::vector<FingerSegment>& segments() const { return segments_; }
  // The open flat hand (all zeros) and a power grasp (fingers curled), within limits.
  static Eigen::VectorXd openPosture();
  static Eigen::VectorXd fistPosture();
  // world_from_link of every hand link for a grasp posture, given the hand's pose.
  void linkPoses(const Eigen::Isometry3d& world_from_hand, const Eigen::VectorXd& posture,
                 std::vector<Eigen::Isometry3d>& world_from_link) const;

 private:
  KinematicTree tree_;
  std::vector<FingerSegment> segments_;
};

}  // namespace intent::planner
