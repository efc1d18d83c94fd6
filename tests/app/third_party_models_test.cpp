// Models nobody here wrote: Debian's assimp-testmodels (installed by scripts/setup). Every file
// of its invalid/ folder, named as a prop's asset, makes `intent check` exit 2 with one located
// error line that names the file: never a crash, never a hang (its OutOfMemory.off asks assimp
// for 3.5e11 vertices; the OFF pre-check refuses it first). Formats outside the old fixed list
// (Collada .zae, DirectX .x, .off, Doom 3 .md5mesh) are read because assimp reads them.
// (Debian 12's assimp 5.2.5 cannot parse its own IRRMesh samples, "XML parse error": those
// are refused as import errors, which is what the check reports, not a crash.)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "app/asset_check.hpp"
#include "tests/app/run_intent.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
using testing::firstLine;
using testing::runIntent;
using testing::ScratchFolder;

const fs::path kModels = "/usr/share/assimp/models";

// Writes a script whose one prop is `asset`; returns its path.
fs::path scriptWithProp(const fs::path& folder, const std::string& stem, const fs::path& asset) {
  const fs::path script = folder / (stem + ".yaml");
  std::ofstream(script) << "props:\n  - {name: thing, asset: \"" << asset.string() << "\"}\n";
  return script;
}

std::vector<fs::path> invalidModels() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kModels / "invalid")) files.push_back(entry);
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ThirdPartyModels, EveryInvalidModelIsALocatedErrorAndExitTwo) {
  ASSERT_TRUE(fs::is_directory(kModels / "invalid"))
      << "assimp-testmodels is not installed (scripts/setup installs it)";
  ScratchFolder scratch("assimp-invalid");
  const auto files = invalidModels();
  ASSERT_GE(files.size(), 15u);  // 15 files in Debian 12's assimp-testmodels 5.2.5
  for (const fs::path& model : files) {
    SCOPED_TRACE(model.filename().string());
    const fs::path script = scriptWithProp(scratch.path(), "scene", model);
    const auto result = runIntent({"check", script.filename().string()}, scratch.path());
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_EQ(result.out, "");
    const std::string line = firstLine(result.err);
    EXPECT_EQ(line.rfind("scene.yaml:2:26: error: asset of prop 'thing' '" + model.string() + "': ",
                         0),
              0u)
        << line;
  }
}

TEST(ThirdPartyModels, TheDamageOfEachInvalidModelIsNamed) {
  const fs::path invalid = kModels / "invalid";
  EXPECT_EQ(validateAssetFile(invalid / "OutOfMemory.off", AssetKind::kModel).value_or("ok"),
            "it is a damaged OFF mesh: its header declares 353535235358 vertices and 6 faces, "
            "more than its 309 bytes can hold");
  EXPECT_EQ(validateAssetFile(invalid / "malformed2.obj", AssetKind::kModel).value_or("ok"),
            "it is a damaged Wavefront OBJ mesh: the face on line 23 names 0 vertices; a face "
            "needs at least 3");
  EXPECT_EQ(validateAssetFile(invalid / "empty.md5mesh", AssetKind::kModel).value_or("ok"),
            "it is empty");
  EXPECT_EQ(validateAssetFile(invalid / "emptyIrrMesh.xml", AssetKind::kModel)
                .value_or("ok")
                .rfind("cannot import: ", 0),
            0u);
  EXPECT_EQ(validateAssetFile(invalid / "readme.txt", AssetKind::kModel)
                .value_or("ok")
                .rfind("its format '.txt' is not one the model importer (assimp) reads: ", 0),
            0u);
}

TEST(ThirdPartyModels, FormatsAssimpReadsPassTheCheck) {
  ScratchFolder scratch("assimp-valid");
  for (const fs::path& model :
       {kModels / "Collada" / "duck.zae", kModels / "X" / "test.x", kModels / "OFF" / "Cube.off",
        kModels / "OFF" / "Wuson.off", kModels / "MD5" / "SimpleCube.md5mesh"}) {
    SCOPED_TRACE(model.string());
    ASSERT_TRUE(fs::is_regular_file(model));
    const fs::path script = scriptWithProp(scratch.path(), model.stem().string(), model);
    const auto result = runIntent({"check", script.filename().string()}, scratch.path());
    EXPECT_EQ(result.exit_code, 0) << result.err;
  }
  const auto& extensions = supportedModelExtensions();
  for (const char* ext : {".zae", ".x", ".off", ".md5mesh", ".irrmesh", ".glb", ".obj"})
    EXPECT_TRUE(std::binary_search(extensions.begin(), extensions.end(), std::string(ext))) << ext;
  EXPECT_FALSE(std::binary_search(extensions.begin(), extensions.end(), std::string(".yaml")));
}

