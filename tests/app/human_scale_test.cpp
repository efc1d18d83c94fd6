// A human actor's `scale`/`units` (issue 15): the skinned model is scaled at import and its rig
// file by the same factor (app/rig_file scaledRigFile), once; the planner's arm model (segment
// lengths, reach), the collision capsules, the bound skeleton the renderer and the exporters
// pose, and the skin all scale by exactly that factor. Through a task script too: the planning
// world, the bindings and the render scene see the scaled human, and the size warnings for an
// actor under 0.5 m or over 3 m still fire.
//
// Tolerances: the model is stored in single precision; positions up to ~2 m carry ~1e-7 m
// of rounding, so 1e-6 m on lengths and positions, 1e-6 relative on ratios.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "app/bind.hpp"
#include "app/human_model.hpp"
#include "app/plan_command.hpp"
#include "app/loaded_shot.hpp"
#include "app/planning_world.hpp"
#include "app/rig_file.hpp"
#include "app/shot_scene.hpp"
#include "app/task_script.hpp"
#include "planner/ik/human_arm_ik.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using planner::ArmSide;

const fs::path kAssets = fs::path(INTENT_SOURCE_DIR) / "assets";
constexpr double kLength = 1e-6;  // [m], see the file comment
constexpr double kFactor = 0.9;

struct Scaled {
  ActorSpec actor;
  PropSpec chair;
  engine::Model model, chair_model;
  HumanActor human;
};

Scaled buildAt(double scale) {
  Scaled s;
  s.actor.name = "human";
  s.actor.asset = kAssets / "human" / "human.glb";
  s.actor.swivel_seat = true;
  s.actor.arms = {"left", "right"};
  s.actor.seat_prop = "chair";
  s.actor.where = {"test.yaml", 1, 1};
  s.actor.scale = scale;
  s.chair.name = "chair";
  s.chair.asset = kAssets / "props" / "swivel_chair.glb";
  engine::ImportOptions options;
  options.scale = Eigen::Vector3f::Constant(static_cast<float>(scale));
  s.model = engine::loadModel(s.actor.asset, options);
  s.chair_model = engine::loadModel(s.chair.asset);
  s.human = buildHumanActor(s.actor, s.model, &s.chair, &s.chair_model);
  return s;
}

const Scaled& unscaled() {
  static const Scaled s = buildAt(1.0);
  return s;
}
const Scaled& scaled() {
  static const Scaled s = buildAt(kFactor);
  return s;
}

TEST(HumanScale, TheRigFileScalesItsLengthsOnly) {
  const RigFile rig = readRigFile(kAssets / "human" / "human.rig.yaml");
  const RigFile big = scaledRigFile(rig, 1.25);
  ASSERT_EQ(rig.bones.size(), big.bones.size());
  for (size_t i = 0; i < rig.bones.size(); ++i) {
    EXPECT_LT((big.bones[i].head - 1.25 * rig.bones[i].head).norm(), 1e-12);
    EXPECT_LT((big.bones[i].tail - 1.25 * rig.bones[i].tail).norm(), 1e-12);
    if (rig.bones[i].collision) {
      EXPECT_DOUBLE_EQ(big.bones[i].collision->radius_m, 1.25 * rig.bones[i].collision->radius_m);
      EXPECT_LT((big.bones[i].collision->a - 1.25 * rig.bones[i].collision->a).norm(), 1e-12);
    }
    for (size_t d = 0; d < rig.bones[i].dofs.size(); ++d) {  // angles and axes unchanged
      EXPECT_EQ(big.bones[i].dofs[d].min_rad, rig.bones[i].dofs[d].min_rad);
      EXPECT_EQ(big.bones[i].dofs[d].axis, rig.bones[i].dofs[d].axis);
    }
  }
  ASSERT_FALSE(rig.hands.empty());
  EXPECT_LT((big.hands[0].pinch_point - 1.25 * rig.hands[0].pinch_point).norm(), 1e-12);
  EXPECT_EQ(big.hands[0].palm_normal, rig.hands[0].palm_normal);
  EXPECT_DOUBLE_EQ(big.stature_m, 1.25 * rig.stature_m);
  ASSERT_TRUE(rig.chair);
  EXPECT_DOUBLE_EQ(big.chair->seat_height_m, 1.25 * rig.chair->seat_height_m);
  EXPECT_THROW(scaledRigFile(rig, 0.0), std::invalid_argument);
}

