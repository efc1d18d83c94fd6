// Blender (Debian's, headless) imports Intent's BVH of the skeleton and its evaluated bone
// positions of both hands match the Animation within 1 mm at 6 sampled frames. Label
// `export` (needs blender, which scripts/setup installs). ~11 s.
#include <gtest/gtest.h>

#include "engine/export/bvh_writer.hpp"
#include "tests/engine/export/synthetic_shot.hpp"
#include "tests/export/blender_positions.hpp"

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

}  // namespace
}  // namespace intent
