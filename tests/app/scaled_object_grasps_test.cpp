// Issue 15, "a scaled object can be planned for: its grasp set is generated after scaling":
// place_glasses' scene with the glasses at scale 1.2 (outside the few percent where the
// hand-made set's pads still land within the contact tolerance).
// - The hand-made set (made for scale 1) is refused for the scaled glasses, at the script's
//   `scale`, FILE:LINE:COL.
// - `grasps: auto` generates the set for the scaled glasses: it records scale 1.2, and every
//   grasp passes the physical check (pads within 1 mm, nothing else deeper) on the scaled mesh
//   the planner collides with, while on the unscaled mesh (a model 1/1.2 the size) most of them
//   miss - the set is made after scaling, not scaled afterwards.
// Planning it is tested in tests/scenarios (Scenario.PlaceScaledGlassesWithGeneratedGrasps, label
// scenario: it takes seconds): place_glasses at scale 1.2 with `grasps: auto` plans and passes
// the independent validator.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/diagnostic.hpp"
#include "app/grasps_command.hpp"
#include "app/loaded_shot.hpp"
#include "app/model_cache.hpp"
#include "app/rig_file.hpp"
#include "app/task_script.hpp"
#include "tests/app/temp_cache_home.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = fs::path(INTENT_SOURCE_DIR) / "assets";

class ScaledObjectGrasps : public ::testing::Test {
 protected:
  void SetUp() override {
    home_.emplace("intent-scaled-grasps");
    root_ = home_->root();
  }
  void TearDown() override { home_.reset(); }
  // place_glasses.yaml (assets/tasks) with absolute paths, the glasses' grasps and scale given.
  fs::path script(const std::string& grasps) {
    const fs::path path = root_ / "scaled_glasses.yaml";
    std::ofstream out(path);
    out << "name: scaled_glasses\n"
        << "props:\n"
        << "  - {name: table, asset: " << (kAssets / "props/table.glb").string()
        << ", position: [0.62, 0, 0]}\n"
        << "  - {name: chair, asset: " << (kAssets / "props/swivel_chair.glb").string()
        << ", position: [0, 0, 0]}\n"
        << "actors:\n"
        << "  - {name: human, asset: " << (kAssets / "human/human.glb").string()
        << ", seat: {swivel: true, prop: chair}, arms: [left, right]}\n"
        << "objects:\n"
        << "  - name: glasses\n"
        << "    asset: " << (kAssets / "props/glasses.glb").string() << "\n"
        << "    grasps: " << grasps << "\n"
        << "    scale: 1.2\n"
        << "    on: {surface: table, at: [-0.27, 0.08], yaw: 0}\n"
        << "tasks:\n"
        << "  - place glasses on table at [-0.30, 0.25]\n";
    return path;
  }
  std::optional<intent::testing::TempCacheHome> home_;
  fs::path root_;
};

TEST_F(ScaledObjectGrasps, HandMadeSetIsRefused) {
  const fs::path s = script((kAssets / "props/glasses.grasps.yaml").string());
  try {
    compileTaskScript(s);
    FAIL() << "the hand-made set was accepted for the scaled glasses";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, s.string());
    EXPECT_EQ(e.where().line, 11);  // the `scale` key
    EXPECT_NE(std::string(e.what()).find("was made for scale 1"), std::string::npos) << e.what();
  }
}

TEST_F(ScaledObjectGrasps, GeneratedSetIsMadeForTheScaledObject) {
  const LoadedShot loaded = loadShot(compileTaskScript(script("auto")));
  const LoadedObject& glasses = loaded.objects.at(0);
  EXPECT_EQ(glasses.grasps_from, "generated");
  EXPECT_DOUBLE_EQ(glasses.grasps.made_for_scale, 1.2);
  ASSERT_GE(glasses.grasps.grasps.size(), 10u);

  const RigFile rig = readRigFile(kAssets / "human/human.rig.yaml");
  const std::vector<planner::GeneratorEffector> hands = {rigHandEffector(rig, "left"),
                                                         rigHandEffector(rig, "right")};
  // The loaded mesh is the scaled one (what the planner collides with).
  ModelCache cache;
  const planner::TriangleMesh unscaled = objectMesh(kAssets / "props/glasses.glb", cache);
  double loaded_extent = 0, unscaled_extent = 0;
  for (const auto& v : glasses.mesh.vertices) loaded_extent = std::max(loaded_extent, v.norm());
  for (const auto& v : unscaled.vertices) unscaled_extent = std::max(unscaled_extent, v.norm());
  EXPECT_NEAR(loaded_extent / unscaled_extent, 1.2, 1e-6);

  const planner::ContactObject scaled_object(glasses.mesh), unscaled_object(unscaled);
  int hold_scaled = 0, hold_unscaled = 0;
  for (const planner::Grasp& g : glasses.grasps.grasps) {
    hold_scaled += planner::checkGeneratedGrasp(scaled_object, hands, g, 0.001).ok;
    hold_unscaled += planner::checkGeneratedGrasp(unscaled_object, hands, g, 0.001).ok;
  }
  const int n = static_cast<int>(glasses.grasps.grasps.size());
  EXPECT_EQ(hold_scaled, n);
  // A pinch 10 cm from the object's origin lands 1.7 cm off the unscaled model: far beyond 1 mm.
  EXPECT_LE(hold_unscaled, n / 10) << hold_unscaled << " of " << n;
}

}  // namespace
}  // namespace intent::app
