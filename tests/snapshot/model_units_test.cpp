// Models in any unit (issue 15). (1) A Collada model in centimetres (<unit meter="0.01">,
// coordinates x100) and the same model in metres, both written here: the same support height
// for an object put on it, the same collision mesh, and the same image. (2) A third-party model
// (assimp-testmodels' Wuson.off, 0.92 x 3.24 x 1.52 m as read) scaled by the script to 1/10
// rests on the shipped table with its lowest point on the table's top, its rendered silhouette
// spans its scaled bounding box, and its frame matches a golden.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/asset_check.hpp"
#include "app/loaded_shot.hpp"
#include "app/shot_scene.hpp"
#include "app/task_script.hpp"
#include "engine/assets/model.hpp"
#include "engine/render/renderer.hpp"
#include "tests/snapshot/golden.hpp"
#include "tests/snapshot/shot_bounds.hpp"

namespace intent::snapshot {
namespace {

namespace fs = std::filesystem;
constexpr int kWidth = 320, kHeight = 240;

engine::Renderer& renderer() {
  static engine::Renderer r([] {
    engine::RenderSettings s;
    s.width = kWidth;
    s.height = kHeight;
    s.shadow_map_size = 0;  // no shadows: a model's pixels are its own silhouette
    return s;
  }());
  return r;
}

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("intent-units-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

// A stepped block (a low slab with a raised back), 0.6 x 0.4 m, 0.3 m high at the back:
// Collada, Z up, coordinates multiplied by `per_metre` and <unit meter> = 1 / per_metre.
void writeCollada(const fs::path& file, double per_metre, const std::string& unit_text) {
  // Two boxes: [0,0.6]x[0,0.4]x[0,0.1] and [0,0.6]x[0.3,0.4]x[0.1,0.3].
  std::vector<std::array<double, 6>> boxes = {{0, 0, 0, 0.6, 0.4, 0.1},
                                              {0, 0.3, 0.1, 0.6, 0.4, 0.3}};
  std::ostringstream positions, faces;
  int base = 0, count = 0;
  for (const auto& b : boxes) {
    for (int k = 0; k < 8; ++k)
      positions << (k & 1 ? b[3] : b[0]) * per_metre << ' ' << (k & 2 ? b[4] : b[1]) * per_metre
                << ' ' << (k & 4 ? b[5] : b[2]) * per_metre << ' ';
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      faces << base + q[0] << ' ' << base + q[1] << ' ' << base + q[2] << ' ' << base + q[0]
            << ' ' << base + q[2] << ' ' << base + q[3] << ' ';
      count += 2;
    }
    base += 8;
  }
  std::ofstream(file)
      << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter=")" << unit_text << R"("/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="48">)" << positions.str() << R"(</float_array>
      <technique_common><accessor source="#pa" count="16" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count=")" << count << R"("><input semantic="VERTEX" source="#v" offset="0"/><p>)"
      << faces.str() << R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

engine::Camera camera(const Eigen::Vector3f& position, const Eigen::Vector3f& look_at,
                      float fov_deg) {
  engine::Camera c;
  c.position = position;
  c.look_at = look_at;
  c.vertical_fov_rad = fov_deg * static_cast<float>(M_PI) / 180.0f;
  return c;
}

// Renders a loaded shot's scene, leaving out the instance called `without` (if any).
engine::Image render(const app::ShotScene& shot_scene, const engine::Camera& cam,
                     const std::string& without = "") {
  engine::Scene scene;
  for (const engine::ShotInstance& instance : shot_scene.instances) {
    if (instance.name == without) continue;
    engine::SceneInstance s;
    s.model = renderer().upload(shot_scene.models.at(static_cast<size_t>(instance.model)));
    s.world_from_model = instance.world_from_model;
    scene.instances.push_back(std::move(s));
  }
  return renderer().render(scene, cam);
}

using intent::testing::worldBounds;

TEST(ModelUnits, CentimetreColladaMatchesMetres) {
  const fs::path dir = scratch();
  writeCollada(dir / "block_cm.dae", 100.0, "0.01");
  writeCollada(dir / "block_m.dae", 1.0, "1");
  const fs::path box = fs::path(INTENT_TEST_DIR) / "app" / "files" / "box.glb";
  auto script = [&](const std::string& block) {
    return "props:\n  - {name: block, asset: " + block + ", position: [0.2, -0.1, 0]}\n" +
           "objects:\n  - {name: thing, asset: " + box.string() +
           ", on: {surface: block, at: [0.3, 0.1]}}\n";
  };
  const app::Shot cm = app::compileTaskScriptText(script("block_cm.dae"), dir / "cm.yaml");
  const app::Shot m = app::compileTaskScriptText(script("block_m.dae"), dir / "m.yaml");
  // The unit is honoured once: 0.3 m high, not 30 m and not 0.003 m (float import: 1e-6 m).
  ASSERT_TRUE(cm.props[0].top_height_m && m.props[0].top_height_m);
  EXPECT_NEAR(*m.props[0].top_height_m, 0.3, 1e-6);
  EXPECT_NEAR(*cm.props[0].top_height_m, *m.props[0].top_height_m, 1e-6);
  EXPECT_TRUE(cm.props[0].size_m.isApprox(Eigen::Vector3d(0.6, 0.4, 0.3), 1e-6));
  EXPECT_TRUE(cm.objects[0].world_from_object.isApprox(m.objects[0].world_from_object, 1e-6));

  // Collision meshes: vertex for vertex within 1e-6 m (float vertices, 0.01 x 100).
  const app::LoadedShot loaded_cm = app::loadShot(cm), loaded_m = app::loadShot(m);
  const auto& mesh_cm = loaded_cm.props[0].mesh.vertices;
  const auto& mesh_m = loaded_m.props[0].mesh.vertices;
  ASSERT_EQ(mesh_cm.size(), mesh_m.size());
  ASSERT_GT(mesh_m.size(), 0u);
  double worst = 0;
  for (size_t i = 0; i < mesh_m.size(); ++i) worst = std::max(worst, (mesh_cm[i] - mesh_m[i]).norm());
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(loaded_cm.props[0].top_z_m, loaded_m.props[0].top_z_m, 1e-6);

  // The same image: at most 2 of the 76800 pixels differ by more than 3/255 (an edge sample
  // that flips under the float rounding of 0.01 x 100, ~1e-7 relative; measured: 1).
  const engine::Camera cam = camera({1.6f, -1.3f, 1.1f}, {0.5f, 0.1f, 0.15f}, 35);
  const engine::Image image_cm = render(app::loadShotScene(cm), cam);
  const engine::Image image_m = render(app::loadShotScene(m), cam);
  const Comparison c = compareImages(image_cm, image_m, 3);
  EXPECT_LE(c.differing_pixels, 2u) << "max difference " << c.max_difference;
}

TEST(ModelUnits, ScaledThirdPartyModelRestsOnTheTableAtItsScaledSize) {
  const fs::path wuson = "/usr/share/assimp/models/OFF/Wuson.off";
  const fs::path table = fs::path(INTENT_SOURCE_DIR) / "assets" / "props" / "table.glb";
  ASSERT_TRUE(fs::exists(wuson)) << "assimp-testmodels is not installed (scripts/setup)";
  if (!fs::exists(table)) GTEST_SKIP() << "assets not generated";
  const fs::path dir = scratch();
  const app::Shot shot = app::compileTaskScriptText(
      "props:\n  - {name: table, asset: " + table.string() + "}\n" +
          "objects:\n  - {name: wuson, asset: " + wuson.string() +
          ", scale: 0.1, on: {surface: table, at: [0, 0], yaw: 90}}\n",
      dir / "wuson.yaml");
  const auto unscaled = app::modelFacts(wuson);
  ASSERT_TRUE(unscaled);
  const app::ShotScene scene = app::loadShotScene(shot);
  const Eigen::AlignedBox3f table_box = worldBounds(scene, "table");
  const Eigen::AlignedBox3f box = worldBounds(scene, "wuson");
  // Rests on the top (0.72 m): its lowest point there, within float rounding (1e-5 m).
  EXPECT_NEAR(table_box.max().z(), 0.72, 1e-5);
  EXPECT_NEAR(box.min().z(), table_box.max().z(), 1e-5);
  // A tenth of its size as read (yaw 90 swaps x and y).
  EXPECT_NEAR(box.sizes().z(), 0.1 * unscaled->size_m.z(), 1e-5);
  EXPECT_NEAR(box.sizes().x(), 0.1 * unscaled->size_m.y(), 1e-5);
  EXPECT_NEAR(box.sizes().y(), 0.1 * unscaled->size_m.x(), 1e-5);
  EXPECT_TRUE(shot.objects[0].size_m.isApprox(0.1 * unscaled->size_m, 1e-5));

  // Its silhouette, seen from the side (-x) from 6 m with a narrow lens (close to orthographic),
  // spans the projection of its scaled box: each side within 3 px (perspective of the box's
  // depth, 0.09 m at 6 m, moves a side by under 2 px at this scale; MSAA edges by 1).
  const Eigen::Vector3f centre = box.center();
  const engine::Camera cam = camera(centre + Eigen::Vector3f(6.0f, 0, 0), centre, 4.0f);
  const engine::Image with = render(scene, cam), without = render(scene, cam, "wuson");
  Eigen::AlignedBox2f covered;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* a = with.pixel(x, y);
      const std::uint8_t* b = without.pixel(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 9)
        covered.extend(Eigen::Vector2f(x + 0.5f, y + 0.5f));
    }
  ASSERT_FALSE(covered.isEmpty());
  const Eigen::Matrix4f clip_from_world =
      cam.projection(static_cast<float>(kWidth) / kHeight) * cam.view();
  Eigen::AlignedBox2f projected;  // the box's near face (x = max), as the silhouette's bound
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3f p = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(k));
    p.x() = box.max().x();
    const Eigen::Vector4f clip = clip_from_world * p.homogeneous();
    projected.extend(Eigen::Vector2f((clip.x() / clip.w() + 1) * 0.5f * kWidth,
                                     (1 - clip.y() / clip.w()) * 0.5f * kHeight));
  }
  EXPECT_GT(projected.sizes().y(), 60.0f);  // big enough to measure to a few per cent
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(covered.min()[axis], projected.min()[axis], 3.0f) << "axis " << axis;
    EXPECT_NEAR(covered.max()[axis], projected.max()[axis], 3.0f) << "axis " << axis;
  }
  // And the frame from the usual three-quarter view, against a golden (the foundation's rule:
  // a pixel differs beyond 3/255, at most 8 may).
  const engine::Camera view = camera({1.2f, -1.0f, 1.25f}, {0, 0, 0.78f}, 30);
  EXPECT_TRUE(matchesGolden(render(scene, view), "units/wuson_scaled_on_table"));
}

}  // namespace
}  // namespace intent::snapshot
