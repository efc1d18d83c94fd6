#include "engine/export/gltf_writer.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <filesystem>

#include "tests/engine/export/synthetic_shot.hpp"

namespace intent::engine {
namespace {

using testing::SyntheticShot;

tinygltf::Model load(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                                         : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  EXPECT_TRUE(ok) << error;
  return model;
}

// Read back: the scene's clock, the events as node extras, weights normalised, LINEAR keys at
// t = (f - 1) / fps, and the baked key count.
TEST(GltfWriter, WritesTheShotAndItsEvents) {
  const SyntheticShot shot;
  for (const char* name : {"shot.glb", "shot.gltf"}) {
    const std::string path = ::testing::TempDir() + "/" + name;
    const GltfExportReport report = writeGltf(path, shot.models, shot.instances, shot.animation);
    EXPECT_EQ(report.bytes, std::filesystem::file_size(path));
    EXPECT_EQ(report.written_keys, report.baked_keys);
    const tinygltf::Model gltf = load(path);
    ASSERT_EQ(gltf.animations.size(), 1u);
    const tinygltf::Value& clock = gltf.scenes[0].extras.Get("intent");
    EXPECT_EQ(clock.Get("fps").GetNumberAsDouble(), 24.0);
    EXPECT_EQ(clock.Get("frame_end").GetNumberAsInt(), 48);
    const tinygltf::Node* glasses = nullptr;
    for (const auto& node : gltf.nodes)
      if (node.name == "glasses") glasses = &node;
    ASSERT_NE(glasses, nullptr);
    const tinygltf::Value& grasp = glasses->extras.Get("intent_event_01");
    EXPECT_EQ(grasp.Get("kind").Get<std::string>(), "grasp");
    EXPECT_EQ(grasp.Get("frame").GetNumberAsInt(), 15);
    EXPECT_EQ(grasp.Get("parent").Get<std::string>(), "leftHand");
    EXPECT_EQ(glasses->extras.Get("intent_event_02").Get("kind").Get<std::string>(), "release");
    for (const auto& sampler : gltf.animations[0].samplers) {
      EXPECT_EQ(sampler.interpolation, "LINEAR");
      const tinygltf::Accessor& input = gltf.accessors[static_cast<size_t>(sampler.input)];
      EXPECT_EQ(input.count, 48u);
      EXPECT_NEAR(input.maxValues[0], 47 / 24.0, 1e-6);
    }
    for (const auto& mesh : gltf.meshes)
      for (const auto& primitive : mesh.primitives) {
        if (!primitive.attributes.count("WEIGHTS_0")) continue;
        const tinygltf::Accessor& a =
            gltf.accessors[static_cast<size_t>(primitive.attributes.at("WEIGHTS_0"))];
        const tinygltf::BufferView& v = gltf.bufferViews[static_cast<size_t>(a.bufferView)];
        const float* w = reinterpret_cast<const float*>(gltf.buffers[0].data.data() + v.byteOffset +
                                                        a.byteOffset);
        for (size_t i = 0; i < a.count; ++i)
          EXPECT_NEAR(w[4 * i] + w[4 * i + 1] + w[4 * i + 2] + w[4 * i + 3], 1.0f, 1e-6f);
      }
  }
}

TEST(GltfWriter, SparseWritesFewerKeys) {
  const SyntheticShot shot;
  GltfExportSettings settings;
  settings.keys = KeyMode::kSparse;
  const GltfExportReport report = writeGltf(::testing::TempDir() + "/sparse.glb", shot.models,
                                            shot.instances, shot.animation, settings);
  EXPECT_LT(report.written_keys, report.baked_keys / 2);
}

TEST(GltfWriter, RefusesOtherExtensionsAndWritesNothing) {
  const SyntheticShot shot;
  const std::string path = ::testing::TempDir() + "/shot.fbx";
  EXPECT_THROW(writeGltf(path, shot.models, shot.instances, shot.animation), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace intent::engine
