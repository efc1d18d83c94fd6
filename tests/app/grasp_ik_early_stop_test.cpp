// The human-arm IK's early stop of a stuck final adjustment (HumanArmIkOptions::
// stall_after_iterations; issue 9's bench_grasps target) changes no answer: for every hand grasp
// of the shipped scenes' task objects, posed at the object's initial pose as the grasp assigner
// poses it (GraspAssigner::solveArm's torso-frame target), the IK with the early stop and the IK
// without it (stall_after_iterations = 0, the solver before the change) give the same status
// code and bit-identical joint values; the early stop only shortens refinements that end
// unsolved. The assigner is deterministic given its IK answers, so its assignments are the same.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "app/loaded_shot.hpp"
#include "app/planning_world.hpp"
#include "app/task_script.hpp"
#include "planner/manipulation/grasp_assignments.hpp"

namespace intent::app {
namespace {

struct Counts {
  int solved = 0, unsolved = 0, shortened = 0;
  long iterations_before = 0, iterations_after = 0;
};

Counts compareAt(const std::string& task) {
  const LoadedShot loaded = loadShot(
      compileTaskScript(std::string(INTENT_SOURCE_DIR) + "/assets/tasks/" + task + ".yaml"));
  const planner::ManipulationProblem problem = buildManipulationProblem(loaded);
  const int object = problem.tasks.front().object;
  const planner::SceneState state = planner::SceneState::initial(problem);
  const planner::ManipulationScene scene(problem, object, state);
  const planner::GraspAssigner assigner(scene);
  const Eigen::Isometry3d world_from_object = problem.objects[object].world_from_object;
  Counts counts;
  planner::HumanArmIkOptions before;
  before.stall_after_iterations = 0;
  const planner::HumanArmIkOptions after;  // the default: the early stop on
  EXPECT_GT(after.stall_after_iterations, 0);
  const auto& grasps = scene.grasps().grasps;
  for (int a = 0; a < static_cast<int>(scene.arms().size()); ++a) {
    const planner::SceneArm& arm = scene.arms()[a];
    if (!arm.human_ik) continue;
    const planner::ActorModel& actor = problem.actors[arm.mechanism];
    const planner::HumanArm& model = actor.human->arm(*arm.side);
    const planner::HumanArmIk ik_before(model, before), ik_after(model, after);
    for (int g = 0; g < static_cast<int>(grasps.size()); ++g)
      for (int e = 0; e < static_cast<int>(grasps[g].effectors.size()); ++e) {
        if (grasps[g].effectors[e].effector != arm.effector) continue;
        // GraspAssigner::solveArm's target.
        Eigen::VectorXd q = actor.rest_q;
        if (actor.info.swivel_variable >= 0)
          q[actor.info.swivel_variable] = scene.swivelFor(arm.mechanism, world_from_object);
        const Eigen::Isometry3d world_from_torso =
            scene.linkPose(arm.mechanism, q, actor.human->torsoLink());
        const Eigen::Isometry3d torso_from_hand =
            world_from_torso.inverse() * assigner.effectorTarget(g, e, world_from_object) *
            arm.tip_from_effector.inverse();
        planner::HumanArmIkSolution s0, s1;
        const planner::Status r0 = ik_before.solve(torso_from_hand, s0);
        const planner::Status r1 = ik_after.solve(torso_from_hand, s1);
        EXPECT_EQ(r0.code, r1.code) << task << " grasp " << g;
        if (r0.ok() && r1.ok()) {
          EXPECT_EQ(s0.q, s1.q) << task << " grasp " << g;  // bit-identical
          EXPECT_EQ(s0.refinement_iterations, s1.refinement_iterations);
          ++counts.solved;
        } else {
          ++counts.unsolved;
          counts.shortened += s1.refinement_iterations < s0.refinement_iterations;
        }
        counts.iterations_before += s0.refinement_iterations;
        counts.iterations_after += s1.refinement_iterations;
      }
  }
  std::printf("%s: %d solved, %d unsolved (%d shortened); refinement iterations %ld -> %ld\n",
              task.c_str(), counts.solved, counts.unsolved, counts.shortened,
              counts.iterations_before, counts.iterations_after);
  return counts;
}

TEST(GraspIkEarlyStop, ChangesNoAnswerOnTheShippedScenes) {
  for (const char* task : {"place_glasses", "glasses_on_head", "chess_box"}) {
    const Counts c = compareAt(task);
    EXPECT_GT(c.solved + c.unsolved, 100) << task;  // the grasps were posed
    EXPECT_GT(c.shortened, 0) << task;              // and the early stop did something
    EXPECT_LT(c.iterations_after, c.iterations_before) << task;
  }
}

// The same comparison on 2000 reachable hand poses of the shipped human's arms (random joint
// values within the limits, a wrist joint at its limit). (On these and on the scenes' grasps
// every final adjustment that runs ends unsolved: the answers found are the analytic ones.)
TEST(GraspIkEarlyStop, ChangesNoAnswerAtRandomReachableTargets) {
  const LoadedShot loaded = loadShot(compileTaskScript(
      std::string(INTENT_SOURCE_DIR) + "/assets/tasks/place_glasses.yaml"));
  const planner::ManipulationProblem problem = buildManipulationProblem(loaded);
  planner::HumanArmIkOptions before;
  before.stall_after_iterations = 0;
  const planner::HumanArmIkOptions after;
  std::mt19937 random(11);
  int refined = 0, solved = 0, shortened = 0;
  for (const planner::ArmSide side : {planner::ArmSide::kRight, planner::ArmSide::kLeft}) {
    const planner::HumanArm& arm = problem.actors[0].human->arm(side);
    const planner::HumanArmIk ik_before(arm, before), ik_after(arm, after);
    for (int k = 0; k < 1000; ++k) {
      Eigen::VectorXd q(planner::HumanArm::kDof);
      for (int j = 0; j < planner::HumanArm::kDof; ++j)
        q[j] = std::uniform_real_distribution<double>(arm.tree().lowerLimits()[j],
                                                      arm.tree().upperLimits()[j])(random);
      // A wrist joint at its limit: the boundary of the legal postures.
      const int wrist = planner::HumanArm::kPronation + k % 3;
      q[wrist] = k % 2 ? arm.tree().upperLimits()[wrist] : arm.tree().lowerLimits()[wrist];
      planner::HumanArmIkSolution s0, s1;
      const planner::Status r0 = ik_before.solve(arm.handPose(q), s0);
      const planner::Status r1 = ik_after.solve(arm.handPose(q), s1);
      EXPECT_EQ(r0.code, r1.code) << k;
      if (r0.ok() && r1.ok()) {
        EXPECT_EQ(s0.q, s1.q) << k;
        ++solved;
        refined += s0.refinement_iterations > 0;
      }
      shortened += s1.refinement_iterations < s0.refinement_iterations;
    }
  }
  std::printf("random targets: %d of 2000 solved, %d of them by the final adjustment; %d "
              "adjustments stopped early\n",
              solved, refined, shortened);
  EXPECT_GT(shortened, 20);
}

}  // namespace
}  // namespace intent::app
