// Blender (Debian's, headless) imports Intent's BVH of the skeleton and its evaluated bone
// positions of both hands match the Animation within 1 mm at 6 sampled frames. Label
// `export` (needs blender, which scripts/setup installs). ~11 s.
#include <gtest/gtest.h>

#include "engine/export/bvh_writer.hpp"
#include "tests/engine/export/synthetic_shot.hpp"
#include "tests/export/blender_positions.hpp"
#include "tests/export/planned_task.hpp"

namespace intent {
namespace {

using engine::testing::SyntheticShot;

TEST(BlenderImport, BvhHandsMatchTheAnimation) {
  const SyntheticShot shot;
  const std::string file = ::testing::TempDir() + "/blender.bvh";
  engine::writeBvh(file, shot.models, shot.instances, shot.human, shot.animation);
  std::string output;
  auto got = blenderPositions(file, kFrames, "leftHand,rightHand", output);  // BVH frame f = f
  ASSERT_EQ(got["leftHand"].size(), kFrames.size()) << output;
  for (size_t i = 0; i < kFrames.size(); ++i) {
    const int f = kFrames[i] - 1;
    EXPECT_LT((got["leftHand"][i] - shot.leftHand(f).cast<double>()).norm(), 1e-3)
        << "frame " << kFrames[i];
    EXPECT_LT((got["rightHand"][i] - shot.rightHand(f).cast<double>()).norm(), 1e-3)
        << "frame " << kFrames[i];
  }
}

// `intent export place_glasses.yaml --plan plan.json -o FILE.bvh`: Blender's hand bones against
// Intent's bound Animation of the same plan within 1 mm at six frames over the shot.
TEST(BlenderImport, PlannedTaskBvhHandsMatchIntentsMotion) {
  const std::string file = testing::exportPlanned("blender_planned.bvh");
  ASSERT_FALSE(file.empty());
  const app::ShotMotion& s = testing::plannedTask().motion;
  const std::vector<int> frames = testing::plannedFrames();
  std::string output;
  auto got = blenderPositions(file, frames, "leftHand,rightHand", output);  // BVH frame f = f
  ASSERT_EQ(got["leftHand"].size(), frames.size()) << output;
  const int human = s.scene.find("human");
  const int right = s.humans.at(0).rig.hand_node[0], left = s.humans.at(0).rig.hand_node[1];
  for (size_t i = 0; i < frames.size(); ++i) {
    const int f = frames[i] - 1;
    const std::vector<Eigen::Affine3f> nodes =
        engine::animatedNodeWorld(s.scene.models, s.scene.instances, human, s.animation, f);
    EXPECT_LT((got["leftHand"][i] - nodes[static_cast<size_t>(left)].translation().cast<double>())
                  .norm(),
              1e-3)
        << "frame " << frames[i];
    EXPECT_LT(
        (got["rightHand"][i] - nodes[static_cast<size_t>(right)].translation().cast<double>())
            .norm(),
        1e-3)
        << "frame " << frames[i];
  }
  EXPECT_GT((got["rightHand"].front() - got["rightHand"][frames.size() / 2]).norm(), 0.05);
}

}  // namespace
}  // namespace intent
