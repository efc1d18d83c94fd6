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
#include <optional>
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

// A capsule fixed to a link: the points within radius_m of the segment a-b (link frame).
struct LinkCapsule {
  int link = 0;                                 // link index in the hand (or body) tree
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // segment end [m]
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  // other segment end [m]
  double radius_m = 0;                          // [m]
};

// One rotational DOF of a finger bone measured from a skeleton.
struct FingerDofSpec {
  std::string name;                                 // "spread", "flexion": joint = bone + Name
  int posture_index = 0;                            // which posture value drives it (0 .. 18)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit axis in the bone's frame
  double lower = 0, upper = 0;                      // joint limits [rad]
};

// One finger bone measured from a skeleton; its link frame IS the bone frame.
struct FingerBoneSpec {
  std::string name;    // the link's name: the VRM bone name ("rightIndexProximal")
  std::string parent;  // the parent finger bone's name; empty = the hand bone
  Eigen::Isometry3d parent_from_bone = Eigen::Isometry3d::Identity();  // at rest (q = 0)
  std::vector<FingerDofSpec> dofs;     // applied in order: R(axis_1, q_1) R(axis_2, q_2) ...
  std::optional<LinkCapsule> capsule;  // collision capsule in the bone frame (link ignored)
};

// A hand measured from a skeleton (app/ builds it from the skinned model): the hand bone's
// frame relative to the IK's hand link, and the finger bones below it. Every posture value
// 0 .. 18 must drive exactly one DOF, met in increasing order when the bones are walked in
// the given order (thumb, index, middle, ring, little; proximal to distal).
struct HandGeometry {
  ArmSide side = ArmSide::kRight;  // which hand
  std::string prefix;              // link name prefix; empty = "right"/"left"
  std::string bone_link;           // the hand bone's link name; empty = prefix + "HandBone"
  // hand_link_from_bone: the hand bone frame in the IK's hand link frame (both at the wrist
  // centre, so in practice a rotation).
  Eigen::Isometry3d hand_from_bone = Eigen::Isometry3d::Identity();
  std::optional<LinkCapsule> bone_capsule;  // the palm's capsule in the hand bone's frame
  std::vector<FingerBoneSpec> bones;        // parents before children
  double hand_length_m = 0.189;             // wrist centre to the middle fingertip [m]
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
  // A hand measured from a skeleton: root = the hand link, a fixed joint to the hand bone's
  // link, then the finger bones' DOFs as revolute joints. Throws std::invalid_argument for a
  // posture value driven twice, never or out of order, an unknown parent or a bad axis.
  explicit HandModel(const HandGeometry& geometry);

  // The 19 side-less posture keys in posture (variable) order: "thumbMetacarpal", ...,
  // "littleDistal" (docs/grasp-sets.md).
  static const std::array<std::string, kDof>& postureKeys();
  // Index of a posture key in postureKeys(), or -1.
  static int postureIndex(const std::string& key);

  // Adds the finger links and joints of a hand below the existing link `hand_link` of a
  // builder (used by the human body tree). Returns the segments' link names and sizes.
  static std::vector<std::pair<std::string, FingerSegment>> appendTo(TreeBuilder& builder,
                                                                     const std::string& hand_link,
                                                                     ArmSide side,
                                                                     double hand_length_m,
                                                                     const std::string& prefix);

  // The hand as a tree (root = hand link).
  const KinematicTree& tree() const { return tree_; }
  // Capsules of the 15 phalanges (link indices into tree()); empty for a measured hand.
  const std::vector<FingerSegment>& segments() const { return segments_; }
  // Collision capsules (palm and phalanges; link indices into tree()): the segments above as
  // capsules for a hand built from numbers, the measured bones' capsules otherwise.
  const std::vector<LinkCapsule>& capsules() const { return capsules_; }
  // Link of the hand bone's frame (the grasp effector frame): the root for a hand built from
  // numbers, the fixed child of the root for a measured hand.
  int boneLink() const { return bone_link_; }
  // hand_link_from_bone (identity for a hand built from numbers).
  const Eigen::Isometry3d& handFromBone() const { return hand_from_bone_; }
  // The open flat hand (all zeros) and a power grasp (fingers curled), within limits.
  static Eigen::VectorXd openPosture();
  static Eigen::VectorXd fistPosture();
  // world_from_link of every hand link for a grasp posture, given the hand's pose.
  void linkPoses(const Eigen::Isometry3d& world_from_hand, const Eigen::VectorXd& posture,
                 std::vector<Eigen::Isometry3d>& world_from_link) const;

 private:
  KinematicTree tree_;
  std::vector<FingerSegment> segments_;
  std::vector<LinkCapsule> capsules_;
  int bone_link_ = 0;
  Eigen::Isometry3d hand_from_bone_ = Eigen::Isometry3d::Identity();
};

}  // namespace intent::planner
