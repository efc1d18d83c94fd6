// Blender (Debian's, headless) imports Intent's exports and its evaluated world positions of
// both hands and the carried object match the Animation within 1 mm at 6 sampled frames
// (the BVH import: blender_bvh_test.cpp). Label `export` (needs blender and python3-numpy,
// which scripts/setup installs). ~10 s per import.
#include <gtest/gtest.h>

#include <regex>

#include "engine/export/gltf_writer.hpp"
#include "tests/engine/export/synthetic_shot.hpp"
#include "tests/export/blender_positions.hpp"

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

}  // namespace
}  // namespace intent
