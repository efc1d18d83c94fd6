// `grasps: auto` (issue 14, "How users reach it"; app/auto_grasps.hpp): an object's grasp set
// generated when the shot is loaded, for the scene's hands, cached under $XDG_CACHE_HOME
// (pointed at a fresh folder per test). A second load reads the cache entry (the entry's
// modification time, set back by the test, is untouched, and the load says "cache"), gives the
// same grasps; the key changes with the mesh, the scale, an effector and the options; a
// damaged entry is generated again and rewritten; a cache folder that cannot be made only
// warns; an object without `grasps` gets the same set, and a note.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <fstream>

#include "app/auto_grasps.hpp"
#include "app/grasp_set_reader.hpp"
#include "app/grasps_command.hpp"
#include "app/loaded_shot.hpp"
#include "app/model_cache.hpp"
#include "app/rig_file.hpp"
#include "app/task_script.hpp"
#include "tests/app/run_intent.hpp"
#include "tests/app/temp_cache_home.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = fs::path(INTENT_SOURCE_DIR) / "assets";

// A fresh cache folder per test, as $XDG_CACHE_HOME, and a folder for the test's scripts.
class AutoGrasps : public ::testing::Test {
 protected:
  void SetUp() override {
    home_.emplace("intent-auto-grasps-" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    root_ = home_->root();
  }
  void TearDown() override { home_.reset(); }

  // place_glasses' scene with the glasses' `grasps` line replaced by `grasps_line` (none when
  // empty) and `extra` added to the glasses' entry.
  fs::path script(const std::string& name, const std::string& grasps_line,
                  const std::string& extra = "") {
    const fs::path path = root_ / (name + ".yaml");
    std::ofstream out(path);
    out << "name: " << name << "\n"
        << "props:\n"
        << "  - {name: table, asset: " << (kAssets / "props/table.glb").string()
        << ", position: [0.62, 0, 0]}\n"
        << "  - {name: chair, asset: " << (kAssets / "props/swivel_chair.glb").string()
        << ", position: [0, 0, 0]}\n"
        << "actors:\n"
        << "  - name: human\n"
        << "    asset: " << (kAssets / "human/human.glb").string() << "\n"
        << "    seat: {swivel: true, prop: chair}\n"
        << "    arms: [left, right]\n"
        << "objects:\n"
        << "  - name: glasses\n"
        << "    asset: " << (kAssets / "props/glasses.glb").string() << "\n"
        << (grasps_line.empty() ? "" : "    " + grasps_line + "\n") << extra
        << "    on: {surface: table, at: [-0.27, 0.08], yaw: 0}\n"
        << "tasks:\n"
        << "  - place glasses on table at [-0.30, 0.25]\n";
    return path;
  }

  fs::path cacheFolder() const { return root_ / "cache" / "intent" / "grasps"; }

  std::optional<intent::testing::TempCacheHome> home_;
  fs::path root_;
};

void expectSameGrasps(const planner::GraspSet& a, const planner::GraspSet& b) {
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (size_t i = 0; i < a.grasps.size(); ++i) {
    ASSERT_EQ(a.grasps[i].effectors.size(), b.grasps[i].effectors.size());
    for (size_t e = 0; e < a.grasps[i].effectors.size(); ++e) {
      const auto& x = a.grasps[i].effectors[e];
      const auto& y = b.grasps[i].effectors[e];
      EXPECT_EQ(x.effector, y.effector);
      // Both are the cache file's numbers (the generated set is read back from its text).
      EXPECT_EQ(x.object_from_effector.matrix(), y.object_from_effector.matrix());
      EXPECT_EQ(x.fingers, y.fingers);
    }
  }
}

TEST_F(AutoGrasps, SecondLoadReadsTheCacheEntry) {
  const fs::path s = script("auto", "grasps: auto");
  const LoadedShot first = loadShot(compileTaskScript(s));
  ASSERT_EQ(first.objects.size(), 1u);
  EXPECT_EQ(first.objects[0].grasps_from, "generated");
  ASSERT_FALSE(first.objects[0].grasps.grasps.empty());
  const fs::path entry = first.objects[0].grasps_cache_file;
  ASSERT_TRUE(fs::is_regular_file(entry)) << entry;
  EXPECT_EQ(entry.parent_path(), cacheFolder());
  // The entry is a grasp file in the documented schema.
  EXPECT_EQ(readGraspSet(entry, {}).set.grasps.size(), first.objects[0].grasps.grasps.size());
  // Set its time back an hour: a rewrite would move it to now.
  const auto old_time = fs::last_write_time(entry) - std::chrono::hours(1);
  fs::last_write_time(entry, old_time);

  const LoadedShot second = loadShot(compileTaskScript(s));
  EXPECT_EQ(second.objects[0].grasps_from, "cache");
  EXPECT_EQ(second.objects[0].grasps_cache_file, entry);
  EXPECT_EQ(fs::last_write_time(entry), old_time);
  expectSameGrasps(first.objects[0].grasps, second.objects[0].grasps);
  EXPECT_EQ(second.objects[0].grasps.object, "glasses");
  EXPECT_TRUE(second.notes.empty());  // nothing generated, nothing wrong

  // No `grasps` key: the same set (the same entry), and a note says so.
  const Shot unstated = compileTaskScript(script("unstated", ""));
  ASSERT_EQ(unstated.notes.size(), 1u);
  EXPECT_NE(unstated.notes[0].message.find("object 'glasses' has no 'grasps'"), std::string::npos);
  EXPECT_EQ(unstated.notes[0].where.line, 11);  // the object's entry
  const LoadedShot third = loadShot(unstated);
  EXPECT_EQ(third.objects[0].grasps_from, "cache");
  EXPECT_EQ(third.objects[0].grasps_cache_file, entry);
  // An explicit `grasps: auto` has no note.
  EXPECT_TRUE(compileTaskScript(s).notes.empty());
}

TEST_F(AutoGrasps, KeyFollowsMeshScaleEffectorsAndSettings) {
  ModelCache cache;
  const planner::TriangleMesh mesh = objectMesh(kAssets / "props/glasses.glb", cache);
  const RigFile rig = readRigFile(kAssets / "human/human.rig.yaml");
  const std::vector<planner::GeneratorEffector> hands = {rigHandEffector(rig, "left"),
                                                         rigHandEffector(rig, "right")};
  const planner::GraspGeneratorOptions options;
  const std::string key = graspCacheKey(mesh, 1.0, hands, options);
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(graspCacheKey(mesh, 1.0, hands, options), key);  // a function of its inputs
  // The same mesh read again (another cache) gives the same key.
  ModelCache other;
  EXPECT_EQ(graspCacheKey(objectMesh(kAssets / "props/glasses.glb", other), 1.0, hands, options),
            key);

  planner::TriangleMesh moved = mesh;
  moved.vertices[0].x() += 1e-6;  // a micrometre
  EXPECT_NE(graspCacheKey(moved, 1.0, hands, options), key);
  planner::TriangleMesh renamed = mesh;
  renamed.name = "other_name";
  EXPECT_EQ(graspCacheKey(renamed, 1.0, hands, options), key);  // the name is no geometry

  const planner::TriangleMesh scaled = objectMesh(kAssets / "props/glasses.glb", cache, 1.2);
  EXPECT_NE(graspCacheKey(scaled, 1.2, hands, options), key);
  EXPECT_NE(graspCacheKey(mesh, 1.2, hands, options), key);  // the scale itself counts too

  auto thicker = hands;
  for (auto& l : thicker[0].model.links)
    for (auto& c : l.capsules) c.radius_m += 1e-4;
  EXPECT_NE(graspCacheKey(mesh, 1.0, thicker, options), key);
  const std::vector<planner::GeneratorEffector> scaled_hands = {
      rigHandEffector(scaledRigFile(rig, 1.1), "left"), rigHandEffector(scaledRigFile(rig, 1.1), "right")};
  EXPECT_NE(graspCacheKey(mesh, 1.0, scaled_hands, options), key);
  EXPECT_NE(graspCacheKey(mesh, 1.0, {hands[0]}, options), key);

  planner::GraspGeneratorOptions seed = options, cap = options, threads = options;
  seed.seed = 2;
  cap.max_grasps = 299;
  threads.threads = 1;  // does not change the result, so not the key
  EXPECT_NE(graspCacheKey(mesh, 1.0, hands, seed), key);
  EXPECT_NE(graspCacheKey(mesh, 1.0, hands, cap), key);
  EXPECT_EQ(graspCacheKey(mesh, 1.0, hands, threads), key);
}

TEST_F(AutoGrasps, DamagedEntryIsGeneratedAgain) {
  const fs::path s = script("auto", "grasps: auto");
  const LoadedShot first = loadShot(compileTaskScript(s));
  const fs::path entry = first.objects[0].grasps_cache_file;
  ASSERT_TRUE(fs::is_regular_file(entry));
  const std::string good = testing::readWholeFile(entry);
  // Cut in the middle of the grasps: still YAML, but fewer grasps than its counts say.
  for (const std::string& damaged :
       {good.substr(0, good.size() / 2), std::string("\x01\x02 not: [yaml"), std::string()}) {
    {
      std::ofstream out(entry, std::ios::binary | std::ios::trunc);
      out << damaged;
    }
    const LoadedShot again = loadShot(compileTaskScript(s));
    EXPECT_EQ(again.objects[0].grasps_from, "generated");
    expectSameGrasps(first.objects[0].grasps, again.objects[0].grasps);
    bool warned = false;
    for (const auto& n : again.notes) warned |= n.find("is damaged") != std::string::npos;
    EXPECT_TRUE(warned);
    EXPECT_EQ(testing::readWholeFile(entry), good);  // rewritten whole
  }
}

TEST_F(AutoGrasps, UnwritableCacheFolderOnlyWarns) {
  // XDG_CACHE_HOME is a plain file: no folder can be made under it (even for root).
  { std::ofstream(root_ / "cache") << "a file"; }
  const LoadedShot loaded = loadShot(compileTaskScript(script("auto", "grasps: auto")));
  EXPECT_EQ(loaded.objects[0].grasps_from, "generated");
  EXPECT_FALSE(loaded.objects[0].grasps.grasps.empty());
  EXPECT_TRUE(loaded.objects[0].grasps_cache_file.empty());
  bool warned = false;
  for (const auto& n : loaded.notes) warned |= n.find("cannot write the grasp cache") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST_F(AutoGrasps, CacheFolderFollowsXdg) {
  EXPECT_EQ(graspCacheFolder(), root_ / "cache" / "intent" / "grasps");
  setenv("XDG_CACHE_HOME", "relative/dir", 1);  // not absolute: ignored (XDG spec)
  const char* home = std::getenv("HOME");
  if (home) EXPECT_EQ(graspCacheFolder(), fs::path(home) / ".cache" / "intent" / "grasps");
  unsetenv("XDG_CACHE_HOME");
  if (home) EXPECT_EQ(graspCacheFolder(), fs::path(home) / ".cache" / "intent" / "grasps");
}

TEST_F(AutoGrasps, ObjectNoTaskActsOnIsNotGenerated) {
  fs::path s = script("idle", "grasps: auto");
  // Drop the task: nothing grasps the glasses, nothing is generated.
  std::string text = testing::readWholeFile(s);
  text = text.substr(0, text.find("tasks:"));
  { std::ofstream(s) << text; }
  const LoadedShot loaded = loadShot(compileTaskScript(s));
  EXPECT_EQ(loaded.objects[0].grasps_from, "");
  EXPECT_TRUE(loaded.objects[0].grasps.grasps.empty());
  EXPECT_FALSE(fs::exists(cacheFolder()));
}

}  // namespace
}  // namespace intent::app
