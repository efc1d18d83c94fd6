// Self-tests of the independent plan validator on a hand-built world whose every pose is known:
// a SCARA-like robot (two revolute joints about z, a tool lowering along -z) over a table, a
// 4 cm cube resting on it. A correct pick-and-place plan passes; each way of breaking it
// (a waypoint driven into the table, a grasp released early, a drifting object, a joint past
// its limit, a missed goal, a regrasp with nobody holding, a thin wall crossed between two
// waypoints) is rejected with a message naming what broke.

#include "tests/validation/plan_validator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/collision/triangle_mesh.hpp"

namespace intent::validation {
namespace {

using planner::ArmGrasp;
using planner::ManipulationPlan;
using planner::ManipulationProblem;
using planner::PlanWaypoint;

constexpr double kTableTop = 0.2;   // table top height [m]
constexpr double kCube = 0.04;      // cube edge [m]
constexpr double kRodLength = 0.1;  // the tool's rod, below the tool origin [m]

std::shared_ptr<const planner::KinematicTree> scaraTree() {
  std::vector<planner::JointSpec> joints(3);
  joints[0].name = "joint1";
  joints[0].type = planner::JointType::kRevolute;
  joints[0].parent_link = 0;
  joints[0].child_link = 1;
  joints[0].origin = Eigen::Translation3d(0, 0, 0.5);
  joints[0].axis = Eigen::Vector3d::UnitZ();
  joints[0].lower = -M_PI;
  joints[0].upper = M_PI;
  joints[1] = joints[0];
  joints[1].name = "joint2";
  joints[1].parent_link = 1;
  joints[1].child_link = 2;
  joints[1].origin = Eigen::Translation3d(0.4, 0, 0);
  joints[1].lower = -2.5;
  joints[1].upper = 2.5;
  joints[2].name = "joint3";
  joints[2].type = planner::JointType::kPrismatic;
  joints[2].parent_link = 2;
  joints[2].child_link = 3;
  joints[2].origin = Eigen::Translation3d(0.3, 0, 0);
  joints[2].axis = -Eigen::Vector3d::UnitZ();
  joints[2].lower = 0;
  joints[2].upper = 0.3;
  return std::make_shared<const planner::KinematicTree>(
      std::vector<std::string>{"base", "link1", "link2", "tool"}, joints);
}

planner::LinkGeometrySpec box(int link, const std::string& name, const Eigen::Vector3d& size,
                              const Eigen::Vector3d& centre) {
  planner::LinkGeometrySpec spec;
  spec.link = link;
  spec.mesh = planner::makeBoxMesh(name, size);
  spec.link_from_mesh = Eigen::Translation3d(centre);
  return spec;
}

// The cube's mesh with its origin at the bottom centre (the grasp files' object frame).
planner::TriangleMesh cubeMesh() {
  planner::TriangleMesh mesh = planner::makeBoxMesh("cube", Eigen::Vector3d::Constant(kCube));
  for (Eigen::Vector3d& v : mesh.vertices) v.z() += 0.5 * kCube;
  return mesh;
}

ManipulationProblem makeProblem() {
  ManipulationProblem problem;
  planner::ActorModel robot;
  robot.robot_tree = scaraTree();
  robot.info.name = "robot";
  robot.info.kind = planner::MechanismKind::kRobot;
  robot.info.variable_names = {"joint1", "joint2", "joint3"};
  planner::PlanArm arm;
  arm.name = "robot";
  arm.effector = "gripper";
  arm.arm_variables = {0, 1, 2};
  arm.effector_link = 3;
  robot.info.arms.push_back(arm);
  robot.links.push_back(box(1, "link1", {0.4, 0.04, 0.04}, {0.2, 0, 0}));
  robot.links.push_back(box(2, "link2", {0.3, 0.04, 0.04}, {0.15, 0, 0}));
  robot.links.push_back(box(3, "rod", {0.02, 0.02, kRodLength}, {0, 0, -0.5 * kRodLength}));
  robot.rest_q = Eigen::Vector3d::Zero();
  robot.contact_links = {{3}};
  problem.actors.push_back(robot);

  planner::ObstacleModel table;
  table.name = "table";
  table.mesh = planner::makeBoxMesh("table", {1.0, 1.6, kTableTop});
  table.world_from_prop = Eigen::Translation3d(0.5, 0, 0.5 * kTableTop);
  table.top_z_m = kTableTop;
  problem.obstacles.push_back(table);

  planner::ObjectModel cube;
  cube.name = "cube";
  cube.mesh = cubeMesh();
  cube.world_from_object = Eigen::Translation3d(0.7, 0, kTableTop);
  cube.support = "table";
  planner::Grasp grasp;
  grasp.id = 0;
  planner::GraspEffector effector;
  effector.effector = "gripper";
  effector.object_from_effector = Eigen::Translation3d(0, 0, kCube + kRodLength);
  grasp.effectors.push_back(effector);
  cube.grasps.grasps.push_back(grasp);
  problem.objects.push_back(cube);

  planner::TaskGoal place;
  place.verb = planner::TaskGoal::Verb::kPlace;
  place.object = 0;
  place.support = 0;
  place.text = "place cube on table";
  problem.tasks.push_back(place);
  return problem;
}

// Tool pose at q (the tree's FK is what the validator uses for link poses too; the object
// poses of the plan are built from it so that the grasp is exact).
Eigen::Isometry3d toolPose(const Eigen::Vector3d& q) {
  return scaraTree()->linkPose(q, 3);
}

PlanWaypoint waypoint(const Eigen::Vector3d& q, const Eigen::Isometry3d& cube) {
  PlanWaypoint w;
  w.mechanism_q = {q};
  w.world_from_object = {cube};
  return w;
}

PlanWaypoint heldWaypoint(const Eigen::Vector3d& q) {
  return waypoint(
      q, toolPose(q) * Eigen::Isometry3d(Eigen::Translation3d(0, 0, -(kCube + kRodLength))));
}

const ArmGrasp kArm{0, 0, 0};

planner::ObjectHold resting() {
  planner::ObjectHold h;
  h.object = 0;
  h.support = "table";
  return h;
}

planner::ObjectHold held() {
  planner::ObjectHold h;
  h.object = 0;
  h.grasp_id = 0;
  h.holders = {kArm};
  return h;
}

// The correct plan: lower onto the cube, lift, swing 0.6 rad about joint 1 in two steps
// (a transfer in two segments), lower onto the table, release, lift the tool clear.
ManipulationPlan makePlan(const ManipulationProblem& problem) {
  ManipulationPlan plan;
  plan.mechanisms = {problem.actors[0].info};
  plan.objects = {"cube"};
  const Eigen::Isometry3d start = problem.objects[0].world_from_object;
  const double grip = 0.5 - (kTableTop + kCube + kRodLength);  // joint 3 at the grasp: 0.16

  planner::PlanSegment reach;
  reach.kind = planner::SegmentKind::kTransit;
  reach.task = 0;
  reach.moving_arms = {kArm};
  reach.assignment.grasp_id = 0;
  reach.assignment.arms = {kArm};
  reach.holds = {resting()};
  reach.path = {waypoint({0, 0, 0}, start), waypoint({0, 0, grip}, start)};

  planner::PlanSegment carry;
  carry.kind = planner::SegmentKind::kTransfer;
  carry.task = 0;
  carry.moving_arms = {kArm};
  carry.assignment = reach.assignment;
  carry.holds = {held()};
  // Object poses interpolate geodesically between waypoints while the cube swings on an arc
  // of radius 0.72 m: steps of 0.05 rad keep the chord within 0.72 x 0.05^2 / 8 = 0.23 mm of
  // it, inside the 0.5 mm drift bound.
  carry.path = {heldWaypoint({0, 0, grip})};
  for (int k = 0; k <= 12; ++k) carry.path.push_back(heldWaypoint({0.05 * k, 0, grip - 0.1}));

  planner::PlanSegment lower = carry;
  lower.path = {heldWaypoint({0.6, 0, grip - 0.1}), heldWaypoint({0.6, 0, grip})};

  planner::PlanSegment retreat;
  retreat.kind = planner::SegmentKind::kTransit;
  retreat.task = 0;
  retreat.moving_arms = {kArm};
  retreat.holds = {resting()};
  const Eigen::Isometry3d placed = lower.path.back().world_from_object[0];
  retreat.path = {waypoint({0.6, 0, grip}, placed), waypoint({0.6, 0, 0}, placed)};

  plan.segments = {reach, carry, lower, retreat};
  planner::PlanEvent grasp;
  grasp.kind = planner::PlanEvent::Kind::kGrasp;
  grasp.segment = 0;
  grasp.object = 0;
  grasp.arm = kArm;
  grasp.grasp_id = 0;
  planner::PlanEvent release = grasp;
  release.kind = planner::PlanEvent::Kind::kRelease;
  release.segment = 2;
  plan.events = {grasp, release};
  return plan;
}

bool mentions(const ValidationReport& report, const std::string& text) {
  for (const std::string& v : report.violations)
    if (v.find(text) != std::string::npos) return true;
  return false;
}

TEST(PlanValidator, AcceptsACorrectPickAndPlace) {
  const ManipulationProblem problem = makeProblem();
  const PlanValidator validator(problem);
  const ValidationReport report = validator.validate(makePlan(problem));
  EXPECT_TRUE(report.ok()) << report.summary();
  // Re-sampled at <= 1 mm: the swing alone moves the cube's far corner by ~0.6 x 0.72 m.
  EXPECT_GT(report.samples, 400);
  // The only drift is the chord of the swing: the cube's origin (0.7 m from the axis) between
  // waypoints 0.05 rad apart, 0.7 (1 - cos 0.025) = 0.219 mm.
  EXPECT_NEAR(report.max_drift_m, 0.7 * (1 - std::cos(0.025)), 2e-6);
}

TEST(PlanValidator, RejectsAWaypointMovedIntoTheTable) {
  const ManipulationProblem problem = makeProblem();
  ManipulationPlan plan = makePlan(problem);
  // One waypoint of the carry lowered 10 cm further: the held cube goes through the top.
  plan.segments[1].path[7] = heldWaypoint({0.3, 0, 0.26});
  const ValidationReport report = PlanValidator(problem).validate(plan);
  EXPECT_FALSE(report.ok());
  EXPECT_TRUE(mentions(report, "cube / table collide")) << report.summary();
}

TEST(PlanValidator, RejectsAGraspReleasedEarly) {
  const ManipulationProblem problem = makeProblem();
  ManipulationPlan plan = makePlan(problem);
  // The release happens at the end of the carry instead of after lowering: while the arm
  // lowers, nobody holds the cube, yet it moves (and it floats above the table).
  plan.events[1].segment = 1;
  plan.segments[2].holds = {resting()};
  const ValidationReport report = PlanValidator(problem).validate(plan);
  EXPECT_FALSE(report.ok());
  EXPECT_TRUE(mentions(report, "while no arm holds it")) << report.summary();
  EXPECT_TRUE(mentions(report, "from the top surface")) << report.summary();
}

TEST(PlanValidator, RejectsAHoldChangeWithoutAnEvent) {
  const ManipulationProblem problem = makeProblem();
  ManipulationPlan plan = makePlan(problem);
  plan.events.erase(plan.events.begin());  // grasped without a grasp event
  const ValidationReport report = PlanValidator(problem).validate(plan);
  EXPECT_TRUE(mentions(report, "changed without a grasp or release event")) << report.summary();
}

TEST(PlanValidator, RejectsADriftingObject) {
  const ManipulationProblem problem = makeProblem();
  ManipulationPlan plan = makePlan(problem);
  // 0.6 mm off the grasp at one waypoint: over the 0.5 mm bound.
  plan.segments[1].path[2].world_from_object[0].translation().z() += 6e-4;
  const ValidationReport report = PlanValidator(problem).validate(plan);
  EXPECT_TRUE(mentions(report, "drifts")) << report.summary();
  // 0.25 mm is within it (with the 0.23 mm chord of the swing beside it).
  plan = makePlan(problem);
  plan.segments[1].path[2].world_from_object[0].translation().z() += 2.5e-4;
  EXPECT_TRUE(PlanValidator(problem).validate(plan).ok());
}

TEST(PlanValidator, RejectsJointLimits) {
  const ManipulationProblem problem = makeProblem();
  ManipulationPlan plan = makePlan(problem);
  plan.segments[3].path[1].mechanism_q[0][2] = -0.01;  // the tool above its upper stop
  const ValidationReport report = PlanValidator(problem).validate(plan);
  EXPECT_TRUE(mentions(report, "joint3 = -0.010000 is outside [0.000000, 0.300000]"))
      << report.summary();
}

TEST(PlanValidator, RejectsAMissedGoalAndAFloatingPlacement) {
  ManipulationProblem problem = makeProblem();
  problem.tasks[0].at_xy_m = Eigen::Vector2d(0.7 * std::cos(0.6) - 0.5, 0.7 * std::sin(0.6));
  EXPECT_TRUE(PlanValidator(problem).validate(makePlan(problem)).ok());
  problem.tasks[0].at_xy_m->x() += 0.002;  // 2 mm from where the plan puts it
  const ValidationReport report = PlanValidator(problem).validate(makePlan(problem));
  EXPECT_TRUE(mentions(report, "from the requested spot on table")) << report.summary();
}

TEST(PlanValidator, RejectsARegraspWithNobodyHolding) {
  const ManipulationProblem problem = makeProblem();
  ManipulationPlan plan = makePlan(problem);
  plan.segments[3].kind = planner::SegmentKind::kRegrasp;
  const ValidationReport report = PlanValidator(problem).validate(plan);
  EXPECT_TRUE(mentions(report, "no arm holds the object during the regrasp")) << report.summary();
}

TEST(PlanValidator, FindsAThinWallBetweenTwoWaypoints) {
  ManipulationProblem problem = makeProblem();
  // A wall 2 mm thick across the arc of link 2 at 0.3 rad; one transit swings the empty arm
  // from 0 to 0.6 rad in a single step. Neither waypoint touches the wall (link 2 is 4 cm wide:
  // +-0.036 rad at 0.55 m); only the re-sampled sweep does.
  planner::ObstacleModel wall;
  wall.name = "wall";
  wall.mesh = planner::makeBoxMesh("wall", {0.03, 0.002, 0.03});
  wall.world_from_prop =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0.55, 0, 0.5);
  problem.obstacles.push_back(wall);
  ManipulationPlan plan = makePlan(problem);
  planner::PlanSegment swing = plan.segments[0];
  const Eigen::Isometry3d cube = problem.objects[0].world_from_object;
  swing.path = {waypoint({0, 0, 0}, cube), waypoint({0.6, 0, 0}, cube)};
  plan.segments = {swing};
  plan.events.clear();
  const ValidationReport report = PlanValidator(problem).validate(plan);
  EXPECT_TRUE(mentions(report, "link2 / wall collide")) << report.summary();
  // Checked at the waypoints alone, the same swing is clear.
  plan.segments[0].path = {waypoint({0, 0, 0}, cube), waypoint({0, 0, 0}, cube)};
  EXPECT_FALSE(mentions(PlanValidator(problem).validate(plan), "wall"));
  plan.segments[0].path = {waypoint({0.6, 0, 0}, cube), waypoint({0.6, 0, 0}, cube)};
  EXPECT_FALSE(mentions(PlanValidator(problem).validate(plan), "wall"));
}

TEST(PlanValidator, DisplacementBoundCoversEveryVertex) {
  // The resampling bound is certified: for random configuration pairs, no vertex of any link
  // body moves farther (measured by FK) than the bound.
  const ManipulationProblem problem = makeProblem();
  const PlanValidator validator(problem);
  const auto tree = scaraTree();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto random = [&] {
    Eigen::Vector3d q;
    for (int v = 0; v < 3; ++v)
      q[v] = tree->lowerLimits()[v] + unit(rng) * (tree->upperLimits()[v] - tree->lowerLimits()[v]);
    return q;
  };
  const Eigen::Isometry3d cube = problem.objects[0].world_from_object;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = random();
    const Eigen::Vector3d b = a + 0.01 * (random() - a);
    const double bound = validator.displacementBound(waypoint(a, cube), waypoint(b, cube));
    double actual = 0;
    for (const auto& link : problem.actors[0].links)
      for (const Eigen::Vector3d& v : link.mesh.vertices) {
        const Eigen::Vector3d pa = tree->linkPose(a, link.link) * link.link_from_mesh * v;
        const Eigen::Vector3d pb = tree->linkPose(b, link.link) * link.link_from_mesh * v;
        actual = std::max(actual, (pa - pb).norm());
      }
    EXPECT_GE(bound + 1e-12, actual) << "trial " << trial;
  }
}

}  // namespace
}  // namespace intent::validation
