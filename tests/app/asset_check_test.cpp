// Asset validation: well-formed files pass; empty, truncated, corrupt and missing ones are
// reported with the reason (the files are in tests/app/files, built by hand).
#include "app/asset_check.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace intent::app {
namespace {

namespace fs = std::filesystem;
const fs::path kFiles = fs::path(INTENT_TEST_DIR) / "app" / "files";

std::string problemWith(const std::string& name, AssetKind kind = AssetKind::kModel) {
  return validateAssetFile(kFiles / name, kind).value_or("ok");
}

TEST(AssetCheck, AcceptsWellFormedFiles) {
  EXPECT_EQ(problemWith("box.glb"), "ok");
  EXPECT_EQ(problemWith("tri.obj"), "ok");
  EXPECT_EQ(problemWith("arm.urdf", AssetKind::kUrdf), "ok");
}

TEST(AssetCheck, ReportsMissingEmptyAndFolders) {
  EXPECT_EQ(problemWith("no_such.glb"), "it does not exist");
  EXPECT_EQ(problemWith("empty.glb"), "it is empty");
  EXPECT_EQ(validateAssetFile(kFiles, AssetKind::kModel).value_or("ok"),
            "it is a folder, not a file");
}

TEST(AssetCheck, ReportsTruncatedAndCorruptGlb) {
  // truncated.glb is box-sized (432 bytes declared) with its last 20 bytes cut off.
  EXPECT_EQ(problemWith("truncated.glb"),
            "it is truncated: the header says 432 bytes, the file has 412");
  EXPECT_EQ(problemWith("corrupt.glb"), "it is not a binary glTF file (bad magic)");
  EXPECT_EQ(problemWith("version1.glb"), "it is GLB version 1; only 2 is supported");
}

TEST(AssetCheck, EveryPrefixOfAValidGlbIsRejected) {
  // Cut box.glb at every length: each prefix must be reported (never accepted, never a crash).
  std::ifstream in(kFiles / "box.glb", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const fs::path cut =
      fs::temp_directory_path() / ("intent-cut-" + std::to_string(getpid()) + ".glb");
  for (size_t length = 1; length < bytes.size(); ++length) {
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(length));
    EXPECT_TRUE(validateAssetFile(cut, AssetKind::kModel).has_value()) << length;
  }
  fs::remove(cut);
}

TEST(AssetCheck, ReportsBrokenGltfObjAndUrdf) {
  EXPECT_EQ(problemWith("missing_buffer.gltf"), "its buffer file 'missing.bin' does not exist");
  EXPECT_EQ(problemWith("broken.gltf").rfind("its glTF JSON is malformed", 0), 0u);
  EXPECT_EQ(problemWith("not_a_mesh.obj"),
            "it is not a Wavefront OBJ mesh: it has no vertex ('v') lines");
  EXPECT_EQ(problemWith("bad.urdf", AssetKind::kUrdf), "it is not a valid URDF robot description");
  EXPECT_EQ(problemWith("mesh_missing.urdf", AssetKind::kUrdf),
            "link 'base' names mesh 'meshes/base.stl', which does not exist");
}

TEST(AssetCheck, RejectsUnsupportedFormats) {
  // The list is assimp's own (engine::importableExtensions), not a fixed one.
  const std::string problem = problemWith("grasps.yaml");
  EXPECT_EQ(problem.rfind("its format '.yaml' is not one the model importer (assimp) reads: ", 0),
            0u)
      << problem;
  EXPECT_NE(problem.find(" .zae "), std::string::npos) << problem;
  EXPECT_NE(problem.find(" .off "), std::string::npos) << problem;
}

}  // namespace
}  // namespace intent::app
