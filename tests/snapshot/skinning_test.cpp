// A skinned mesh at two bone poses: the goldens show it bend, smoothly.

#include <gtest/gtest.h>

#include <numbers>

#include "engine/assets/primitives.hpp"
#include "tests/snapshot/golden.hpp"

namespace intent::snapshot {
namespace {

engine::Image renderTube(float bend_rad) {
  auto& renderer = sharedRenderer();
  static const engine::Model tube = engine::makeSkinnedTube(0.07f, 1.0f, 32, 32);
  static const engine::ModelHandle handle = renderer.upload(tube);
  engine::Pose pose(tube);
  pose.setLocalRotation(*tube.findNode("upper"),
                        Eigen::Quaternionf(Eigen::AngleAxisf(bend_rad, Eigen::Vector3f::UnitX())));
  engine::Scene scene;
  scene.instances.push_back({handle, Eigen::Affine3f::Identity(), pose.worldTransforms()});
  engine::Camera camera;
  camera.position = {2.2f, -0.9f, 0.9f};
  camera.look_at = {0, -0.15f, 0.45f};
  camera.vertical_fov_rad = 0.6f;
  return renderer.render(scene, camera);
}

TEST(Snapshot, SkinnedTubeAtRest) {
  EXPECT_TRUE(matchesGolden(renderTube(0.0f), "skinned_tube_rest"));
}

TEST(Snapshot, SkinnedTubeBent) {
  EXPECT_TRUE(matchesGolden(renderTube(std::numbers::pi_v<float> / 2), "skinned_tube_bent"));
}

TEST(Snapshot, BendingChangesThePicture) {
  const Comparison c =
      compareImages(renderTube(0.0f), renderTube(std::numbers::pi_v<float> / 2), 3);
  EXPECT_GT(c.differing_fraction, 0.02)
      << "the bend should move the upper half of the tube visibly";
}

}  // namespace
}  // namespace intent::snapshot
