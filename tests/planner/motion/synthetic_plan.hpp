#pragma once
// A synthetic manipulation plan for the timing and export tests (until the manipulation
// planner lands): a seated HumanBody and a PUMA-560 6R robot; the right hand reaches for an
// object (3 waypoints), closes on it, carries it while the chair turns (5 waypoints), lets go
// and returns; then the robot moves through 3 waypoints. Object poses at the waypoints are
// consistent with the grasp (world_from_object = world_from_hand * effector_from_object).

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "planner/kinematics/human_body.hpp"
#include "planner/kinematics/puma_arm.hpp"
#include "planner/manipulation/plan.hpp"
#include "planner/motion/timed_plan.hpp"

namespace intent::planner::testing {

struct SyntheticScene {
  std::shared_ptr<HumanBody> body = std::make_shared<HumanBody>();
  std::shared_ptr<KinematicTree> robot =
      std::make_shared<KinematicTree>(buildPumaTree(PumaParameters::puma560()));
  Eigen::Isometry3d world_from_human = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_robot = Eigen::Isometry3d(Eigen::Translation3d(0.9, 0.4, 0.72));
  // Pose of the object in the right hand's frame while held.
  Eigen::Isometry3d hand_from_object =
      Eigen::Translation3d(0.0, -0.08, 0.02) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  ManipulationPlan plan;

  std::vector<MechanismKinematics> kinematics() const {
    return {{&body->tree(), world_from_human}, {robot.get(), world_from_robot}};
  }
  Eigen::Isometry3d rightHand(const Eigen::VectorXd& q) const {
    return body->tree().linkPose(q, body->handLink(ArmSide::kRight), world_from_human);
  }

  SyntheticScene() {
    const KinematicTree& tree = body->tree();
    PlanMechanism human;
    human.name = "human";
    human.kind = MechanismKind::kHuman;
    for (int v = 0; v < tree.dof(); ++v)
      human.variable_names.push_back(tree.joint(tree.jointOfVariable(v)).name);
    human.swivel_variable = body->swivelVariable();
    for (ArmSide side : {ArmSide::kLeft, ArmSide::kRight}) {
      PlanArm arm;
      arm.name = side == ArmSide::kLeft ? "human.left" : "human.right";
      arm.effector = side == ArmSide::kLeft ? "left_hand" : "right_hand";
      arm.arm_variables = body->armVariables(side);
      arm.finger_variables = body->handVariables(side);
      arm.effector_link = body->handLink(side);
      human.arms.push_back(arm);
    }
    PlanMechanism robot_mechanism;
    robot_mechanism.name = "robot";
    robot_mechanism.kind = MechanismKind::kRobot;
    PlanArm robot_arm;
    robot_arm.name = "robot";
    robot_arm.effector = "gripper";
    for (int v = 0; v < robot->dof(); ++v) {
      robot_mechanism.variable_names.push_back(robot->joint(robot->jointOfVariable(v)).name);
      robot_arm.arm_variables.push_back(v);
    }
    robot_arm.effector_link = robot->linkCount() - 1;
    robot_mechanism.arms.push_back(robot_arm);
    plan.mechanisms = {human, robot_mechanism};
    plan.objects = {"glasses"};

    // Human arm configurations (HumanArm joint order: yaw, elevation, humeral, elbow,
    // pronation, flexion, deviation).
    auto humanQ = [&](std::vector<double> right, double swivel, double fingers) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.dof());
      const std::vector<double> left = {0.2, 0.35, 0.0, 0.6, 0.0, 0.0, 0.0};
      for (size_t j = 0; j < 7; ++j) {
        q[body->armVariables(ArmSide::kLeft)[j]] = left[j];
        q[body->armVariables(ArmSide::kRight)[j]] = right[j];
      }
      for (int v : body->handVariables(ArmSide::kRight)) q[v] = fingers;
      q[body->swivelVariable()] = swivel;
      return tree.clampToLimits(q);
    };
    const Eigen::VectorXd robot_rest = Eigen::VectorXd::Zero(robot->dof());
    const double open = 0.05, closed = 0.7;
    const Eigen::VectorXd rest = humanQ({0.1, 0.3, 0.0, 0.5, 0.0, 0.0, 0.0}, 0.0, open);
    const Eigen::VectorXd via = humanQ({0.3, 0.8, 0.1, 1.0, 0.2, 0.1, 0.0}, 0.0, open);
    const Eigen::VectorXd reach = humanQ({0.5, 1.1, 0.2, 0.9, 0.3, 0.2, 0.05}, 0.0, open);
    Eigen::VectorXd reach_closed = reach;
    for (int v : body->handVariables(ArmSide::kRight)) reach_closed[v] = closed;
    const std::vector<Eigen::VectorXd> carry = {
        reach_closed, humanQ({0.6, 1.3, 0.3, 1.2, 0.4, 0.1, 0.0}, 0.1, closed),
        humanQ({0.7, 1.6, 0.2, 1.6, 0.5, 0.0, -0.1}, 0.25, closed),
        humanQ({0.5, 1.9, 0.0, 1.9, 0.6, -0.1, -0.1}, 0.35, closed),
        humanQ({0.4, 2.1, -0.2, 2.0, 0.7, -0.2, 0.0}, 0.4, closed)};
    const Eigen::Isometry3d resting = rightHand(reach) * hand_from_object;
    const Eigen::Isometry3d placed = rightHand(carry.back()) * hand_from_object;
    Eigen::VectorXd home = rest;
    home[body->swivelVariable()] = 0.4;

