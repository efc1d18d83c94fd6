// planManipulation on synthetic scenes built in code: a seated planner::HumanBody (capsule arms,
// box palms, capsule phalanges) at a table with a tall box on it, one-arm top grasps for either
// hand. Checks behaviour against geometry: the plan ends with the box where asked, every transfer
// keeps the box rigidly in the holding hand, a carry across the body needs a hand change, an
// unreachable goal fails naming the stage, the same seed gives the same plan.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/manipulation/grasp_assignments.hpp"
#include "planner/manipulation/manipulation_planner.hpp"

namespace intent::planner {
namespace {

constexpr double kTableTop = 0.72;
constexpr double kBoxHeight = 0.2;

LinkGeometrySpec capsule(int link, const std::string& name, double radius, double length) {
  LinkGeometrySpec spec;
  spec.link = link;
  spec.mesh = makeCapsuleMesh(name, radius, length);
  // makeCapsuleMesh runs along +z from the origin; the segments run along -z.
  spec.link_from_mesh.linear() =
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return spec;
}

// swivel_limit_rad: the chair turns within +- this (0: a fixed chair).
ActorModel makeHuman(double swivel_limit_rad) {
  HumanBodyParameters parameters;
  parameters.swivel_lower = -swivel_limit_rad;
  parameters.swivel_upper = swivel_limit_rad;
  auto body = std::make_shared<HumanBody>(parameters);
  const KinematicTree& tree = body->tree();
  ActorModel actor;
  actor.human = body;
  actor.info.name = "human";
  actor.info.kind = MechanismKind::kHuman;
  for (int v = 0; v < tree.dof(); ++v)
    actor.info.variable_names.push_back(tree.joint(tree.jointOfVariable(v)).name);
  actor.info.swivel_variable = body->swivelVariable();
  actor.world_from_base.translation() = Eigen::Vector3d(0, 0, 0.55);  // seat height
  actor.rest_q = Eigen::VectorXd::Zero(tree.dof());
  for (ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const bool right = side == ArmSide::kRight;
    const std::string p = right ? "right" : "left";
    PlanArm arm;
    arm.name = "human." + p;
    arm.effector = p + "_hand";
    arm.arm_variables = body->armVariables(side);
    arm.finger_variables = body->handVariables(side);
    arm.effector_link = body->handLink(side);
    actor.info.arms.push_back(arm);
    // Arms out to the side: the non-obstructive rest (Koga et al. Fig. 1).
    actor.rest_q[arm.arm_variables[HumanArm::kYaw]] = std::numbers::pi / 2;
    actor.rest_q[arm.arm_variables[HumanArm::kElevation]] = std::numbers::pi / 2;
    const HumanArm& human_arm = body->arm(side);
    actor.links.push_back(capsule(tree.findLink(p + "UpperArm"), p + "UpperArm", 0.045,
                                  human_arm.parameters().upper_arm_length_m - 0.05));
    actor.links.push_back(capsule(tree.findLink(p + "LowerArm"), p + "LowerArm", 0.035,
                                  human_arm.parameters().forearm_length_m - 0.03));
    LinkGeometrySpec palm;
    palm.link = body->handLink(side);
    palm.mesh = makeBoxMesh(p + "Palm", Eigen::Vector3d(0.025, 0.08, 0.09));
    palm.link_from_mesh.translation() = Eigen::Vector3d(0, 0, -0.055);
    actor.links.push_back(palm);
    std::vector<int> contacts{palm.link};
    const HandModel& hand = body->hand(side);
    for (const FingerSegment& segment : hand.segments()) {
      const std::string name = hand.tree().linkName(segment.link);
      const int link = tree.findLink(name);
      actor.links.push_back(capsule(link, name, segment.radius_m, segment.length_m));
      contacts.push_back(link);
    }
    actor.contact_links.push_back(contacts);
  }
  LinkGeometrySpec torso;
  torso.link = body->torsoLink();
  torso.mesh = makeBoxMesh("torso", Eigen::Vector3d(0.3, 0.2, 0.55));
  torso.link_from_mesh.translation() = Eigen::Vector3d(0, -0.02, 0.3);
  actor.links.push_back(torso);
  return actor;
}

// The box at (x, y) on the table. Grasps: the palm against the box's side, made from a natural
// reaching posture of each arm (so each is reachable), turned about the box's axis by -40 .. 40
// degrees in steps of 20.
ManipulationProblem makeProblem(double x, double y, double swivel_limit_rad = 2.0944) {
  ManipulationProblem problem;
  problem.actors.push_back(makeHuman(swivel_limit_rad));
  const ActorModel& human = problem.actors.front();
  ObstacleModel table;
  table.name = "table";
  table.mesh = makeBoxMesh("table", Eigen::Vector3d(1.4, 0.5, 0.04));
  table.world_from_prop.translation() = Eigen::Vector3d(0, 0.6, kTableTop - 0.02);
  table.top_z_m = kTableTop;
  problem.obstacles.push_back(table);
  ObjectModel box;
  box.name = "box";
  box.mesh = makeBoxMesh("box", Eigen::Vector3d(0.05, 0.05, kBoxHeight));
  // makeBoxMesh is centred: the box's frame is its centre.
  box.world_from_object.translation() = Eigen::Vector3d(x, y, kTableTop + kBoxHeight / 2);
  box.support = "table";
  box.grasps.object = "box";
  for (int a = 0; a < 2; ++a) {
    const PlanArm& arm = human.info.arms[a];
    Eigen::VectorXd q = human.rest_q;
    q[arm.arm_variables[HumanArm::kYaw]] = 0;
    q[arm.arm_variables[HumanArm::kElevation]] = 0.5;
    q[arm.arm_variables[HumanArm::kElbowFlexion]] = 0.9;
    const Eigen::Isometry3d hand =
        human.human->tree().linkPose(q, arm.effector_link, human.world_from_base);
    // The box on the palm's side (right palm faces the hand's -x, left palm its +x), 10 cm down
    // the hand.
    const double palm_side = a == 0 ? -1.0 : 1.0;
    const Eigen::Vector3d centre = hand * Eigen::Vector3d(palm_side * 0.04, 0, -0.1);
    const Eigen::Isometry3d object_from_hand = Eigen::Translation3d(-centre) * hand;
    for (int k = -2; k <= 2; ++k) {
      Grasp grasp;
      grasp.id = static_cast<int>(box.grasps.grasps.size());
      grasp.family = "palm";
      GraspEffector e;
      e.effector = arm.effector;
      e.object_from_effector =
          Eigen::AngleAxisd(k * 20.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) *
          object_from_hand;
      e.posture = "open";
      grasp.effectors.push_back(e);
      box.grasps.grasps.push_back(grasp);
    }
  }
  problem.objects.push_back(box);
  return problem;
}

// A wide box held between both palms: two-arm grasps made from the same natural posture of
// both arms, turned together about the box's axis by -20, 0, 20 degrees.
ManipulationProblem makeTwoArmProblem() {
  ManipulationProblem problem;
  problem.actors.push_back(makeHuman(2.0944));
  const ActorModel& human = problem.actors.front();
  ObstacleModel table;
  table.name = "table";
  table.mesh = makeBoxMesh("table", Eigen::Vector3d(1.4, 0.5, 0.04));
  table.world_from_prop.translation() = Eigen::Vector3d(0, 0.6, kTableTop - 0.02);
  table.top_z_m = kTableTop;
  problem.obstacles.push_back(table);
  std::vector<Eigen::Isometry3d> hands;
  for (int a = 0; a < 2; ++a) {
    const PlanArm& arm = human.info.arms[a];
    Eigen::VectorXd q = human.rest_q;
    q[arm.arm_variables[HumanArm::kYaw]] = -0.2;
    q[arm.arm_variables[HumanArm::kElevation]] = 0.5;
    q[arm.arm_variables[HumanArm::kElbowFlexion]] = 0.9;
    hands.push_back(human.human->tree().linkPose(q, arm.effector_link, human.world_from_base));
  }
  const Eigen::Vector3d right = hands[0] * Eigen::Vector3d(0, 0, -0.1);
  const Eigen::Vector3d left = hands[1] * Eigen::Vector3d(0, 0, -0.1);
  const Eigen::Vector3d centre = 0.5 * (right + left);
  const double width = (right - left).norm() - 0.04;  // palms 2 cm clear of the faces
  ObjectModel box;
  box.name = "wide_box";
  box.mesh = makeBoxMesh("wide_box", Eigen::Vector3d(width, 0.08, kBoxHeight));
  box.world_from_object.translation() = Eigen::Vector3d(0, centre.y(), kTableTop + kBoxHeight / 2);
  box.support = "table";
  box.grasps.object = "wide_box";
  for (int k = -1; k <= 1; ++k) {
    Grasp grasp;
    grasp.id = static_cast<int>(box.grasps.grasps.size());
    grasp.grasp_class = GraspClass::kTwoArm;
    grasp.family = "between_palms";
    for (int a = 0; a < 2; ++a) {
      GraspEffector e;
      e.effector = human.info.arms[a].effector;
      e.object_from_effector =
          Eigen::AngleAxisd(k * 20.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) *
          Eigen::Translation3d(-centre) * hands[a];
      e.posture = "open";
      grasp.effectors.push_back(e);
    }
    box.grasps.grasps.push_back(grasp);
  }
  problem.objects.push_back(box);
  return problem;
}

TaskGoal placeAt(double x, double y) {
  TaskGoal goal;
  goal.verb = TaskGoal::Verb::kPlace;
  goal.object = 0;
  goal.support = 0;
  goal.at_xy_m = Eigen::Vector2d(x, y - 0.6);  // in the table's frame
  goal.text = "place box on table";
  return goal;
}

ManipulationSettings fastSettings() {
  ManipulationSettings settings;
  settings.time_limit_s = 20;
  settings.object_path.cell_m = 0.03;
  return settings;
}

// The world pose of an arm's effector link at a waypoint.
Eigen::Isometry3d effectorPose(const ManipulationProblem& problem, const PlanWaypoint& w,
                               const ArmGrasp& arm) {
  const ActorModel& actor = problem.actors[arm.mechanism];
  return actor.human->tree().linkPose(
      w.mechanism_q[arm.mechanism], actor.info.arms[arm.arm].effector_link, actor.world_from_base);
}

TEST(GraspAssignments, EnumeratesReachableCollisionFreeAssignmentsWithReasons) {
  ManipulationProblem problem = makeProblem(0.1, 0.45);
  const SceneState state = SceneState::initial(problem);
  ManipulationScene scene(problem, 0, state);
  GraspAssigner assigner(scene);
  CollisionContext context(scene.world());
  AssignmentCounts counts;
  const BodyId table = scene.obstacleBody(0);
  const auto all =
      assigner.enumerate(context, problem.objects[0].world_from_object, &counts, nullptr, table);
  EXPECT_EQ(counts.grasps, 10);
  EXPECT_EQ(counts.arms, 2);
  ASSERT_GT(all.size(), 0u) << counts.describe();
  EXPECT_EQ(counts.feasible, static_cast<int>(all.size()));
  // Each reaches: the hand link lands on the grasp's pose (IK independent check by FK).
  for (const PosedAssignment& p : all) {
    const auto q = assigner.configuration(p, problem.objects[0].world_from_object);
    const int a = p.scene_arms.front();
    const Eigen::Isometry3d hand = scene.linkPose(0, q[0], scene.arms()[a].effector_link);
    const Eigen::Isometry3d target =
        assigner.effectorTarget(p.assignment.grasp_id, 0, problem.objects[0].world_from_object);
    EXPECT_LT((hand.translation() - target.translation()).norm(), 1e-6);
  }
  // Without the table allowed, no resting box posture is free: every one touches the table.
  AssignmentCounts strict;
  EXPECT_TRUE(assigner.enumerate(context, problem.objects[0].world_from_object, &strict).empty());
  EXPECT_GT(strict.collision_with["table"], 0);
  EXPECT_NE(strict.describe().find("in collision (table"), std::string::npos) << strict.describe();
}

TEST(ManipulationPlanner, PlacesTheBoxWithTheObjectRigidlyHeld) {
  ManipulationProblem problem = makeProblem(0.12, 0.45);
  problem.tasks.push_back(placeAt(0.0, 0.5));
  const ManipulationPlan plan = planManipulation(problem, fastSettings());
  ASSERT_TRUE(plan.status.ok()) << plan.status.message;
  ASSERT_FALSE(plan.segments.empty());
  // Ends with the box resting where asked.
  const Eigen::Isometry3d end = plan.segments.back().path.back().world_from_object[0];
  EXPECT_NEAR(end.translation().x(), 0.0, 1e-9);
  EXPECT_NEAR(end.translation().y(), 0.5, 1e-9);
  EXPECT_NEAR(end.translation().z(), kTableTop + kBoxHeight / 2, 1e-9);
  int transfers = 0;
  for (const PlanSegment& s : plan.segments) {
    for (std::size_t i = 1; i < s.path.size(); ++i) EXPECT_EQ(s.path[i - 1].mechanism_q.size(), 1u);
    if (s.kind != SegmentKind::kTransfer) {
      // The box does not move outside transfers.
      EXPECT_TRUE(s.path.front().world_from_object[0].isApprox(s.path.back().world_from_object[0]));
      continue;
    }
    ++transfers;
    ASSERT_FALSE(s.holds[0].holders.empty());
    const ArmGrasp holder = s.holds[0].holders.front();
    const Eigen::Isometry3d grip0 = effectorPose(problem, s.path.front(), holder).inverse() *
                                    s.path.front().world_from_object[0];
    for (const PlanWaypoint& w : s.path) {
      const Eigen::Isometry3d grip =
          effectorPose(problem, w, holder).inverse() * w.world_from_object[0];
      EXPECT_LT((grip.translation() - grip0.translation()).norm(), 1e-6);
    }
  }
  EXPECT_GE(transfers, 1);
  // Grasp before release, one of each at least.
  ASSERT_GE(plan.events.size(), 2u);
  EXPECT_EQ(plan.events.front().kind, PlanEvent::Kind::kGrasp);
  EXPECT_EQ(plan.events.back().kind, PlanEvent::Kind::kRelease);
  EXPECT_GT(plan.stats.collision_checks, 0);
  EXPECT_GT(plan.stats.ik_calls, 0);
}

TEST(ManipulationPlanner, CarryingAcrossTheBodyNeedsAHandChange) {
  // On a fixed chair, from the right to the left: neither hand reaches both ends.
  ManipulationProblem problem = makeProblem(0.3, 0.5, 0.0);
  problem.tasks.push_back(placeAt(-0.3, 0.5));
  {
    const SceneState state = SceneState::initial(problem);
    ManipulationScene scene(problem, 0, state);
    GraspAssigner assigner(scene);
    CollisionContext context(scene.world());
    for (const auto& p : assigner.enumerate(context, problem.objects[0].world_from_object, nullptr,
                                            nullptr, scene.obstacleBody(0)))
      ASSERT_EQ(scene.arms()[p.scene_arms.front()].effector, "right_hand");
  }
  const ManipulationPlan plan = planManipulation(problem, fastSettings());
  ASSERT_TRUE(plan.status.ok()) << plan.status.message;
  EXPECT_GE(plan.stats.regrasps, 1);
  bool left_held = false, right_held = false;
  for (const PlanEvent& e : plan.events)
    if (e.kind == PlanEvent::Kind::kGrasp) (e.arm.arm == 0 ? right_held : left_held) = true;
  EXPECT_TRUE(left_held && right_held);
  // During every regrasp some hand holds the box.
  for (const PlanSegment& s : plan.segments) {
    if (s.kind == SegmentKind::kRegrasp) {
      EXPECT_FALSE(s.holds[0].holders.empty());
    }
  }
}

TEST(ManipulationPlanner, WithoutRegraspPointsTheCarryAcrossFails) {
  // The same task with list resets switched off: the object path cannot be found, which shows
  // that the hand change above comes from the modified RPP's reset.
  ManipulationProblem problem = makeProblem(0.3, 0.5, 0.0);
  problem.tasks.push_back(placeAt(-0.3, 0.5));
  ManipulationSettings settings = fastSettings();
  settings.object_path.reset_lists = false;
  settings.time_limit_s = 5;
  const ManipulationPlan plan = planManipulation(problem, settings);
  ASSERT_FALSE(plan.status.ok());
  EXPECT_NE(plan.status.message.find("object path"), std::string::npos) << plan.status.message;
}

TEST(ManipulationPlanner, TwoHandsCarryTheWideBoxTogether) {
  ManipulationProblem problem = makeTwoArmProblem();
  TaskGoal lift;
  lift.verb = TaskGoal::Verb::kMove;
  lift.object = 0;
  lift.position_m = problem.objects[0].world_from_object.translation() + Eigen::Vector3d(0, 0, 0.1);
  lift.text = "move wide_box up";
  problem.tasks.push_back(lift);
  const ManipulationPlan plan = planManipulation(problem, fastSettings());
  ASSERT_TRUE(plan.status.ok()) << plan.status.message;
  const Eigen::Isometry3d end = plan.segments.back().path.back().world_from_object[0];
  EXPECT_LT((end.translation() - *lift.position_m).norm(), 1e-9);
  int transfers = 0;
  for (const PlanSegment& s : plan.segments) {
    if (s.kind != SegmentKind::kTransfer) continue;
    ++transfers;
    ASSERT_EQ(s.holds[0].holders.size(), 2u);  // both hands, all the way
    for (const ArmGrasp& holder : s.holds[0].holders) {
      const Eigen::Isometry3d grip0 = effectorPose(problem, s.path.front(), holder).inverse() *
                                      s.path.front().world_from_object[0];
      for (const PlanWaypoint& w : s.path) {
        const Eigen::Isometry3d grip =
            effectorPose(problem, w, holder).inverse() * w.world_from_object[0];
        EXPECT_LT((grip.translation() - grip0.translation()).norm(), 1e-6);
      }
    }
  }
  EXPECT_GE(transfers, 1);
  // The move ends holding: two grasps, no release.
  for (const PlanEvent& e : plan.events) EXPECT_EQ(e.kind, PlanEvent::Kind::kGrasp);
  EXPECT_EQ(plan.events.size(), 2u);
}

TEST(ManipulationPlanner, UnreachableGoalFailsNamingTheStage) {
  ManipulationProblem problem = makeProblem(0.12, 0.45);
  problem.tasks.push_back(placeAt(0.0, 0.84));  // the table's far edge: out of reach
  const ManipulationPlan plan = planManipulation(problem, fastSettings());
  ASSERT_FALSE(plan.status.ok());
  EXPECT_NE(plan.status.message.find("box: no feasible grasp at the goal on 'table'"),
            std::string::npos)
      << plan.status.message;
  EXPECT_TRUE(plan.segments.empty());
}

TEST(ManipulationPlanner, SameSeedSamePlan) {
  ManipulationProblem problem = makeProblem(0.12, 0.45);
  problem.tasks.push_back(placeAt(0.0, 0.5));
  ManipulationSettings settings = fastSettings();
  settings.seed = 7;
  const ManipulationPlan a = planManipulation(problem, settings);
  const ManipulationPlan b = planManipulation(problem, settings);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    ASSERT_EQ(a.segments[s].path.size(), b.segments[s].path.size());
    for (std::size_t i = 0; i < a.segments[s].path.size(); ++i)
      EXPECT_EQ(a.segments[s].path[i].mechanism_q[0], b.segments[s].path[i].mechanism_q[0]);
  }
}

}  // namespace
}  // namespace intent::planner
