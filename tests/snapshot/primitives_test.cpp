// A lit, shadowed primitive scene against its golden, and proof that the harness fails
// when the picture changes.

#include <gtest/gtest.h>

#include "engine/assets/primitives.hpp"
#include "tests/snapshot/golden.hpp"

namespace intent::snapshot {
namespace {

using engine::Camera;
using engine::Scene;

// Box, sphere and cylinder standing on the ground, `sphere_shift` moving the sphere along +X.
Scene primitiveScene(engine::Renderer& renderer, float sphere_shift = 0.0f) {
  static engine::ModelHandle box = -1, sphere = -1, cylinder = -1;
  if (box < 0) {
    box = renderer.upload(
        engine::makeModel({engine::makeBox({0.6f, 0.4f, 0.3f})}, {{0.70f, 0.18f, 0.12f}}, "box"));
    sphere = renderer.upload(
        engine::makeModel({engine::makeSphere(0.2f, 48)}, {{0.15f, 0.35f, 0.75f}}, "sphere"));
    cylinder = renderer.upload(engine::makeModel({engine::makeCylinder(0.1f, 0.6f, 40)},
                                                 {{0.25f, 0.6f, 0.25f}}, "cylinder"));
  }
  Scene scene;
  scene.instances.push_back({box, Eigen::Affine3f(Eigen::Translation3f(0, 0, 0.15f)), {}});
  scene.instances.push_back(
      {sphere, Eigen::Affine3f(Eigen::Translation3f(0.55f + sphere_shift, 0.3f, 0.2f)), {}});
  scene.instances.push_back({cylinder, Eigen::Affine3f(Eigen::Translation3f(-0.5f, 0.35f, 0)), {}});
  return scene;
}

Camera sceneCamera() {
  Camera camera;
  camera.position = {1.6f, -2.0f, 1.3f};
  camera.look_at = {0.05f, 0.1f, 0.2f};
  camera.vertical_fov_rad = 0.6f;
  return camera;
}

TEST(Snapshot, LitShadowedPrimitives) {
  auto& renderer = sharedRenderer();
  const engine::Image image = renderer.render(primitiveScene(renderer), sceneCamera());
  EXPECT_TRUE(matchesGolden(image, "primitives"));
}

TEST(Snapshot, RenderingIsDeterministic) {
  auto& renderer = sharedRenderer();
  const engine::Image a = renderer.render(primitiveScene(renderer), sceneCamera());
  const engine::Image b = renderer.render(primitiveScene(renderer), sceneCamera());
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Snapshot, HarnessDetectsAChangedImage) {
  if (std::getenv("INTENT_UPDATE_GOLDENS")) GTEST_SKIP() << "update mode";
  auto& renderer = sharedRenderer();
  // The sphere moved by 4 cm: the comparison with the golden must fail.
  const engine::Image moved = renderer.render(primitiveScene(renderer, 0.04f), sceneCamera());
  const engine::Image golden = engine::readImage(goldenPath("primitives"));
  const Comparison c = compareImages(moved, golden, Tolerance{}.max_channel_difference);
  EXPECT_FALSE(passes(c, Tolerance{})) << c.differing_fraction;
  // The diff image marks exactly the differing pixels.
  const engine::Image diff = diffImage(moved, golden, Tolerance{}.max_channel_difference);
  size_t red = 0;
  for (int y = 0; y < diff.height; ++y)
    for (int x = 0; x < diff.width; ++x)
      red += diff.pixel(x, y)[0] == 255 && diff.pixel(x, y)[1] == 0;
  EXPECT_EQ(red, c.differing_pixels);
}

TEST(Harness, ToleranceRuleOnSyntheticImages) {
  engine::Image base(100, 100);
  for (auto& v : base.rgb) v = 128;
  engine::Image off_by_three = base, eight = base, nine = base;
  for (auto& v : off_by_three.rgb) v = 131;
  for (int i = 0; i < 8; ++i) eight.pixel(10 + i, 10)[1] = 200;
  for (int i = 0; i < 9; ++i) nine.pixel(10 + i, 10)[1] = 200;
  const Tolerance t;  // 8 pixels beyond 3 levels
  EXPECT_TRUE(passes(compareImages(base, base, 3), t));
  EXPECT_TRUE(passes(compareImages(off_by_three, base, 3), t));  // threshold is inclusive
  EXPECT_TRUE(passes(compareImages(eight, base, 3), t));
  EXPECT_FALSE(passes(compareImages(nine, base, 3), t));                    // the cap is absolute
  EXPECT_FALSE(passes(compareImages(engine::Image(100, 50), base, 3), t));  // size mismatch
  // A region of interest has its own cap: 8 differing pixels inside a zero-cap region fail,
  // the same pixels outside it pass.
  Tolerance strict;
  strict.regions.push_back({"box", 5, 5, 20, 10, 0});
  EXPECT_FALSE(passes(compareImages(eight, base, 3, strict.regions), strict));
  strict.regions[0].y = 50;
  EXPECT_TRUE(passes(compareImages(eight, base, 3, strict.regions), strict));
}

}  // namespace
}  // namespace intent::snapshot