TEST(HumanScale, ArmSegmentsAndCapsulesScaleByTheFactor) {
  const HumanActor& a = unscaled().human;
  const HumanActor& b = scaled().human;
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const planner::HumanArmParameters& pa = a.rig.body->arm(side).parameters();
    const planner::HumanArmParameters& pb = b.rig.body->arm(side).parameters();
    EXPECT_NEAR(pb.upper_arm_length_m, kFactor * pa.upper_arm_length_m, kLength);
    EXPECT_NEAR(pb.forearm_length_m, kFactor * pa.forearm_length_m, kLength);
    EXPECT_NEAR(pb.hand_length_m, kFactor * pa.hand_length_m, kLength);
    EXPECT_GT(pa.upper_arm_length_m, 0.2);  // the rig's arm, not a degenerate one
  }
  ASSERT_EQ(a.capsules.size(), b.capsules.size());
  ASSERT_GT(a.capsules.size(), 20u);
  for (size_t i = 0; i < a.capsules.size(); ++i) {
    const planner::LinkCapsule &ca = a.capsules[i].second, &cb = b.capsules[i].second;
    EXPECT_EQ(a.capsules[i].first, b.capsules[i].first);
    EXPECT_NEAR(cb.radius_m, kFactor * ca.radius_m, kLength) << a.capsules[i].first;
    EXPECT_NEAR((cb.b - cb.a).norm(), kFactor * (ca.b - ca.a).norm(), kLength)
        << a.capsules[i].first;
  }
  EXPECT_NEAR(b.rig.bone_scale / a.rig.bone_scale, kFactor, 1e-6);  // float rest transforms
}

// The planner's arm: at the same joint angles the hand is kFactor as far from the shoulder, so
// the IK's reach is scaled; a pose the scaled reach cannot get to is refused.
TEST(HumanScale, TheIksReachScalesByTheFactor) {
  const planner::HumanBody& body_a = *unscaled().human.rig.body;
  const planner::HumanBody& body_b = *scaled().human.rig.body;
  std::mt19937 random(7);
  int solved = 0;
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const planner::HumanArm& arm_a = body_a.arm(side);
    const planner::HumanArm& arm_b = body_b.arm(side);
    const Vector3d shoulder_a = arm_a.parameters().parent_from_shoulder.translation();
    const Vector3d shoulder_b = arm_b.parameters().parent_from_shoulder.translation();
    EXPECT_LT((arm_b.parameters().parent_from_shoulder.linear() -
               arm_a.parameters().parent_from_shoulder.linear())
                  .norm(),
              1e-6);
    const planner::HumanArmIk ik_b(arm_b);
    for (int k = 0; k < 40; ++k) {
      Eigen::VectorXd q(planner::HumanArm::kDof);
      for (int j = 0; j < planner::HumanArm::kDof; ++j) {
        std::uniform_real_distribution<double> u(arm_a.tree().lowerLimits()[j],
                                                 arm_a.tree().upperLimits()[j]);
        q[j] = u(random);
      }
      const Isometry3d hand_a = arm_a.handPose(q), hand_b = arm_b.handPose(q);
      EXPECT_LT(((hand_b.translation() - shoulder_b) - kFactor * (hand_a.translation() - shoulder_a))
                    .norm(),
                kLength);
      EXPECT_LT((hand_b.linear() - hand_a.linear()).norm(), 1e-6);
      // The scaled IK reaches the scaled pose.
      planner::HumanArmIkSolution solution;
      if (ik_b.solve(hand_b, solution).ok()) {
        ++solved;
        EXPECT_LT((arm_b.handPose(solution.q).translation() - hand_b.translation()).norm(), 1e-6);
      }
    }
    // Just beyond the scaled arm's full length, short of the unscaled one's: out of reach.
    const planner::HumanArmParameters& p = arm_b.parameters();
    const double full = p.upper_arm_length_m + p.forearm_length_m;  // to the wrist centre
    planner::HumanArmIkSolution solution;
    const Vector3d out = shoulder_b + Vector3d(side == ArmSide::kRight ? 1 : -1, 0, 0) *
                                          (full + 0.5 * (1 / kFactor - 1) * full);
    EXPECT_FALSE(planner::HumanArmIk(arm_b).solvePosition(out, solution).ok());
    const Vector3d out_a = shoulder_a + (out - shoulder_b);
    EXPECT_TRUE(planner::HumanArmIk(arm_a).solvePosition(out_a, solution).ok());
  }
  EXPECT_GT(solved, 20);
}

