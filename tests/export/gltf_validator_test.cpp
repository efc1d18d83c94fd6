// The Khronos glTF-Validator reports 0 errors for Intent's exports, baked and sparse, binary
// and JSON. Label `export` (needs node and the npm package gltf-validator, which
// scripts/setup installs).
#include <gtest/gtest.h>

#include <fstream>

#include "engine/export/gltf_writer.hpp"
#include "tests/engine/export/synthetic_shot.hpp"
#include "tests/export/export_tools.hpp"
#include "tests/export/planned_task.hpp"

namespace intent {
namespace {

using engine::testing::SyntheticShot;

std::string validate(const std::string& file, int& status) {
  std::string output;
  status = testing::runCommand("node " + testing::quoted(INTENT_TEST_DIR "/export/validate.js") +
                                   " " + testing::quoted(testing::validatorPackage().string()) +
                                   " " + testing::quoted(file),
                               output);
  return output;
}

TEST(GltfValidator, PackageIsInstalled) {
  ASSERT_TRUE(std::filesystem::exists(testing::validatorPackage() / "package.json"))
      << "gltf-validator not found at " << testing::validatorPackage()
      << ": run scripts/setup (npm install --prefix BUILD/tools/gltf-validator gltf-validator)";
}

TEST(GltfValidator, ExportsHaveNoErrors) {
  const SyntheticShot shot;
  for (engine::KeyMode keys : {engine::KeyMode::kBaked, engine::KeyMode::kSparse})
    for (const char* extension : {".glb", ".gltf"}) {
      engine::GltfExportSettings settings;
      settings.keys = keys;
      settings.camera = engine::Camera{};
      const std::string file = ::testing::TempDir() + "/validate" +
                               (keys == engine::KeyMode::kBaked ? "_baked" : "_sparse") + extension;
      engine::writeGltf(file, shot.models, shot.instances, shot.animation, settings);
      int status = -1;
      const std::string report = validate(file, status);
      EXPECT_EQ(status, 0) << file << ":\n" << report;
      EXPECT_NE(report.find("errors 0 "), std::string::npos) << report;
    }
}

// `intent export` of the shipped task that plans (place_glasses): baked and sparse .glb, and
// the JSON .gltf, each with the skinned human bound to the plan, the chair, the glasses and
// their grasp/release events.
TEST(GltfValidator, PlannedShippedTaskExportsHaveNoErrors) {
  for (const auto& [name, extra] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"planned_baked.glb", {}},
           {"planned_sparse.glb", {"--keys", "sparse"}},
           {"planned_baked.gltf", {}}}) {
    const std::string file = testing::exportPlanned(name, extra);
    ASSERT_FALSE(file.empty()) << name;
    int status = -1;
    const std::string report = validate(file, status);
    EXPECT_EQ(status, 0) << file << ":\n" << report;
    EXPECT_NE(report.find("errors 0 "), std::string::npos) << report;
  }
}

// The check itself fails on a broken file: weights that do not sum to 1.
TEST(GltfValidator, FlagsNonNormalisedWeights) {
  SyntheticShot shot;
  const std::string file = ::testing::TempDir() + "/broken.glb";
  engine::writeGltf(file, shot.models, shot.instances, shot.animation);
  // Rewrite one weight in the binary chunk: find the first (1, 0, 0, 0) float quadruple of
  // the weights accessor and halve it.
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const float one_zero[4] = {1, 0, 0, 0};
  const std::string pattern(reinterpret_cast<const char*>(one_zero), sizeof one_zero);
  const size_t at = bytes.rfind(pattern);
  ASSERT_NE(at, std::string::npos);
  const float half = 0.5f;
  bytes.replace(at, sizeof half, reinterpret_cast<const char*>(&half), sizeof half);
  std::ofstream(file, std::ios::binary) << bytes;
  int status = -1;
  const std::string report = validate(file, status);
  EXPECT_NE(status, 0) << report;
}

}  // namespace
}  // namespace intent