    const ArmGrasp right{0, 1, 0};
    auto waypoint = [&](const Eigen::VectorXd& qh, const Eigen::VectorXd& qr,
                        const Eigen::Isometry3d& object) {
      PlanWaypoint w;
      w.mechanism_q = {qh, qr};
      w.world_from_object = {object};
      return w;
    };
    auto restingOn = [](const char* support) {
      ObjectHold hold;
      hold.object = 0;
      hold.support = support;
      return hold;
    };
    auto heldBy = [](const ArmGrasp& arm) {
      ObjectHold hold;
      hold.object = 0;
      hold.holders = {arm};
      hold.grasp_id = 0;
      return hold;
    };
    PlanSegment reach_segment;
    reach_segment.kind = SegmentKind::kTransit;
    reach_segment.moving_arms = {right};
    reach_segment.holds = {restingOn("table")};
    reach_segment.path = {waypoint(rest, robot_rest, resting), waypoint(via, robot_rest, resting),
                          waypoint(reach_closed, robot_rest, resting)};
    PlanSegment carry_segment;
    carry_segment.kind = SegmentKind::kTransfer;
    carry_segment.moving_arms = {right};
    carry_segment.holds = {heldBy(right)};
    for (const Eigen::VectorXd& q : carry)
      carry_segment.path.push_back(waypoint(q, robot_rest, rightHand(q) * hand_from_object));
    PlanSegment return_segment;
    return_segment.kind = SegmentKind::kTransit;
    return_segment.moving_arms = {right};
    return_segment.holds = {restingOn("head")};
    return_segment.path = {waypoint(carry.back(), robot_rest, placed),
                           waypoint(home, robot_rest, placed)};
    PlanSegment robot_segment;
    robot_segment.kind = SegmentKind::kTransit;
    robot_segment.moving_arms = {ArmGrasp{1, 0, 0}};
    robot_segment.holds = return_segment.holds;
    Eigen::VectorXd r1 = robot_rest, r2 = robot_rest;
    r1 << 0.6, -0.4, 0.3, 0.2, 0.5, -0.3;
    r2 << 1.2, -0.2, 0.8, -0.4, 0.9, 0.6;
    robot_segment.path = {waypoint(home, robot_rest, placed), waypoint(home, r1, placed),
                          waypoint(home, r2, placed)};
    plan.segments = {reach_segment, carry_segment, return_segment, robot_segment};

    PlanEvent grasp;
    grasp.kind = PlanEvent::Kind::kGrasp;
    grasp.segment = 0;
    grasp.object = 0;
    grasp.arm = right;
    grasp.grasp_id = 0;
    grasp.effector_from_object = hand_from_object;
    PlanEvent release = grasp;
    release.kind = PlanEvent::Kind::kRelease;
    release.segment = 1;
    plan.events = {grasp, release};
  }
};

}  // namespace intent::planner::testing