// The renderer's and the exporters' path: posed through poseHuman (the bone locals app::bind
// writes), every bone sits kFactor as far from the model origin, keeps the import scale, and
// the skinned mesh's bounds are kFactor the unscaled ones.
TEST(HumanScale, TheBoundSkeletonAndSkinScaleByTheFactor) {
  const Scaled& a = unscaled();
  const Scaled& b = scaled();
  Eigen::VectorXd q = a.human.rig.bind_q;
  ASSERT_EQ(q.size(), b.human.rig.bind_q.size());
  EXPECT_LT((q - b.human.rig.bind_q).norm(), 1e-6);  // the same rest posture
  // Some posture away from the rest pose: both arms and the fingers move.
  std::mt19937 random(3);
  const planner::KinematicTree& tree = a.human.rig.body->tree();
  for (int v = 0; v < tree.dof(); ++v) {
    if (v == a.human.rig.body->swivelVariable()) continue;
    std::uniform_real_distribution<double> u(tree.lowerLimits()[v], tree.upperLimits()[v]);
    q[v] = 0.5 * q[v] + 0.5 * u(random);
  }
  engine::Pose pose_a(a.model), pose_b(b.model);
  poseHuman(a.human.rig, a.model, q, pose_a);
  poseHuman(b.human.rig, b.model, q, pose_b);
  const auto world_a = pose_a.worldTransforms(), world_b = pose_b.worldTransforms();
  ASSERT_FALSE(a.human.rig.bones.empty());
  double moved = 0;
  const auto rest_a = engine::Pose(a.model).worldTransforms();
  for (const BoundBone& bone : a.human.rig.bones) {
    const size_t n = static_cast<size_t>(bone.node);
    const Vector3d pa = world_a[n].translation().cast<double>(),
                   pb = world_b[n].translation().cast<double>();
    EXPECT_LT((pb - kFactor * pa).norm(), 1e-5) << bone.bone;  // float posing: ~1e-6 relative
    moved = std::max(moved, (pa - rest_a[n].translation().cast<double>()).norm());
    const Eigen::Vector3f norms = world_b[n].linear().colwise().norm();
    EXPECT_NEAR(norms.x(), kFactor, 1e-5) << bone.bone;
    EXPECT_NEAR(norms.z(), kFactor, 1e-5) << bone.bone;
    // The bone frame's rotation is the same.
    EXPECT_LT((Eigen::Matrix3f(world_b[n].rotation()) - Eigen::Matrix3f(world_a[n].rotation()))
                  .norm(),
              1e-4f)
        << bone.bone;
  }
  EXPECT_GT(moved, 0.05);  // the posture is not the rest pose
  const Eigen::AlignedBox3f box_a = engine::modelBounds(a.model, world_a);
  const Eigen::AlignedBox3f box_b = engine::modelBounds(b.model, world_b);
  EXPECT_LT((box_b.min() - kFactor * box_a.min()).norm(), 1e-5f);
  EXPECT_LT((box_b.max() - kFactor * box_a.max()).norm(), 1e-5f);
}

std::string writeScript(const std::string& name, const std::string& human_line) {
  const fs::path dir = fs::temp_directory_path() / ("intent_human_scale_" + name);
  fs::create_directories(dir);
  const fs::path script = dir / (name + ".yaml");
  std::ofstream(script) << "props:\n"
                        << "  - {name: chair, asset: " << (kAssets / "props" / "swivel_chair.glb")
                        << "}\n"
                        << "actors:\n"
                        << "  - {name: human, asset: " << (kAssets / "human" / "human.glb")
                        << ", seat: {swivel: true, prop: chair}" << human_line << "}\n";
  return script.string();
}

