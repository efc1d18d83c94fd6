// Models nobody here wrote render: a Collada .zae (the duck, zipped Collada) and a DirectX .x
// from Debian's assimp-testmodels, formats outside the asset check's old fixed list. Each is
// drawn with no ground against a flat background by a camera framing its bounding box; the
// pixels it covers must lie inside the box's projection (2 px for MSAA edges) and fill a real
// part of it (a model that failed to draw, or drew elsewhere, covers none).
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/assets/model.hpp"
#include "engine/render/renderer.hpp"

namespace intent::snapshot {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = "/usr/share/assimp/models";
constexpr int kWidth = 320, kHeight = 240;

engine::Renderer& renderer() {
  static engine::Renderer r([] {
    engine::RenderSettings s;
    s.width = kWidth;
    s.height = kHeight;
    s.ground = false;
    return s;
  }());
  return r;
}

struct Coverage {
  int covered = 0;                   // pixels differing from the background
  Eigen::AlignedBox2f covered_box;   // their pixel bounds
  Eigen::AlignedBox2f projected_box; // the model's bounding box, projected
};

Coverage renderAndMeasure(const fs::path& file) {
  const engine::Model model = engine::loadModel(file);
  const Eigen::AlignedBox3f bounds = engine::modelBounds(model, engine::Pose(model).worldTransforms());
  const float radius = 0.5f * bounds.diagonal().norm();
  engine::Camera camera;
  camera.look_at = bounds.center();
  const float distance = 1.6f * radius / std::sin(0.5f * camera.vertical_fov_rad);
  camera.position = bounds.center() + distance * Eigen::Vector3f(1.0f, -1.2f, 0.7f).normalized();
  camera.near_m = 0.05f * distance;
  camera.far_m = 4.0f * distance;

  engine::Scene empty;
  empty.light_bounds = bounds;
  const engine::Image background = renderer().render(empty, camera);
  engine::Scene scene;
  engine::SceneInstance instance;
  instance.model = renderer().upload(model);
  scene.instances.push_back(instance);
  const engine::Image image = renderer().render(scene, camera);

  Coverage c;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* a = image.pixel(x, y);
      const std::uint8_t* b = background.pixel(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 9) {
        ++c.covered;
        c.covered_box.extend(Eigen::Vector2f(x + 0.5f, y + 0.5f));
      }
    }
  const Eigen::Matrix4f clip_from_world =
      camera.projection(static_cast<float>(kWidth) / kHeight) * camera.view();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f p = bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(k));
    const Eigen::Vector4f clip = clip_from_world * p.homogeneous();
    const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
    c.projected_box.extend(
        Eigen::Vector2f((ndc.x() + 1) * 0.5f * kWidth, (1 - ndc.y()) * 0.5f * kHeight));
  }
  return c;
}

void expectDrawnInsideItsBox(const fs::path& file) {
  SCOPED_TRACE(file.string());
  ASSERT_TRUE(fs::is_regular_file(file)) << "assimp-testmodels is not installed (scripts/setup)";
  const Coverage c = renderAndMeasure(file);
  const Eigen::AlignedBox2f box = c.projected_box;
  const float box_area = box.sizes().prod();
  ASSERT_GT(c.covered, 0);
  // A box's silhouette holds the model's; a hexagon-ish projection of a full box covers about
  // 3/4 of its 2D bounds, and a compact model about a third of that or more.
  EXPECT_GT(c.covered, 0.1f * box_area) << c.covered << " of " << box_area;
  Eigen::AlignedBox2f slack = box;
  slack.extend(box.min() - Eigen::Vector2f(2, 2));
  slack.extend(box.max() + Eigen::Vector2f(2, 2));
  EXPECT_TRUE(slack.contains(c.covered_box))
      << "covered [" << c.covered_box.min().transpose() << "] - [" << c.covered_box.max().transpose()
      << "], box [" << box.min().transpose() << "] - [" << box.max().transpose() << "]";
}

TEST(ThirdPartyModels, ColladaZaeRenders) {
  expectDrawnInsideItsBox(kModels / "Collada" / "duck.zae");
}

TEST(ThirdPartyModels, DirectXRenders) {
  expectDrawnInsideItsBox(kModels / "X" / "test.x");
}

}  // namespace
}  // namespace intent::snapshot