// The unit a file declares is honoured once, at import: assimp applies Collada's <unit meter>
// (the duck says centimetres); FBX's UnitScaleFactor (centimetres per file unit), which assimp
// only records, is applied by engine::loadModel: the same cubes saved with factor 1 (numbers in
// cm) and with factor 100 (numbers in m) are the same size in metres.
TEST(ThirdPartyModels, FileUnitsAreHonouredOnce) {
  const auto duck = modelFacts(kModels / "Collada" / "duck.zae");
  ASSERT_TRUE(duck);
  EXPECT_NEAR(duck->file_unit_m, 0.01, 1e-9);
  EXPECT_EQ(duck->unit_source, "Collada <unit meter>");
  EXPECT_NEAR(duck->size_m.maxCoeff(), 1.65, 0.01);  // a 1.65 m duck, as Sony modelled it
  const auto teapots = modelFacts(kModels / "Collada" / "teapots.DAE");  // meter="0,010000"
  ASSERT_TRUE(teapots);
  EXPECT_NEAR(teapots->file_unit_m, 0.01, 1e-9);

  const auto cm = modelFacts(kModels / "FBX" / "cubes_with_names.fbx");              // factor 1
  const auto m = modelFacts(kModels / "FBX" / "cubes_with_mirroring_and_pivot.fbx");  // 100
  ASSERT_TRUE(cm && m);
  EXPECT_EQ(cm->unit_source, "FBX UnitScaleFactor");
  EXPECT_NEAR(cm->file_unit_m, 0.01, 1e-9);
  EXPECT_NEAR(m->file_unit_m, 1.0, 1e-9);
  // x and the height agree (the second file mirrors and pivots along its depth); float
  // vertices of ~0.2 m: 1e-5 m.
  EXPECT_NEAR(cm->size_m.x(), 0.209328, 1e-5);
  EXPECT_NEAR(m->size_m.x(), cm->size_m.x(), 1e-5);
  EXPECT_NEAR(m->size_m.y(), cm->size_m.y(), 1e-5);
  // The script's scale applies on top: 1/10 of the cubes in every axis.
  const auto tenth = modelFacts(kModels / "FBX" / "cubes_with_names.fbx", Eigen::Vector3d::Constant(0.1));
  ASSERT_TRUE(tenth);
  EXPECT_TRUE(tenth->size_m.isApprox(0.1 * cm->size_m, 1e-5));
}

// `intent check -v` shows each model's size in metres after scaling, and warns (exit 0) about
// an object no hand can hold: Wuson as read is 3.24 m long; scaled by 0.1 it is 0.324 m.
TEST(ThirdPartyModels, CheckVerbosePrintsScaledSizesAndWarnsAboutImplausibleOnes) {
  ScratchFolder scratch("assimp-sizes");
  const fs::path wuson = kModels / "OFF" / "Wuson.off";
  std::ofstream(scratch.path() / "sizes.yaml")
      << "props:\n  - {name: statue, asset: \"" << wuson.string() << "\", scale: 0.1}\n"
      << "objects:\n  - {name: big, asset: \"" << wuson.string() << "\", position: [0, 0, 1]}\n"
      << "  - {name: small, asset: \"" << wuson.string()
      << "\", position: [0, 0, 1], units: mm}\n";
  const auto result = runIntent({"-v", "check", "sizes.yaml"}, scratch.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("  prop statue: " + wuson.string() +
                            " (0.092 x 0.324 x 0.152 m, scale 0.1)"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("sizes.yaml:4:5: warning: object 'big' is 3.24448 m across, larger "
                            "than an arm span (1.8 m): check its scale or units"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("sizes.yaml:5:5: warning: object 'small' is 0.00324448 m across, "
                            "smaller than a fingertip (1 cm): check its scale or units"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("statue' is"), std::string::npos);  // props are not warned about
  // Without -v: the one-line summary, no warnings.
  EXPECT_EQ(runIntent({"check", "sizes.yaml"}, scratch.path()).err, "");
}

}  // namespace
}  // namespace intent::app
