// The planning world of the shipped tasks, against facts stated outside the code: the table's
// top at 0.72 m (docs/assets.md), the rig's shoulder and head positions and hand axes
// (assets/human/human.rig.yaml), the arm6 URDF's joints and gripper, the scripts' sites and
// tasks.

#include "app/planning_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "app/human_model.hpp"
#include "app/model_cache.hpp"
#include "app/task_script.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
using planner::ArmSide;

const fs::path kTasks = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks";

LoadedShot load(const std::string& task) {
  return loadShot(compileTaskScript(kTasks / task));
}

const planner::KinematicTree& treeOf(const planner::ActorModel& actor) {
  return actor.human ? actor.human->tree() : *actor.robot_tree;
}

double lowestZ(const planner::ObjectModel& object) {
  double z = 1e9;
  for (const Eigen::Vector3d& v : object.mesh.vertices)
    z = std::min(z, (object.world_from_object * v).z());
  return z;
}

TEST(PlanningWorld, GlassesOnHeadScene) {
  const LoadedShot loaded = load("glasses_on_head.yaml");
  const planner::ManipulationProblem problem = buildManipulationProblem(loaded);
  // The chair turns with the human, so the table is the one static obstacle.
  ASSERT_EQ(problem.obstacles.size(), 1u);
  EXPECT_EQ(problem.obstacles[0].name, "table");
  ASSERT_TRUE(problem.obstacles[0].top_z_m);
  EXPECT_NEAR(*problem.obstacles[0].top_z_m, 0.72, 1e-3);  // docs/assets.md
  // The glasses lie on it.
  ASSERT_EQ(problem.objects.size(), 1u);
  EXPECT_NEAR(lowestZ(problem.objects[0]), *problem.obstacles[0].top_z_m, 1e-6);
  EXPECT_EQ(problem.objects[0].support, "table");
  EXPECT_EQ(problem.objects[0].grasps.grasps.size(), 174u);  // docs/grasp-sets.md

  ASSERT_EQ(problem.actors.size(), 1u);
  const planner::ActorModel& human = problem.actors[0];
  ASSERT_TRUE(human.human);
  EXPECT_EQ(human.info.arms.size(), 2u);
  EXPECT_EQ(human.info.swivel_variable, human.human->swivelVariable());
  EXPECT_EQ(human.contact_links.size(), 2u);
  // Shoulders where the rig's upper-arm bones start: left (-0.025, 0.185, 1.06) in the model
  // frame, which is the world frame here (the actor stands at the origin facing +X).
  const planner::KinematicTree& tree = treeOf(human);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(tree.dof());
  const Eigen::Vector3d left_shoulder =
      (human.world_from_base * tree.linkPose(zero, tree.findLink("leftUpperArm"))).translation();
  EXPECT_LT((left_shoulder - Eigen::Vector3d(-0.025, 0.185, 1.06)).norm(), 1e-3) << left_shoulder;

  // The head site: the rig's head bone (-0.005, 0, 1.19) + the script's offset
  // (0.04785, 0, 0.0769); it turns with the swivel about the chair's vertical axis.
  ASSERT_EQ(problem.sites.size(), 1u);
  const planner::SiteModel& head = problem.sites[0];
  auto sitePosition = [&](double swivel) -> Eigen::Vector3d {  // a value: translation() of a temporary dangles
    Eigen::VectorXd q = zero;
    q[human.human->swivelVariable()] = swivel;
    return (human.world_from_base * tree.linkPose(q, head.link) * head.parent_from_site)
        .translation();
  };
  const Eigen::Vector3d at_rest(-0.005 + 0.04785, 0, 1.19 + 0.0769);
  EXPECT_LT((sitePosition(0) - at_rest).norm(), 1e-4) << sitePosition(0);
  const Eigen::Vector3d turned = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * at_rest;
  EXPECT_LT((sitePosition(0.5) - turned).norm(), 1e-4) << sitePosition(0.5);

  ASSERT_EQ(problem.tasks.size(), 1u);
  EXPECT_EQ(problem.tasks[0].verb, planner::TaskGoal::Verb::kPut);
  EXPECT_EQ(problem.tasks[0].site, 0);
  EXPECT_EQ(problem.tasks[0].object, 0);
}

TEST(PlanningWorld, TheHumanIsTheSkinnedAssetsSkeleton) {
  // The planner's human is buildHumanActor's (the rig app::bind poses for the renderer): at the
  // rest configuration every effector link sits exactly on its hand bone's rest frame (the
  // grasp files' frame: origin at the bone's head, the model's axes), so grasps are used as
  // given. human.rig.yaml: rightHand head (-0.025, -0.766, 1.06), leftHand (-0.025, 0.766, 1.06).
  const LoadedShot loaded = load("glasses_on_head.yaml");
  const planner::ManipulationProblem problem = buildManipulationProblem(loaded);
  const planner::ActorModel& human = problem.actors[0];
  const planner::KinematicTree& tree = treeOf(human);
  const HumanActor asset = buildHumanActor(loaded.shot.actors[0], *loaded.actors[0].model,
                                           &loaded.shot.props[1], loaded.props[1].model.get());
  EXPECT_EQ(tree.dof(), asset.model.human->tree().dof());
  EXPECT_LT((human.rest_q - asset.rig.bind_q).norm(), 1e-12);  // rest: arms_out = the rest pose
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const Eigen::Isometry3d world_from_effector =
        human.world_from_base * tree.linkPose(human.rest_q, human.human->effectorLink(side));
    const double y = side == ArmSide::kRight ? -0.766 : 0.766;
    EXPECT_LT((world_from_effector.translation() - Eigen::Vector3d(-0.025, y, 1.06)).norm(), 1e-5)
        << world_from_effector.translation().transpose();
    EXPECT_LT((world_from_effector.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-6);
  }
  // The grasps are the file's, untouched.
  const planner::Grasp& file_grasp = loaded.objects[0].grasps.grasps[0];
  const planner::Grasp& grasp = problem.objects[0].grasps.grasps[0];
  ASSERT_EQ(grasp.effectors.size(), file_grasp.effectors.size());
  EXPECT_TRUE(grasp.effectors[0].object_from_effector.isApprox(
      file_grasp.effectors[0].object_from_effector, 1e-15));
  // The collision bodies are the rig's capsules, and its self-contact pairs reach the scene.
  EXPECT_FALSE(human.self_contacts.empty());
  EXPECT_EQ(human.self_contacts.size(), asset.allowed_self_contacts.size());
}

