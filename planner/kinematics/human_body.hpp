#pragma once
// The seated human of Koga et al. §6: a swivel chair whose rotation turns the whole torso
// (and so both shoulder frames), two 7-DOF arms (HumanArm) and two 19-DOF hands
// (HandModel), as one KinematicTree for collision checking and animation binding.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "planner/kinematics/hand_model.hpp"
#include "planner/kinematics/human_arm.hpp"
#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::planner {

// Plain numbers for the seated human.
struct HumanBodyParameters {
  double stature_m = 1.75;  // body height H
  // Shoulder (glenohumeral) centres in the torso frame (x right, y forward, z up, origin on
  // the chair's axis at seat height). Defaults: +-0.1 H across, 0.34 H above the seat.
  Eigen::Vector3d right_shoulder_m = {0.175, 0.0, 0.595};
  Eigen::Vector3d left_shoulder_m = {-0.175, 0.0, 0.595};
  double swivel_lower = -2.0944, swivel_upper = 2.0944;  // chair rotation limits [rad] (+-120 deg)
  double swivel_max_velocity = 1.5;                      // [rad/s]
  double swivel_max_acceleration = 3.0;                  // [rad/s^2]
  HumanArmLimits arm_limits;                             // both arms

  // Shoulder positions scaled with stature (the defaults above are for H = 1.75 m).
  static HumanBodyParameters fromStature(double stature_m);
};

// The whole seated human. Tree: root "seat" -> swivel "chairSwivel" -> "torso" -> each
// arm's shoulder frame, 7 joints, hand, 19 finger joints. Ownership: owns its arms,
// hands and tree. Threading: immutable; const methods are thread-safe.
class HumanBody {
 public:
  // Builds the body; throws std::invalid_argument for bad numbers.
  explicit HumanBody(HumanBodyParameters parameters = {});
  // A body measured from a skeleton (app/human_model): the arms' parameters (shoulder frames in
  // the torso frame, e.g. HumanArmParameters::fromRestPose) and the measured hands. The swivel
  // limits and stature come from `parameters`; its shoulders are replaced by the arms'.
  // Throws std::invalid_argument for bad numbers or sides that do not match.
  HumanBody(HumanBodyParameters parameters, HumanArmParameters right_arm,
            HumanArmParameters left_arm, const HandGeometry& right_hand,
            const HandGeometry& left_hand);

  // The numbers it was built from.
  const HumanBodyParameters& parameters() const { return parameters_; }
  // The full tree (swivel, arms, hands).
  const KinematicTree& tree() const { return tree_; }
  // One arm alone (root = torso frame), for the arm IK.
  const HumanArm& arm(ArmSide side) const { return side == ArmSide::kRight ? right_ : left_; }
  // One hand alone (root = hand link).
  const HandModel& hand(ArmSide side) const {
    return side == ArmSide::kRight ? right_hand_ : left_hand_;
  }
  // Tree variable index of the swivel chair.
  int swivelVariable() const { return swivel_variable_; }
  // Tree variable indices of an arm's 7 joints, in HumanArm::Joint order.
  const std::vector<int>& armVariables(ArmSide side) const {
    return side == ArmSide::kRight ? right_arm_variables_ : left_arm_variables_;
  }
  // Tree variable indices of a hand's 19 joints, in grasp-posture order.
  const std::vector<int>& handVariables(ArmSide side) const {
    return side == ArmSide::kRight ? right_hand_variables_ : left_hand_variables_;
  }
  // Link index of the torso (turned by the swivel) and of each hand.
  int torsoLink() const { return torso_link_; }
  int handLink(ArmSide side) const;
  // Link of the grasp effector frame of a hand (the rig's hand-bone frame; the hand link itself
  // for a body built from numbers).
  int effectorLink(ArmSide side) const;
  // hand_link_from_effector: where the effector frame sits on the IK's hand link. An IK target
  // for a grasp is world_from_effector * handFromEffector().inverse().
  const Eigen::Isometry3d& handFromEffector(ArmSide side) const {
    return hand(side).handFromBone();
  }
  // seat_from_torso for a swivel angle (the arms' IK targets are expressed in the torso).
  static Eigen::Isometry3d seatFromTorso(double swivel_rad);

 private:
  // Assembles the tree from the arms and hands (both constructors).
  void build();

  HumanBodyParameters parameters_;
  HumanArm right_, left_;
  HandModel right_hand_, left_hand_;
  KinematicTree tree_;
  int swivel_variable_ = -1;
  int torso_link_ = -1;
  std::vector<int> right_arm_variables_, left_arm_variables_;
  std::vector<int> right_hand_variables_, left_hand_variables_;
};

}  // namespace intent::planner
