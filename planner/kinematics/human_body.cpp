#include "planner/kinematics/human_body.hpp"

#include <stdexcept>

#include "planner/kinematics/tree_builder.hpp"

namespace intent::planner {

namespace {

HumanArmParameters armParameters(const HumanBodyParameters& body, ArmSide side) {
  const Eigen::Vector3d& shoulder =
      side == ArmSide::kRight ? body.right_shoulder_m : body.left_shoulder_m;
  HumanArmParameters p = HumanArmParameters::fromStature(
      body.stature_m, side, Eigen::Isometry3d(Eigen::Translation3d(shoulder)));
  p.limits = body.arm_limits;
  return p;
}

// Variable indices of the given joints (by name) in a tree.
std::vector<int> variablesOf(const KinematicTree& tree, const KinematicTree& part) {
  std::vector<int> variables;
  for (int v = 0; v < part.dof(); ++v)
    variables.push_back(
        tree.variableOfJoint(tree.findJoint(part.joint(part.jointOfVariable(v)).name)));
  return variables;
}

}  // namespace

HumanBodyParameters HumanBodyParameters::fromStature(double stature_m) {
  HumanBodyParameters p;
  const double scale = stature_m / p.stature_m;
  p.stature_m = stature_m;
  p.right_shoulder_m *= scale;
  p.left_shoulder_m *= scale;
  return p;
}

Eigen::Isometry3d HumanBody::seatFromTorso(double swivel_rad) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(swivel_rad, Eigen::Vector3d::UnitZ()));
}

HumanBody::HumanBody(HumanBodyParameters parameters)
    : parameters_(std::move(parameters)),
      right_(armParameters(parameters_, ArmSide::kRight)),
      left_(armParameters(parameters_, ArmSide::kLeft)),
      right_hand_(ArmSide::kRight, right_.parameters().hand_length_m),
      left_hand_(ArmSide::kLeft, left_.parameters().hand_length_m) {
  build();
}

HumanBody::HumanBody(HumanBodyParameters parameters, HumanArmParameters right_arm,
                     HumanArmParameters left_arm, const HandGeometry& right_hand,
                     const HandGeometry& left_hand)
    : parameters_(std::move(parameters)),
      right_(std::move(right_arm)),
      left_(std::move(left_arm)),
      right_hand_(right_hand),
      left_hand_(left_hand) {
  if (right_.parameters().side != ArmSide::kRight || left_.parameters().side != ArmSide::kLeft ||
      right_hand.side != ArmSide::kRight || left_hand.side != ArmSide::kLeft)
    throw std::invalid_argument("HumanBody: arms and hands must be given right, then left");
  if (right_.prefix() == left_.prefix())
    throw std::invalid_argument("HumanBody: both arms have the prefix '" + right_.prefix() + "'");
  parameters_.right_shoulder_m = right_.parameters().parent_from_shoulder.translation();
  parameters_.left_shoulder_m = left_.parameters().parent_from_shoulder.translation();
  build();
}

void HumanBody::build() {
  TreeBuilder builder("seat");
  builder.addJoint(
      revoluteJoint("chairSwivel", Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ(),
                    parameters_.swivel_lower, parameters_.swivel_upper,
                    parameters_.swivel_max_velocity, parameters_.swivel_max_acceleration),
      "seat", "torso");
  builder.attach(right_.tree(), "torso");
  builder.attach(left_.tree(), "torso");
  builder.attach(right_hand_.tree(), right_.prefix() + "Hand");
  builder.attach(left_hand_.tree(), left_.prefix() + "Hand");
  tree_ = builder.build();
  swivel_variable_ = tree_.variableOfJoint(tree_.findJoint("chairSwivel"));
  torso_link_ = tree_.findLink("torso");
  right_arm_variables_ = variablesOf(tree_, right_.tree());
  left_arm_variables_ = variablesOf(tree_, left_.tree());
  right_hand_variables_ = variablesOf(tree_, right_hand_.tree());
  left_hand_variables_ = variablesOf(tree_, left_hand_.tree());
}

int HumanBody::handLink(ArmSide side) const {
  return tree_.findLink(arm(side).prefix() + "Hand");
}

int HumanBody::effectorLink(ArmSide side) const {
  const HandModel& h = hand(side);
  return tree_.findLink(h.tree().linkName(h.boneLink()));
}

}  // namespace intent::planner
