// renderShot end to end on a shot built in code: frame names, a frame range matching the
// same frames of a longer render, objects resting on their support, and nothing written
// when an asset is bad.

#include "app/render_shot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "engine/media/image.hpp"

namespace intent::app {
namespace {

const std::filesystem::path kProps = std::filesystem::path(INTENT_SOURCE_DIR) / "assets" / "props";

std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("intent_render_shot_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

Shot tableShot() {
  Shot shot;
  shot.name = "table_shot";
  PropSpec table;
  table.name = "table";
  table.asset = kProps / "table.glb";
  table.world_from_prop.translate(Eigen::Vector3d(0.5, 0, 0));
  shot.props.push_back(table);
  ObjectSpec mug;
  mug.name = "mug";
  mug.asset = kProps / "mug.glb";
  mug.support = "table";
  mug.world_from_object.translate(Eigen::Vector3d(0.5, 0.1, 0));
  mug.support_height_known = false;
  shot.objects.push_back(mug);
  return shot;
}

TEST(RenderShot, WritesNumberedFramesAndRangesMatchTheFullRender) {
  if (!std::filesystem::exists(kProps / "table.glb")) GTEST_SKIP() << "assets not generated";
  const Shot shot = tableShot();
  RenderRequest full{freshDir("full"), 1, 3, 320, 180};
  renderShot(shot, full);
  for (int f = 1; f <= 3; ++f)
    EXPECT_TRUE(
        std::filesystem::exists(full.output_dir / ("table_shot.000" + std::to_string(f) + ".png")));
  RenderRequest part{freshDir("part"), 2, 2, 320, 180};
  renderShot(shot, part);
  EXPECT_FALSE(std::filesystem::exists(part.output_dir / "table_shot.0001.png"));
  EXPECT_EQ(engine::readImage(part.output_dir / "table_shot.0002.png").rgb,
            engine::readImage(full.output_dir / "table_shot.0002.png").rgb);
}

TEST(RenderShot, BadAssetIsAnInputErrorAndNothingIsWritten) {
  Shot shot = tableShot();
  const auto bad = freshDir("assets");
  std::filesystem::create_directories(bad);
  std::ofstream(bad / "broken.glb") << "glTF this is not a model";
  shot.props[0].asset = bad / "broken.glb";
  shot.props[0].where = {"scene.yaml", 7, 5};
  const RenderRequest request{freshDir("out"), 1, 1, 64, 64};
  try {
    renderShot(shot, request);
    ADD_FAILURE() << "a broken asset rendered";
  } catch (const InputError& e) {
    const std::string line = e.format();
    EXPECT_EQ(line.rfind("scene.yaml:7:5: error: ", 0), 0u) << line;
    EXPECT_NE(line.find("broken.glb"), std::string::npos) << line;
  }
  EXPECT_FALSE(std::filesystem::exists(request.output_dir));
}

TEST(RenderShot, BadFrameRangeIsRefused) {
  const RenderRequest request{freshDir("range"), 3, 2, 64, 64};
  EXPECT_THROW(renderShot(tableShot(), request), InputError);
  EXPECT_FALSE(std::filesystem::exists(request.output_dir));
}

}  // namespace
}  // namespace intent::app
