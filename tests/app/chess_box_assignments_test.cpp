// Grasp assignments of the shipped chess_box scene (the paper's Fig. 6; issue 10), as the
// planner poses them (app/planning_world, GraspAssigner): the scene is built so that the human
// and the robot must cooperate - on the table only the human's two-hand squeezes reach the box
// (the robot's gripper cannot take a handle 4.5 cm above the table top), at the lifted goal
// only three-arm grasps hold it (the middle of the box is beyond the seated reach) - and the
// three-arm grasps there exist only through the human arms' redundancy: their natural
// (Soechting-Flanders) postures put the forearms into the box's long faces, the elbows moved
// round their swivel circles clear it (GraspAssigner::enumerateGrasp, kSwivelAlternatives_rad).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <string>

#include "app/loaded_shot.hpp"
#include "app/planning_world.hpp"
#include "app/task_script.hpp"
#include "planner/manipulation/grasp_assignments.hpp"

namespace intent::app {
namespace {

struct ChessBox {
  LoadedShot loaded;
  planner::ManipulationProblem problem;
  planner::SceneState state;
  std::unique_ptr<planner::ManipulationScene> scene;
  std::unique_ptr<planner::GraspAssigner> assigner;
  int object = 0;

  ChessBox()
      : loaded(loadShot(compileTaskScript(std::string(INTENT_SOURCE_DIR) +
                                          "/assets/tasks/chess_box.yaml"))),
        problem(buildManipulationProblem(loaded)),
        state(planner::SceneState::initial(problem)) {
    object = problem.tasks.front().object;
    scene = std::make_unique<planner::ManipulationScene>(problem, object, state);
    assigner = std::make_unique<planner::GraspAssigner>(*scene);
  }
  Eigen::Isometry3d goal() const {
    return problem.sites[static_cast<size_t>(problem.tasks.front().site)].parent_from_site;
  }
  const std::string& family(const planner::PosedAssignment& p) const {
    return scene->grasps().grasps[static_cast<size_t>(p.assignment.grasp_id)].family;
  }
};

TEST(ChessBoxAssignments, OnTheTableOnlyTheHumansTwoHandSqueezesHold) {
  const ChessBox box;
  planner::CollisionContext context(box.scene->world());
  const Eigen::Isometry3d start = box.problem.objects[static_cast<size_t>(box.object)].world_from_object;
  planner::AssignmentCounts counts;
  const auto feasible = box.assigner->enumerate(context, start, &counts, nullptr,
                                                box.scene->findBody("table"));
  ASSERT_GE(feasible.size(), 1u) << counts.describe();
  for (const planner::PosedAssignment& p : feasible) {
    EXPECT_EQ(box.family(p), "two_hand_squeeze");
    EXPECT_EQ(p.scene_arms.size(), 2u);
  }
}

TEST(ChessBoxAssignments, AtTheLiftedGoalThreeArmGraspsHoldWithTheElbowsMovedOut) {
  const ChessBox box;
  planner::CollisionContext context(box.scene->world());
  const Eigen::Isometry3d goal = box.goal();
  planner::AssignmentCounts counts;
  const auto feasible = box.assigner->enumerate(context, goal, &counts);
  ASSERT_GE(feasible.size(), 1u) << counts.describe();
  std::set<int> grasps;
  for (const planner::PosedAssignment& p : feasible) {
    EXPECT_EQ(box.family(p), "hands_and_gripper");
    ASSERT_EQ(p.scene_arms.size(), 3u);
    grasps.insert(p.assignment.grasp_id);
    // Both human arms off their natural swivel (ik branch k + 1: kSwivelAlternatives_rad[k]),
    // by the same angle.
    int human_branch = -1;
    for (size_t e = 0; e < p.scene_arms.size(); ++e) {
      if (!box.scene->arms()[static_cast<size_t>(p.scene_arms[e])].human_ik) continue;
      EXPECT_GT(p.assignment.ik_branches[e], 0);
      if (human_branch >= 0) {
        EXPECT_EQ(p.assignment.ik_branches[e], human_branch);
      }
      human_branch = p.assignment.ik_branches[e];
    }
  }
  EXPECT_EQ(counts.swivel_alternatives, static_cast<int>(feasible.size()));
  // The same grasps with the natural postures collide: the forearms are in the box.
  for (const planner::PosedAssignment& p : feasible) {
    planner::PosedAssignment natural = p;
    for (size_t e = 0; e < p.scene_arms.size(); ++e) {
      const planner::SceneArm& arm = box.scene->arms()[static_cast<size_t>(p.scene_arms[e])];
      if (!arm.human_ik) continue;
      std::vector<Eigen::VectorXd> answers;
      ASSERT_TRUE(box.assigner
                      ->solveEffector(p.scene_arms[e],
                                      box.assigner->effectorTarget(p.assignment.grasp_id,
                                                                   static_cast<int>(e), goal),
                                      goal, Eigen::VectorXd(), answers)
                      .ok());
      natural.arm_q[e] = answers.front();
    }
    EXPECT_NE(box.assigner->checkCollision(context, natural, goal), planner::Infeasibility::kFeasible)
        << "grasp " << p.assignment.grasp_id;
  }
}

// A human arm on an alternative swivel continues on it: at the pose 2 cm nearer the human, the
// arm's IK answer nearest its posture (as the object path and GraspAssigner::track take it)
// moves every joint less than the object path's 0.2 rad continuity bound, and is not the
// natural posture there (the answers of a two-hand grasp's human arms are the natural posture
// and each alternative, GraspAssigner::solveArm; with the natural one alone, an elbows-out
// posture could only jump back to it).
TEST(ChessBoxAssignments, AnElbowsOutArmIsContinuedOnItsSwivel) {
  const ChessBox box;
  planner::CollisionContext context(box.scene->world());
  const Eigen::Isometry3d goal = box.goal();
  const auto feasible = box.assigner->enumerate(context, goal);
  ASSERT_GE(feasible.size(), 1u);
  Eigen::Isometry3d near = goal;
  near.translation().x() -= 0.02;
  int continued = 0;
  for (const planner::PosedAssignment& p : feasible)
    for (size_t e = 0; e < p.scene_arms.size(); ++e) {
      const int a = p.scene_arms[e];
      if (!box.scene->arms()[static_cast<size_t>(a)].human_ik) continue;
      std::vector<Eigen::VectorXd> answers, natural;
      ASSERT_TRUE(box.assigner
                      ->solveArm(a, p.assignment.grasp_id, static_cast<int>(e), near, p.arm_q[e],
                                 answers)
                      .ok());
      double jump = 1e9;
      const Eigen::VectorXd* nearest = nullptr;
      for (const Eigen::VectorXd& q : answers)
        if ((q - p.arm_q[e]).cwiseAbs().maxCoeff() < jump) {
          jump = (q - p.arm_q[e]).cwiseAbs().maxCoeff();
          nearest = &q;
        }
      EXPECT_LT(jump, 0.2) << "grasp " << p.assignment.grasp_id;
      ASSERT_TRUE(box.assigner
                      ->solveEffector(a,
                                      box.assigner->effectorTarget(p.assignment.grasp_id,
                                                                   static_cast<int>(e), near),
                                      near, Eigen::VectorXd(), natural)
                      .ok());
      EXPECT_GT((*nearest - natural.front()).cwiseAbs().maxCoeff(), 0.2);
      ++continued;
    }
  EXPECT_EQ(continued, 2 * static_cast<int>(feasible.size()));
}

}  // namespace
}  // namespace intent::app