// A script's `scale` reaches the planning world, the bindings and the render scene.
TEST(HumanScale, AScriptsScaleReachesPlannerBindingAndRenderer) {
  const LoadedShot one = loadShot(compileTaskScript(writeScript("one", "")));
  const LoadedShot loaded = loadShot(compileTaskScript(writeScript("scaled", ", scale: 0.9")));
  const LoadedShot cm = loadShot(compileTaskScript(writeScript("units", ", units: cm")));
  ASSERT_EQ(loaded.shot.actors.size(), 1u);
  EXPECT_DOUBLE_EQ(loaded.shot.actors[0].scale, 0.9);
  EXPECT_DOUBLE_EQ(cm.shot.actors[0].scale, 0.01);
  EXPECT_LT((loaded.shot.actors[0].size_m - kFactor * one.shot.actors[0].size_m).norm(), 1e-5);
  const planner::ManipulationProblem p1 = buildManipulationProblem(one);
  const planner::ManipulationProblem p2 = buildManipulationProblem(loaded);
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft})
    EXPECT_NEAR(p2.actors[0].human->arm(side).parameters().forearm_length_m,
                kFactor * p1.actors[0].human->arm(side).parameters().forearm_length_m, kLength);
  const std::vector<HumanBindingEntry> bindings = humanBindings(loaded);
  ASSERT_EQ(bindings.size(), 1u);
  EXPECT_NEAR(bindings[0].rig.bone_scale, 0.9, 1e-6);
  const ShotScene scene = loadShotScene(loaded);
  bool found = false;
  for (size_t i = 0; i < scene.instances.size(); ++i)
    if (scene.instances[i].name == "human") {
      found = true;
      EXPECT_EQ(scene.models[i].user_scale, Eigen::Vector3f::Constant(0.9f));
    }
  EXPECT_TRUE(found);
}

TEST(HumanScale, ActorsOutsideAPersonsHeightAreWarnedAbout) {
  auto warnings = [](const std::string& name, const std::string& line) {
    const Shot shot = compileTaskScript(writeScript(name, line));
    int tall = 0;
    for (const auto& w : shot.warnings)
      if (w.message.find("for a person: check its scale or units") != std::string::npos) ++tall;
    return tall;
  };
  EXPECT_EQ(warnings("plain", ""), 0);
  EXPECT_EQ(warnings("tiny", ", units: cm"), 1);   // 1/100 of the asset
  EXPECT_EQ(warnings("small", ", scale: 0.3"), 1);  // under 0.5 m
  EXPECT_EQ(warnings("giant", ", scale: 2.5"), 1);  // over 3 m
}

// place_glasses (the shipped scene that plans) with its human scaled: the script written with
// absolute asset paths and `scale` on the human.
std::string scaledPlaceGlasses(const std::string& scale) {
  std::ifstream in(kAssets / "tasks" / "place_glasses.yaml");
  std::ostringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  for (size_t at = yaml.find("../"); at != std::string::npos; at = yaml.find("../", at))
    yaml.replace(at, 3, kAssets.string() + "/");
  const std::string rest = "    rest: arms_out\n";
  yaml.replace(yaml.find(rest), rest.size(), rest + "    scale: " + scale + "\n");
  const fs::path dir = fs::temp_directory_path() / "intent_human_scale_place_glasses";
  fs::create_directories(dir);
  const fs::path script = dir / ("place_glasses_" + scale + ".yaml");
  std::ofstream(script) << yaml;
  return script.string();
}

// A scaled human still plans place_glasses (its grasp set is made for the unscaled hand: at
// 1.03 the pinch pads are ~2.5 mm off and the grasps still hold; from 1.04 none is feasible,
// docs/task-scripts.md), and check says the set was made for the unscaled hand.
TEST(HumanScale, AScaledHumanPlansPlaceGlassesAndIsToldAboutItsGraspSet) {
  const PlannedShot planned = planShot(scaledPlaceGlasses("1.03"), 1, 60.0);
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  EXPECT_DOUBLE_EQ(planned.loaded.shot.actors[0].scale, 1.03);
  EXPECT_EQ(planned.plan.events.size(), 2u);  // the grasp and the release
  auto handWarnings = [](const Shot& shot) {
    int n = 0;
    for (const auto& w : shot.warnings)
      n += w.message.find("are made for its unscaled hand") != std::string::npos;
    return n;
  };
  EXPECT_EQ(handWarnings(planned.loaded.shot), 1);
  EXPECT_EQ(handWarnings(compileTaskScript(kAssets / "tasks" / "place_glasses.yaml")), 0);
}

}  // namespace
}  // namespace intent::app
