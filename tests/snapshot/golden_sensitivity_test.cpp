// matchesGolden's rule must catch small things. On the first frame of the shipped glasses
// task (640x360, the script's camera), two small changes must fail the default tolerance:
// the glasses removed (~0.1% of the frame: the old "1% of pixels" rule passed it), and one
// finger of the hand nearest the camera moved 5 mm. Rendering the same scene twice passes.

#include <gtest/gtest.h>

#include "app/shot_scene.hpp"
#include "app/task_script.hpp"
#include "tests/snapshot/golden.hpp"

namespace intent::snapshot {
namespace {

struct GlassesScene {
  app::Shot shot;
  app::ShotScene scene;
  engine::Scene frame;
  engine::Camera camera;
};

const GlassesScene& glassesScene() {
  static const GlassesScene s = [] {
    GlassesScene g;
    g.shot = app::compileTaskScript(std::filesystem::path(INTENT_SOURCE_DIR) / "assets" / "tasks" /
                                    "glasses_on_head.yaml");
    g.scene = app::loadShotScene(g.shot);
    for (const engine::ShotInstance& instance : g.scene.instances) {
      const engine::Model& model = g.scene.models[static_cast<size_t>(instance.model)];
      g.frame.instances.push_back({sharedRenderer().upload(model), instance.world_from_model,
                                   engine::Pose(model).worldTransforms()});
    }
    g.camera.position = g.shot.camera->position.cast<float>();
    g.camera.look_at = g.shot.camera->look_at.cast<float>();
    g.camera.vertical_fov_rad = static_cast<float>(g.shot.camera->vertical_fov_rad);
    return g;
  }();
  return s;
}

const engine::Image& reference() {
  static const engine::Image image =
      sharedRenderer().render(glassesScene().frame, glassesScene().camera);
  return image;
}

TEST(GoldenSensitivity, SameSceneTwicePasses) {
  const engine::Image again = sharedRenderer().render(glassesScene().frame, glassesScene().camera);
  const Tolerance t;
  EXPECT_TRUE(passes(compareImages(again, reference(), t.max_channel_difference), t));
}

TEST(GoldenSensitivity, GlassesRemovedFails) {
  engine::Scene without = glassesScene().frame;
  const int glasses = glassesScene().scene.find("glasses");
  ASSERT_GE(glasses, 0);
  without.instances.erase(without.instances.begin() + glasses);
  const engine::Image image = sharedRenderer().render(without, glassesScene().camera);
  const Tolerance t;
  const Comparison c = compareImages(image, reference(), t.max_channel_difference);
  EXPECT_FALSE(passes(c, t)) << c.differing_pixels << " pixels differ";
  // The old rule (1% of the pixels) would have let it through.
  EXPECT_LT(c.differing_fraction, 0.01);
}

TEST(GoldenSensitivity, FingerMovedFiveMillimetresFails) {
  const GlassesScene& g = glassesScene();
  const int human = g.scene.find("human");
  ASSERT_GE(human, 0);
  const engine::Model& model = g.scene.models[static_cast<size_t>(human)];
  // The right hand faces the camera. Bend the index finger at its base so the next joint
  // (the intermediate phalanx's origin) moves 5 mm: angle = 5 mm / the proximal phalanx's length.
  const auto proximal = model.findNode("rightIndexProximal");
  const auto intermediate = model.findNode("rightIndexIntermediate");
  ASSERT_TRUE(proximal && intermediate);
  const float length = model.nodes[static_cast<size_t>(*intermediate)].rest.translation().norm();
  ASSERT_GT(length, 0.02f);
  // Bending by `angle` about the joint's local x axis; the angle is refined (the displacement
  // is a smooth, nearly linear function of it) until the joint moves 5 mm in the world.
  const auto before = engine::Pose(model).worldTransforms();
  auto bent = [&](float angle) {
    engine::Pose pose(model);
    pose.setLocal(*proximal, model.nodes[static_cast<size_t>(*proximal)].rest *
                                 Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitX()));
    return pose;
  };
  auto displacement = [&](float angle) {
    const auto after = bent(angle).worldTransforms();
    return (after[static_cast<size_t>(*intermediate)].translation() -
            before[static_cast<size_t>(*intermediate)].translation())
        .norm();
  };
  float angle = 2 * std::asin(0.005f / (2 * length));
  for (int i = 0; i < 4; ++i) angle *= 0.005f / displacement(angle);
  EXPECT_NEAR(displacement(angle), 0.005f, 1e-6f);
  engine::Scene moved = g.frame;
  moved.instances[static_cast<size_t>(human)].node_transforms = bent(angle).worldTransforms();
  const engine::Image image = sharedRenderer().render(moved, g.camera);
  const Tolerance t;
  const Comparison c = compareImages(image, reference(), t.max_channel_difference);
  EXPECT_FALSE(passes(c, t)) << c.differing_pixels << " pixels differ";
}

}  // namespace
}  // namespace intent::snapshot
