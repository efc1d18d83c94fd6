// The shipped task that plans end to end (place_glasses), through the pipeline that `intent
// render` and `intent export` share (app/shot_motion: plan -> time -> bind). The bound
// engine::Animation, applied the way the renderer applies it (track samples ->
// Pose::setLocal -> worldTransforms), puts the holding hand on the planner's effector pose and
// the carried object on the hand's grasp within 1 mm at every frame of the carry; the object
// really moves; the frame count is the timed duration at the script's fps; grasp/release
// events carry the frames of the timed plan.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/shot_motion.hpp"
#include "tests/app/planned_place_glasses.hpp"

namespace intent::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using intent::testing::placeGlasses;


// World transform of (instance, node) at frame index f (0-based), the renderer's way.
Eigen::Affine3f boundWorld(const ShotMotion& s, int instance, int node, int f) {
  const engine::Model& model =
      s.scene.models[static_cast<size_t>(s.scene.instances[static_cast<size_t>(instance)].model)];
  engine::Pose pose(model);
  Eigen::Affine3f world_from_model = s.scene.instances[static_cast<size_t>(instance)].world_from_model;
  for (const engine::AnimationTrack& t : s.animation.tracks) {
    if (t.instance != instance) continue;
    if (t.node < 0)
      world_from_model = t.samples[static_cast<size_t>(f)].matrix();
    else
      pose.setLocal(t.node, t.samples[static_cast<size_t>(f)].matrix());
  }
  if (node < 0) return world_from_model;
  return world_from_model * pose.worldTransforms()[static_cast<size_t>(node)];
}

TEST(BindPlannedShot, FrameCountIsTheTimedDurationAtTheScriptsFps) {
  const ShotMotion& s = placeGlasses();
  ASSERT_TRUE(s.plan.status.ok()) << s.plan.status.message;
  EXPECT_EQ(s.loaded.shot.fps, 24);
  EXPECT_GT(s.motion.duration_s, 0.5);
  // Frame f is at t = (f - 1) / fps; the last frame is the first at or after the end.
  const int expected = static_cast<int>(std::ceil(s.motion.duration_s * s.loaded.shot.fps - 1e-9)) + 1;
  EXPECT_EQ(s.motion.frameCount(), expected);
  EXPECT_EQ(s.animation.frame_count, expected);
  EXPECT_EQ(s.animation.fps, 24);
  for (const engine::AnimationTrack& t : s.animation.tracks)
    EXPECT_EQ(static_cast<int>(t.samples.size()), expected);
  std::printf("place_glasses: %.3f s, %d frames at 24 fps, %zu tracks\n", s.motion.duration_s,
              expected, s.animation.tracks.size());
}

