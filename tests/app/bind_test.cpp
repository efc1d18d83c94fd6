// app::bind: a synthetic Motion (the right arm reaches, the fingers close, the chair turns and
// the hand carries the glasses) bound to glasses_on_head's scene. Applied the way the renderer
// applies an animation (track samples -> Pose::setLocal -> worldTransforms), the hand bone
// follows the planner's forward kinematics at every frame and the object's track is the
// Motion's object pose.

#include "app/bind.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "app/task_script.hpp"

namespace intent::app {
namespace {

using Eigen::Isometry3d;
using planner::ArmSide;

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kTasks = std::string(INTENT_SOURCE_DIR) + "/assets/tasks/";

TEST(Bind, HandBoneFollowsThePlannersForwardKinematicsAndTheObjectItsPose) {
  const LoadedShot loaded = loadShot(compileTaskScript(kTasks + "glasses_on_head.yaml"));
  const ShotScene scene = loadShotScene(loaded.shot);
  const std::vector<HumanBindingEntry> humans = humanBindings(loaded);
  ASSERT_EQ(humans.size(), 1u);
  const HumanRig& rig = humans[0].rig;
  const planner::HumanBody& body = *rig.body;

  planner::ManipulationProblem problem;
  const ActorSpec& spec = loaded.shot.actors[0];
  problem.actors.push_back(buildHumanActor(spec, *loaded.actors[0].model, &loaded.shot.props[1],
                                           loaded.props[1].model.get())
                               .model);
  const int glasses = scene.find("glasses");
  ASSERT_GE(glasses, 0);
  planner::ObjectModel object;
  object.name = "glasses";
  object.world_from_object = Isometry3d(
      scene.instances[static_cast<size_t>(glasses)].world_from_model.matrix().cast<double>());
  problem.objects.push_back(object);

  // Six frames: the right arm moves from the rest posture towards the table, fingers close to a
  // pinch-like curl, the swivel turns 20 deg; the object rides on the right hand.
  const planner::ActorModel& actor = problem.actors[0];
  const planner::KinematicTree& tree = actor.human->tree();
  Eigen::VectorXd q0 = actor.rest_q, q1 = actor.rest_q;
  const std::vector<int>& arm = body.armVariables(ArmSide::kRight);
  const double target[7] = {20 * kDeg, 60 * kDeg, 10 * kDeg, 70 * kDeg,
                            30 * kDeg, 10 * kDeg, 5 * kDeg};
  for (int j = 0; j < 7; ++j) q1[arm[j]] = target[j];
  for (int v : body.handVariables(ArmSide::kRight)) q1[v] = 0.5;
  q1[body.swivelVariable()] = 20 * kDeg;
  q1 = tree.clampToLimits(q1);
  const auto world_from_effector = [&](const Eigen::VectorXd& q) {
    return Isometry3d(actor.world_from_base * tree.linkPose(q, body.effectorLink(ArmSide::kRight)));
  };
  const Isometry3d effector_from_object =
      world_from_effector(q0).inverse() * problem.objects[0].world_from_object;
  planner::Motion motion;
  motion.fps = 24;
  const int frames = 6;
  for (int f = 0; f < frames; ++f) {
    const double s = f / double(frames - 1);
    planner::PlanWaypoint w;
    w.mechanism_q.push_back(q0 + s * (q1 - q0));
    w.world_from_object.push_back(world_from_effector(w.mechanism_q[0]) * effector_from_object);
    motion.samples.push_back(w);
    motion.times_s.push_back(f / motion.fps);
  }
  planner::TimedEvent grasp;
  grasp.event.kind = planner::PlanEvent::Kind::kGrasp;
  grasp.event.object = 0;
  grasp.event.arm = {0, 1, 0};  // the human's arms are [left, right]
  grasp.frame = 1;
  motion.events.push_back(grasp);

  const engine::Animation animation = bindMotion(scene, humans, problem, motion);
  ASSERT_EQ(animation.frame_count, frames);
  const int human = scene.find("human");
  const engine::Model& model = scene.models[static_cast<size_t>(scene.instances[human].model)];
  const Eigen::Affine3f rest_hand =
      engine::Pose(model).worldTransforms()[static_cast<size_t>(rig.hand_node[0])];
  Eigen::Affine3f node_from_bone = Eigen::Affine3f::Identity();
  node_from_bone.linear() = rest_hand.linear().transpose();  // bone axes = model axes at rest

  double worst_position = 0, worst_angle = 0, worst_object = 0;
  for (int f = 0; f < frames; ++f) {
    // The renderer's path: every node track into the pose, the instance track as placement.
    engine::Pose pose(model);
    Eigen::Affine3f world_from_model = scene.instances[human].world_from_model;
    for (const engine::AnimationTrack& t : animation.tracks) {
      ASSERT_EQ(static_cast<int>(t.samples.size()), frames);
      if (t.instance != human) continue;
      if (t.node < 0)
        world_from_model = t.samples[f].matrix();
      else
        pose.setLocal(t.node, t.samples[f].matrix());
    }
    const Eigen::Affine3f hand = world_from_model *
                                 pose.worldTransforms()[static_cast<size_t>(rig.hand_node[0])] *
                                 node_from_bone;
    const Isometry3d expected = world_from_effector(motion.samples[f].mechanism_q[0]);
    worst_position = std::max(worst_position,
                              (hand.translation().cast<double>() - expected.translation()).norm());
    worst_angle = std::max(
        worst_angle,
        Eigen::AngleAxisd(expected.linear().transpose() * hand.linear().cast<double>()).angle());
    for (const engine::AnimationTrack& t : animation.tracks)
      if (t.instance == glasses && t.node < 0)
        worst_object = std::max(worst_object, (t.samples[f].matrix().matrix().cast<double>() -
                                               motion.samples[f].world_from_object[0].matrix())
                                                  .cwiseAbs()
                                                  .maxCoeff());
  }
  std::printf("bound hand vs planner FK: worst %.3g m, %.3g deg; object track %.3g\n",
              worst_position, worst_angle / kDeg, worst_object);
  EXPECT_LT(worst_position, 0.5e-3);
  EXPECT_LT(worst_angle, 0.1 * kDeg);
  // Float storage of a pose about 1 m from the origin: a few 1e-7.
  EXPECT_LT(worst_object, 1e-5);
  // The hand moved (the check above is not trivially met at rest).
  EXPECT_GT((world_from_effector(q1).translation() - world_from_effector(q0).translation()).norm(),
            0.1);
  // The chair's turning node is animated, and the grasp event hangs the glasses on the hand.
  EXPECT_GE(rig.seat->node, 0);
  ASSERT_EQ(animation.events.size(), 1u);
  EXPECT_EQ(animation.events[0].parent_instance, human);
  EXPECT_EQ(animation.events[0].parent_node, rig.hand_node[0]);
  EXPECT_EQ(animation.events[0].effector, "right_hand");
}

}  // namespace
}  // namespace intent::app
