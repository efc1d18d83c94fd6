// A rig nobody here wrote: minetest's character.b3d (Debian minetest-data, CC BY-SA 3.0),
// imported, textured and posed - head turned, one arm raised, one leg forward.

#include <gtest/gtest.h>

#include <numbers>

#include "tests/snapshot/golden.hpp"

namespace intent::snapshot {
namespace {

const std::filesystem::path kModels =
    "/usr/share/games/minetest/games/minetest_game/mods/player_api/models";

TEST(Snapshot, MinetestCharacterPosed) {
  engine::ImportOptions options;
  options.scale = Eigen::Vector3f::Constant(0.1f);  // minetest units: the character is ~17 tall -> 1.7 m
  engine::Model character = engine::loadModel(kModels / "character.b3d", options);
  // Minetest assigns the skin at run time; so do we.
  character.textures.push_back(engine::loadTextureImage(kModels / "character.png"));
  for (auto& material : character.materials) {
    material.texture = 0;
    material.base_color = Eigen::Vector4f::Ones();
  }
  auto& renderer = sharedRenderer();
  const engine::ModelHandle handle = renderer.upload(character);

  engine::Pose pose(character);
  const auto rotateLocal = [&](const char* bone, float angle, const Eigen::Vector3f& axis) {
    const int node = *character.findNode(bone);
    const Eigen::Quaternionf rest(character.nodes[static_cast<size_t>(node)].rest.rotation());
    pose.setLocalRotation(node, rest * Eigen::Quaternionf(Eigen::AngleAxisf(angle, axis)));
  };
  const float pi = std::numbers::pi_v<float>;
  rotateLocal("Head", 0.5f, Eigen::Vector3f::UnitY());
  rotateLocal("Arm_Right", 0.7f * pi, Eigen::Vector3f::UnitX());
  rotateLocal("Leg_Left", 0.35f, Eigen::Vector3f::UnitX());
  rotateLocal("Leg_Right", -0.35f, Eigen::Vector3f::UnitX());

  engine::Scene scene;
  scene.instances.push_back({handle, Eigen::Affine3f::Identity(), pose.worldTransforms()});
  const float aspect = 640.0f / 360.0f;
  const engine::Camera camera =
      engine::frameBounds(renderer.bounds(scene), aspect, Eigen::Vector3f(1.1f, 1.6f, 0.6f));
  EXPECT_TRUE(matchesGolden(renderer.render(scene, camera), "minetest_character_posed"));
}

}  // namespace
}  // namespace intent::snapshot