TEST(PlanningWorld, ChessBoxRobot) {
  const LoadedShot loaded = load("chess_box.yaml");
  const planner::ManipulationProblem problem = buildManipulationProblem(loaded);
  ASSERT_EQ(problem.actors.size(), 2u);
  const planner::ActorModel& robot = problem.actors[1];
  ASSERT_TRUE(robot.robot_tree);
  EXPECT_EQ(robot.info.kind, planner::MechanismKind::kRobot);
  ASSERT_EQ(robot.info.arms.size(), 1u);
  const planner::PlanArm& arm = robot.info.arms[0];
  EXPECT_EQ(arm.effector, "gripper");
  EXPECT_EQ(robot.robot_tree->linkName(arm.effector_link), "tool");
  EXPECT_EQ(arm.arm_variables.size(), 6u);  // joint1..joint6
  ASSERT_EQ(arm.finger_variables.size(), 3u);
  for (int v : arm.finger_variables)
    EXPECT_NE(robot.info.variable_names[v].find("finger"), std::string::npos);
  // Contact links: palm and the three fingers (and the tool frame), not the wrist.
  std::vector<std::string> contact;
  for (int link : robot.contact_links[0]) contact.push_back(robot.robot_tree->linkName(link));
  for (const char* name : {"gripper_palm", "finger1", "finger2", "finger3"})
    EXPECT_NE(std::find(contact.begin(), contact.end(), name), contact.end()) << name;
  EXPECT_EQ(std::find(contact.begin(), contact.end(), "link6"), contact.end());
  // Every URDF link with a <collision> has its mesh: base, 6 links, palm, 3 fingers.
  EXPECT_EQ(robot.links.size(), 11u);
  // The robot stands at (1.27, 0, 0) turned 180 deg: its tool at the zero configuration is
  // straight above the base, at the URDF's chain height 0.4 + 0.2604 + 0.4318 + 0.23 + 0.2018
  // + 0.056 + 0.095 = 1.675 m, offset sideways by the shoulder offset -0.15005 (turned: +0.15005).
  const Eigen::Vector3d tool =
      (robot.world_from_base * robot.robot_tree->linkPose(robot.rest_q, arm.effector_link))
          .translation();
  EXPECT_LT((tool - Eigen::Vector3d(1.27 - 0.0203, 0.15005, 1.675)).norm(), 1e-6) << tool;
  // Three-arm grasps exist in the set (docs/grasp-sets.md: 324).
  const auto& grasps = problem.objects[0].grasps.grasps;
  EXPECT_EQ(std::count_if(grasps.begin(), grasps.end(),
                          [](const planner::Grasp& g) { return g.effectors.size() == 3; }),
            324);
}

TEST(PlanningWorld, AssetsAreReadOnce) {
  // chess_box: table, chair, human, chess box, and the robot's collision STLs (base, link1-6,
  // palm, one shared finger mesh): 4 + 9 distinct files, each read once in the whole run: the
  // compiler measures the table's top, the box's size and the human's skeleton through the
  // shot's cache, and loadShot takes those same models from it.
  Shot shot = compileTaskScript(kTasks / "chess_box.yaml");
  ASSERT_TRUE(shot.models);
  const std::shared_ptr<const engine::Model> table = shot.models->find(shot.props[0].asset);
  const std::shared_ptr<const engine::Model> human = shot.models->find(shot.actors[0].asset);
  ASSERT_TRUE(table);  // read by the compiler for the support's top
  ASSERT_TRUE(human);  // read by the compiler for the bones map
  const int compiled = shot.models->count();
  const LoadedShot loaded = loadShot(std::move(shot));
  EXPECT_EQ(loaded.props[0].model.get(), table.get());  // not read again
  EXPECT_EQ(loaded.actors[0].model.get(), human.get());
  EXPECT_EQ(loaded.models_read, 13);
  EXPECT_LT(compiled, 13);
  // The URDF is the compiler's parse.
  ASSERT_TRUE(loaded.shot.actors[1].robot);
  EXPECT_EQ(loaded.actors[1].robot->joints.size(), loaded.shot.actors[1].robot->joints.size());
  // Props and objects share nothing; the three fingers share one mesh file.
  EXPECT_EQ(loaded.actors[1].collision.size(), 11u);
}

TEST(PlanningWorld, BarSwapMovesToASite) {
  const planner::ManipulationProblem problem = buildManipulationProblem(load("bar_swap.yaml"));
  ASSERT_EQ(problem.tasks.size(), 1u);
  EXPECT_EQ(problem.tasks[0].verb, planner::TaskGoal::Verb::kMove);
  ASSERT_GE(problem.tasks[0].site, 0);
  const planner::SiteModel& site = problem.sites[static_cast<size_t>(problem.tasks[0].site)];
  EXPECT_EQ(site.actor, -1);
  EXPECT_LT((site.parent_from_site.translation() - Eigen::Vector3d(0.45, 0, 0.95)).norm(), 1e-12);
}

}  // namespace
}  // namespace intent::app