// During every transfer, the bound hand bone is at the planner's effector pose and the bound
// object at hand x the plan's grasp (effector_from_object of the grasp event), within 1 mm
// (the tolerance; float storage of poses ~1 m from the origin costs ~1e-7 m).
TEST(BindPlannedShot, HoldingHandStaysOnTheGraspAtEveryFrameOfTheCarry) {
  const ShotMotion& s = placeGlasses();
  ASSERT_TRUE(s.plan.status.ok()) << s.plan.status.message;
  const planner::ManipulationPlan& plan = s.plan;
  const int human = s.scene.find("human");
  ASSERT_GE(human, 0);
  ASSERT_EQ(s.humans.size(), 1u);
  const HumanRig& rig = s.humans[0].rig;
  const engine::Model& model =
      s.scene.models[static_cast<size_t>(s.scene.instances[static_cast<size_t>(human)].model)];
  const std::vector<Eigen::Affine3f> rest = engine::Pose(model).worldTransforms();

  int carried_frames = 0;
  double worst_hand = 0, worst_hand_angle = 0, worst_object = 0, worst_object_angle = 0;
  double travel = 0;
  for (size_t seg = 0; seg < plan.segments.size(); ++seg) {
    const planner::TimedSegment& timed = s.motion.segments[seg];
    for (const planner::ObjectHold& hold : plan.segments[seg].holds) {
      if (hold.holders.empty()) continue;
      const planner::ArmGrasp holder = hold.holders[0];
      // The grasp the holder took: its latest grasp event of this object before `seg`.
      const planner::PlanEvent* grasp = nullptr;
      for (const planner::PlanEvent& e : plan.events)
        if (e.kind == planner::PlanEvent::Kind::kGrasp && e.object == hold.object &&
            e.arm.mechanism == holder.mechanism && e.arm.arm == holder.arm &&
            e.segment < static_cast<int>(seg))
          grasp = &e;
      ASSERT_NE(grasp, nullptr) << "segment " << seg;
      const planner::ActorModel& actor = s.problem.actors[static_cast<size_t>(holder.mechanism)];
      ASSERT_TRUE(actor.human);
      const planner::PlanArm& arm = actor.info.arms[static_cast<size_t>(holder.arm)];
      const int hand_node = rig.hand_node[arm.effector == "left_hand" ? 1 : 0];
      // The bone frame: origin at the hand bone's head, axes = the model axes at rest.
      Eigen::Affine3f node_from_bone = Eigen::Affine3f::Identity();
      node_from_bone.linear() = rest[static_cast<size_t>(hand_node)].linear().transpose();
      const int object = s.scene.find(plan.objects[static_cast<size_t>(hold.object)]);
      ASSERT_GE(object, 0);
      const Eigen::Isometry3d object_from_model =
          s.problem.objects[static_cast<size_t>(hold.object)].world_from_object.inverse() *
          Eigen::Isometry3d(s.scene.instances[static_cast<size_t>(object)]
                                .world_from_model.matrix()
                                .cast<double>());
      Eigen::Vector3d first_position = Eigen::Vector3d::Zero();
      bool first = true;
      for (int f = 0; f < s.motion.frameCount(); ++f) {
        const double t = s.motion.times_s[static_cast<size_t>(f)];
        if (t < timed.start_s || t > timed.start_s + timed.duration_s) continue;
        ++carried_frames;
        const Eigen::VectorXd& q =
            s.motion.samples[static_cast<size_t>(f)].mechanism_q[static_cast<size_t>(holder.mechanism)];
        const Eigen::Isometry3d planned_effector =
            actor.world_from_base * actor.human->tree().linkPose(q, arm.effector_link);
        const Eigen::Isometry3d bound_hand(
            (boundWorld(s, human, hand_node, f) * node_from_bone).matrix().cast<double>());
        worst_hand = std::max(
            worst_hand, (bound_hand.translation() - planned_effector.translation()).norm());
        worst_hand_angle = std::max(
            worst_hand_angle,
            Eigen::AngleAxisd(planned_effector.linear().transpose() * bound_hand.linear()).angle());
        // The bound object against the bound hand carrying the grasp.
        const Eigen::Isometry3d bound_object =
            Eigen::Isometry3d(boundWorld(s, object, -1, f).matrix().cast<double>()) *
            object_from_model.inverse();
        const Eigen::Isometry3d on_grasp = bound_hand * grasp->effector_from_object;
        worst_object = std::max(worst_object,
                                (bound_object.translation() - on_grasp.translation()).norm());
        worst_object_angle = std::max(
            worst_object_angle,
            Eigen::AngleAxisd(on_grasp.linear().transpose() * bound_object.linear()).angle());
        if (first) first_position = bound_object.translation();
        first = false;
        travel = std::max(travel, (bound_object.translation() - first_position).norm());
      }
    }
  }
  std::printf(
      "carry: %d frames; bound hand vs planner effector %.3g m %.3g deg; bound object vs hand x "
      "grasp %.3g m %.3g deg; object travel %.3f m\n",
      carried_frames, worst_hand, worst_hand_angle / kDeg, worst_object, worst_object_angle / kDeg,
      travel);
  EXPECT_GT(carried_frames, 5);
  EXPECT_LT(worst_hand, 1e-3);
  EXPECT_LT(worst_hand_angle, 0.1 * kDeg);
  EXPECT_LT(worst_object, 1e-3);
  EXPECT_LT(worst_object_angle, 0.1 * kDeg);
  // The carried object really moves: the task moves the glasses (-0.27, 0.08) -> (-0.30, 0.25)
  // on the table, 0.17 m, and lifts them on the way.
  EXPECT_GT(travel, 0.1);
}

// The Animation's events are the timed plan's, at its frames, parented to the hand bone.
TEST(BindPlannedShot, GraspAndReleaseEventsAreOnTheTimedFrames) {
  const ShotMotion& s = placeGlasses();
  ASSERT_TRUE(s.plan.status.ok()) << s.plan.status.message;
  ASSERT_EQ(s.animation.events.size(), s.plan.events.size());
  ASSERT_EQ(s.motion.events.size(), s.plan.events.size());
  ASSERT_GE(s.plan.events.size(), 2u);
  const int human = s.scene.find("human");
  for (size_t e = 0; e < s.plan.events.size(); ++e) {
    const engine::AnimationEvent& ae = s.animation.events[e];
    const planner::TimedEvent& te = s.motion.events[e];
    EXPECT_EQ(ae.frame, te.frame);
    // The event's frame is the first at or after the end of its segment.
    const planner::TimedSegment& seg = s.motion.segments[static_cast<size_t>(te.event.segment)];
    EXPECT_NEAR(te.time_s, seg.start_s + seg.duration_s, 1e-9);
    EXPECT_GE(s.motion.times_s[static_cast<size_t>(te.frame - 1)], te.time_s - 1e-9);
    EXPECT_EQ(ae.parent_instance, human);
    EXPECT_EQ(ae.object_instance, s.scene.find("glasses"));
    EXPECT_EQ(ae.kind, te.event.kind == planner::PlanEvent::Kind::kGrasp
                           ? engine::AnimationEvent::Kind::kGrasp
                           : engine::AnimationEvent::Kind::kRelease);
  }
}

}  // namespace
}  // namespace intent::app
