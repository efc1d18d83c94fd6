#include "planner/collision/arm_joint_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace intent::planner {
namespace {

Eigen::VectorXd stackLimits(const CollisionWorld& world, const std::vector<int>& arms, bool upper) {
  int n = 0;
  for (int a : arms) {
    if (a < 0 || a >= world.armCount()) {
      throw std::invalid_argument("ArmJointSpace: arm index " + std::to_string(a) + " unknown");
    }
    n += world.arm(a).tree->dof();
  }
  Eigen::VectorXd limits(n);
  int offset = 0;
  for (int a : arms) {
    const KinematicTree& tree = *world.arm(a).tree;
    limits.segment(offset, tree.dof()) = upper ? tree.upperLimits() : tree.lowerLimits();
    offset += tree.dof();
  }
  return limits;
}

}  // namespace

ArmJointSpace::ArmJointSpace(const CollisionWorld& world, std::vector<int> arms, WorldState base,
                             std::optional<HeldObject> held)
    : ConfigurationSpace(world, stackLimits(world, arms, false), stackLimits(world, arms, true)),
      arms_(std::move(arms)),
      base_(std::move(base)),
      held_(held) {
  if (static_cast<int>(base_.arm_q.size()) != world.armCount()) {
    throw std::invalid_argument("ArmJointSpace: base state has the wrong number of arms");
  }
  radius_.resize(dimension());
  int offset = 0;
  for (int a : arms_) {
    offset_.push_back(offset);
    const ArmModel& arm = world.arm(a);
    if (base_.arm_q[a].size() != arm.tree->dof()) {
      throw std::invalid_argument("ArmJointSpace: base state of arm '" + arm.name +
                                  "' has the wrong size");
    }
    radius_.segment(offset, arm.tree->dof()) = arm.displacement_radius_m;
    offset += arm.tree->dof();
  }
  if (held_) {
    const auto it = std::find(arms_.begin(), arms_.end(), held_->arm);
    if (it == arms_.end() || world.objectBody() < 0) {
      throw std::invalid_argument(
          "ArmJointSpace: the held object needs a moving arm and an object");
    }
    // The carried object extends the reach of every joint that moves the holding link.
    const KinematicTree& tree = *world.arm(held_->arm).tree;
    const int first = offset_[it - arms_.begin()];
    double reach = 0.0;
    for (const auto& v : world.mesh(world.objectBody()).vertices) {
      reach = std::max(reach, (held_->link_from_object * v).norm());
    }
    const std::vector<int> chain = tree.jointsToLink(held_->link);
    for (int c = static_cast<int>(chain.size()) - 1; c >= 0; --c) {
      const JointSpec& joint = tree.joint(chain[c]);
      const int variable = tree.variableOfJoint(chain[c]);
      if (variable >= 0 && joint.type == JointType::kRevolute) {
        radius_[first + variable] = std::max(radius_[first + variable], reach);
      }
      reach += joint.origin.translation().norm();
      if (joint.type == JointType::kPrismatic) {
        reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
      }
    }
  }
}

double ArmJointSpace::distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return (b - a).norm();
}

double ArmJointSpace::displacementBound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  double bound = 0.0;
  for (std::size_t k = 0; k < arms_.size(); ++k) {
    const int n = world().arm(arms_[k]).tree->dof();
    const double arm_bound = radius_.segment(offset_[k], n)
                                 .cwiseProduct((b - a).segment(offset_[k], n).cwiseAbs())
                                 .sum();
    bound = std::max(bound, arm_bound);
  }
  return bound;
}

std::pair<int, int> ArmJointSpace::carrier(BodyId id) const {
  const BodyInfo& body = world().body(id);
  if (body.kind == BodyKind::kObject && held_) return {held_->arm, held_->link};
  if (body.kind == BodyKind::kArmLink &&
      std::find(arms_.begin(), arms_.end(), body.arm) != arms_.end()) {
    return {body.arm, body.link};
  }
  return {-1, -1};
}

bool ArmJointSpace::movesRelatively(BodyId a, BodyId b) const {
  // Two links of one arm may keep their pose when the joints between them do not move, but
  // that depends on the segment: count them as moving (the safe answer).
  return carrier(a) != carrier(b);
}

void ArmJointSpace::toWorldState(const Eigen::VectorXd& q, WorldState& state) const {
  if (q.size() != dimension()) {
    throw std::invalid_argument("ArmJointSpace: configuration of size " + std::to_string(q.size()) +
                                ", expected " + std::to_string(dimension()));
  }
  state = base_;
  for (std::size_t k = 0; k < arms_.size(); ++k) {
    const int n = world().arm(arms_[k]).tree->dof();
    state.arm_q[arms_[k]] = q.segment(offset_[k], n);
  }
  if (held_) {
    const ArmModel& arm = world().arm(held_->arm);
    state.world_from_object =
        arm.tree->linkPose(state.arm_q[held_->arm], held_->link, arm.world_from_root) *
        held_->link_from_object;
  }
}

std::string ArmJointSpace::coordinateName(int i) const {
  for (std::size_t k = arms_.size(); k-- > 0;) {
    if (i >= offset_[k]) {
      const ArmModel& arm = world().arm(arms_[k]);
      const int variable = i - offset_[k];
      return arm.name + "." + arm.tree->joint(arm.tree->jointOfVariable(variable)).name;
    }
  }
  return "q" + std::to_string(i);
}

}  // namespace intent::planner
