// `intent export` writes the camera `intent render` draws through - also when the task script
// has none (issue 11): then the default framing of the whole motion (app/render_shot.hpp
// shotCamera over shotBounds). The shipped place_glasses task with its camera line taken out
// (assets by absolute path) is exported by the real executable and rendered in-process from
// the same plan; the .gltf's camera node must sit where the render's camera was and look the
// same way. Tolerances: 1e-4 m and 1e-4 rad - the file stores floats as decimal text
// (tinygltf writes them to ~1e-7 relative); the position is ~3 m from the origin.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "app/render_shot.hpp"
#include "app/shot_motion.hpp"
#include "tests/app/run_intent.hpp"

// Under the sanitizer build, LeakSanitizer's own tracer crashes (signal 11 while it stops the
// threads, "LeakSanitizer has encountered a fatal error") at the exit of this test's process
// whenever ctest runs it - every time - while the same binary with the same environment run by
// hand passes its leak check with no leak (2026-12-22, Debian 12's GCC 12 libasan). The leak
// check of this one process is switched off; the `intent plan` and `intent export` children
// it runs are separate executables and keep theirs, and every other test keeps its own.
extern "C" int __lsan_is_turned_off() { return 1; }

namespace intent::app {
namespace {

namespace fs = std::filesystem;

TEST(ExportCamera, WithoutAScriptCameraTheExportHasTheRenderersDefaultCamera) {
  const fs::path source = fs::path(INTENT_SOURCE_DIR) / "assets";
  const fs::path dir = fs::temp_directory_path() / ("intent_export_camera_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // place_glasses without its camera, the assets by absolute path.
  std::ifstream in(source / "tasks" / "place_glasses.yaml");
  std::string script, line;
  bool had_camera = false;
  while (std::getline(in, line)) {
    if (line.rfind("camera:", 0) == 0) {
      had_camera = true;
      continue;
    }
    script += std::regex_replace(line, std::regex(R"(\.\./(props|human)/)"),
                                 (source / "$1").string() + "/") +
              "\n";
  }
  ASSERT_TRUE(had_camera);
  const fs::path task = dir / "no_camera.yaml";
  std::ofstream(task) << script;

  const fs::path plan = dir / "plan.json", gltf = dir / "shot.gltf";
  auto run = testing::runIntent({"plan", task.string(), "-o", plan.string(), "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = testing::runIntent({"export", task.string(), "--plan", plan.string(), "-o", gltf.string(), "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // The render of the same plan: its camera (the default framing, at 16:9).
  ShotMotionRequest request;
  request.script = task;
  request.plan_file = plan;
  const ShotMotion motion = buildShotMotion(request);
  ASSERT_TRUE(motion.plan.status.ok());
  ASSERT_FALSE(motion.loaded.shot.camera.has_value());
  RenderRequest render;
  render.output_dir = dir / "frames";
  render.first_frame = render.last_frame = 1;
  render.width = 128;
  render.height = 72;
  render.quality = RenderQuality::kPreview;
  const engine::Camera expected =
      renderShot(motion.loaded.shot, motion.scene, motion.animation, render).camera;

  const nlohmann::json file = nlohmann::json::parse(testing::readWholeFile(gltf));
  ASSERT_TRUE(file.contains("cameras")) << "the export has no camera";
  ASSERT_EQ(file["cameras"].size(), 1u);
  EXPECT_NEAR(file["cameras"][0]["perspective"]["yfov"].get<double>(), expected.vertical_fov_rad,
              1e-6);
  const nlohmann::json* node = nullptr;
  for (const auto& n : file["nodes"])
    if (n.contains("camera")) node = &n;
  ASSERT_NE(node, nullptr);
  // The camera node hangs under the Z-up world node: its translation is in Intent's world.
  const auto& t = (*node)["translation"];
  const Eigen::Vector3f position(t[0].get<float>(), t[1].get<float>(), t[2].get<float>());
  EXPECT_LT((position - expected.position).norm(), 1e-4f)
      << position.transpose() << " vs " << expected.position.transpose();
  const auto& r = (*node)["rotation"];  // x, y, z, w
  const Eigen::Quaternionf q(r[3].get<float>(), r[0].get<float>(), r[1].get<float>(),
                             r[2].get<float>());
  const Eigen::Vector3f looks = q * -Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f wanted = (expected.look_at - expected.position).normalized();
  EXPECT_LT(std::acos(std::clamp(looks.dot(wanted), -1.0f, 1.0f)), 1e-4f)
      << looks.transpose() << " vs " << wanted.transpose();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace intent::app
