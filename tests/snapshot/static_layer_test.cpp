// The static layer (engine::RenderSettings::static_layer) is an optimisation only: rendering
// the still instances and the ground once per shot, and per frame drawing the moving ones over
// it and re-shading the still surfaces where the moving casters' shadows can fall, must give
// exactly the pixels of drawing everything every frame. Checked on the shipped glasses task
// under the synthetic motion (the human's arms, fingers and chair and the glasses all move;
// their shadows fall on the table and the floor), every frame, final and preview quality.
// Tolerance: none - the same triangles are shaded by the same programs at the same depths, so
// any differing pixel is a bug (e.g. a re-shading rectangle that misses part of a shadow).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

#include "app/render_shot.hpp"
#include "app/synthetic_animation.hpp"
#include "app/task_script.hpp"
#include "engine/media/image.hpp"
#include "tests/snapshot/golden.hpp"

namespace intent::app {
namespace {

std::filesystem::path render(const Shot& shot, const ShotScene& scene,
                             const engine::Animation& animation, RenderQuality quality,
                             bool static_layer) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("intent_static_layer_" + std::to_string(::getpid())) /
                   ((quality == RenderQuality::kFinal ? "final_" : "preview_") +
                    std::string(static_layer ? "layer" : "full"));
  std::filesystem::remove_all(dir);
  RenderRequest request;
  request.output_dir = dir;
  request.width = 480;
  request.height = 270;
  request.quality = quality;
  request.static_layer = static_layer;
  renderShot(shot, scene, animation, request);
  return dir;
}

TEST(StaticLayer, SamePixelsAsDrawingEverythingEveryFrame) {
  Shot shot = compileTaskScript(std::filesystem::path(INTENT_SOURCE_DIR) / "assets" / "tasks" /
                                "glasses_on_head.yaml");
  shot.fps = 4;
  const ShotScene scene = loadShotScene(shot);
  const engine::Animation animation = syntheticAnimation(shot, scene, 2.0, shot.fps);
  ASSERT_EQ(animation.frame_count, 8);
  for (RenderQuality quality : {RenderQuality::kFinal, RenderQuality::kPreview}) {
    const auto layer = render(shot, scene, animation, quality, true);
    const auto full = render(shot, scene, animation, quality, false);
    for (int f = 1; f <= animation.frame_count; ++f) {
      char name[64];
      std::snprintf(name, sizeof name, "glasses_on_head.%04d.png", f);
      const engine::Image a = engine::readImage(layer / name);
      const engine::Image b = engine::readImage(full / name);
      const snapshot::Comparison c = snapshot::compareImages(a, b, 0);
      EXPECT_TRUE(c.same_size);
      EXPECT_EQ(c.differing_pixels, 0u)
          << (quality == RenderQuality::kFinal ? "final" : "preview") << " frame " << f
          << ": max difference " << c.max_difference;
    }
  }
  std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                              ("intent_static_layer_" + std::to_string(::getpid())));
}

}  // namespace
}  // namespace intent::app
