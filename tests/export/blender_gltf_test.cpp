// Blender (Debian's, headless) imports Intent's exports and its evaluated world positions of
// both hands and the carried object match the Animation within 1 mm at 6 sampled frames
// (the BVH import: blender_bvh_test.cpp). Label `export` (needs blender and python3-numpy,
// which scripts/setup installs). ~10 s per import.
#include <gtest/gtest.h>

#include <regex>

#include "engine/export/gltf_writer.hpp"
#include "tests/engine/export/synthetic_shot.hpp"
#include "tests/export/blender_positions.hpp"
#include "tests/export/planned_task.hpp"

namespace intent {
namespace {

using engine::testing::SyntheticShot;

void expectGltfMatches(engine::KeyMode keys, const char* name) {
  const SyntheticShot shot;
  engine::GltfExportSettings settings;
  settings.keys = keys;
  const std::string file = ::testing::TempDir() + "/" + name;
  engine::writeGltf(file, shot.models, shot.instances, shot.animation, settings);
  // Blender's glTF importer keys t x fps: Intent frame f (t = (f - 1) / fps) is frame f - 1.
  std::vector<int> blender_frames;
  for (int f : kFrames) blender_frames.push_back(f - 1);
  std::string output;
  auto got = blenderPositions(file, blender_frames, "leftHand,rightHand,glasses", output);
  ASSERT_EQ(got["leftHand"].size(), kFrames.size()) << output;
  ASSERT_EQ(got["glasses"].size(), kFrames.size()) << output;
  for (size_t i = 0; i < kFrames.size(); ++i) {
    const int f = kFrames[i] - 1;
    EXPECT_LT((got["leftHand"][i] - shot.leftHand(f).cast<double>()).norm(), 1e-3)
        << "frame " << kFrames[i];
    EXPECT_LT((got["rightHand"][i] - shot.rightHand(f).cast<double>()).norm(), 1e-3)
        << "frame " << kFrames[i];
    EXPECT_LT((got["glasses"][i] - shot.objectPosition(f).cast<double>()).norm(), 1e-3)
        << "frame " << kFrames[i];
  }
  // The events arrive as custom properties of the object.
  EXPECT_NE(output.find("\"glasses:intent_event_01\": {"), std::string::npos) << output;
  EXPECT_NE(output.find("\"kind\": \"grasp\""), std::string::npos) << output;
}

TEST(BlenderImport, GlbBakedMatchesTheAnimation) {
  expectGltfMatches(engine::KeyMode::kBaked, "blender_baked.glb");
}

TEST(BlenderImport, GlbSparseMatchesTheAnimation) {
  expectGltfMatches(engine::KeyMode::kSparse, "blender_sparse.glb");
}

// The shipped task that plans (place_glasses), exported by `intent export --plan`: Blender's
// hand bones and glasses against Intent's own bound Animation of the same plan (the one the
// renderer draws; tests/app/bind_planned_shot_test.cpp ties it to the planner's effector
// poses), within 1 mm at six frames over the whole shot; the events with the timed frames.
void expectPlannedGltfMatches(const std::vector<std::string>& extra, const char* name) {
  const std::string file = testing::exportPlanned(name, extra);
  ASSERT_FALSE(file.empty());
  const app::ShotMotion& s = testing::plannedTask().motion;
  const std::vector<int> frames = testing::plannedFrames();
  std::vector<int> blender_frames;
  for (int f : frames) blender_frames.push_back(f - 1);  // glTF keys at t x fps
  std::string output;
  auto got = blenderPositions(file, blender_frames, "leftHand,rightHand,glasses", output);
  ASSERT_EQ(got["glasses"].size(), frames.size()) << output;
  ASSERT_EQ(got["leftHand"].size(), frames.size()) << output;
  const int human = s.scene.find("human"), glasses = s.scene.find("glasses");
  ASSERT_EQ(s.humans.size(), 1u);
  const int right = s.humans[0].rig.hand_node[0], left = s.humans[0].rig.hand_node[1];
  double worst = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int f = frames[i] - 1;
    const std::vector<Eigen::Affine3f> nodes =
        engine::animatedNodeWorld(s.scene.models, s.scene.instances, human, s.animation, f);
    const Eigen::Vector3d expected[3] = {
        nodes[static_cast<size_t>(left)].translation().cast<double>(),
        nodes[static_cast<size_t>(right)].translation().cast<double>(),
        engine::animatedPlacement(s.scene.instances, glasses, s.animation, f)
            .translation()
            .cast<double>()};
    const Eigen::Vector3d actual[3] = {got["leftHand"][i], got["rightHand"][i], got["glasses"][i]};
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((actual[k] - expected[k]).norm(), 1e-3) << "frame " << frames[i] << " item " << k;
      worst = std::max(worst, (actual[k] - expected[k]).norm());
    }
  }
  // The motion is not trivial: the right hand travels between the sampled frames.
  EXPECT_GT((got["rightHand"].front() - got["rightHand"][frames.size() / 2]).norm(), 0.05);
  std::printf("%s: Blender vs Intent, worst %.3g m over %zu frames\n", name, worst, frames.size());
  // The grasp and the release, with the timed frames, on the glasses.
  ASSERT_GE(s.animation.events.size(), 2u);
  EXPECT_NE(output.find("\"glasses:intent_event_01\": {"), std::string::npos) << output;
  EXPECT_NE(output.find("\"glasses:intent_event_02\": {"), std::string::npos) << output;
  EXPECT_NE(output.find("\"frame\": " + std::to_string(s.animation.events[0].frame)),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("\"kind\": \"release\""), std::string::npos) << output;
}

TEST(BlenderImport, PlannedTaskGlbBakedMatchesIntentsMotion) {
  expectPlannedGltfMatches({}, "blender_planned_baked.glb");
}

TEST(BlenderImport, PlannedTaskGlbSparseMatchesIntentsMotion) {
  expectPlannedGltfMatches({"--keys", "sparse"}, "blender_planned_sparse.glb");
}

}  // namespace
}  // namespace intent
