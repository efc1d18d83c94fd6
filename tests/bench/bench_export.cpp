// bench_export: one JSON object per line. Times timePlan on the synthetic plan (human reach,
// carry, return; robot move), then writeGltf baked and sparse and writeBvh on the synthetic
// shot (stretched to 10 s at 24 fps), with sizes and key counts; the peer in the same run is
// Blender 3.4 importing each file headless (includes Blender's ~8 s start-up).
// Then the same on the shipped task that plans end to end (place_glasses, "task" in the line):
// planned once (not timed here), then timePlan, bindMotion and the three writers on the real
// plan, each with Blender's import time.
//   build/bench_export [--no-planned]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/shot_motion.hpp"
#include "engine/export/bvh_writer.hpp"
#include "engine/export/gltf_writer.hpp"
#include "planner/motion/timed_plan.hpp"
#include "tests/engine/export/synthetic_shot.hpp"
#include "tests/planner/motion/synthetic_plan.hpp"

namespace {

double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double blenderImport(const std::string& file) {
  const std::string script = std::string(INTENT_SOURCE_DIR) + "/tests/export/blender_positions.py";
  const auto start = std::chrono::steady_clock::now();
  const std::string command = "blender -b --factory-startup --python-exit-code 1 --python '" +
                              script + "' -- '" + file + "' 24 1 leftHand > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return -1;
  return seconds(start);
}

}  // namespace

// place_glasses planned, then timed, bound and written as `intent export` does.
void benchPlanned(const std::string& dir) {
  using namespace intent;
  app::ShotMotionRequest request;
  request.script = std::string(INTENT_SOURCE_DIR) + "/assets/tasks/place_glasses.yaml";
  const app::ShotMotion s = app::buildShotMotion(request);
  if (!s.plan.status.ok()) {
    std::printf("{\"bench\":\"export\",\"task\":\"place_glasses\",\"error\":\"no plan: %s\"}\n",
                s.plan.status.message.c_str());
    return;
  }
  const int runs = 20;
  auto start = std::chrono::steady_clock::now();
  planner::Motion motion;
  for (int i = 0; i < runs; ++i)
    motion = planner::timePlan(s.plan, planner::kinematicsOf(s.problem),
                               app::timingSettingsFor(s.loaded.shot, s.problem));
  const double time_s = seconds(start) / runs;
  start = std::chrono::steady_clock::now();
  engine::Animation animation;
  for (int i = 0; i < runs; ++i) animation = app::bindMotion(s.scene, s.humans, s.problem, motion);
  const double bind_s = seconds(start) / runs;
  std::printf(
      "{\"bench\":\"export\",\"task\":\"place_glasses\",\"case\":\"time_and_bind\","
      "\"segments\":%zu,\"frames\":%d,\"time_seconds\":%.6f,\"bind_seconds\":%.6f,"
      "\"tracks\":%zu}\n",
      s.plan.segments.size(), motion.frameCount(), time_s, bind_s, animation.tracks.size());
  for (engine::KeyMode keys : {engine::KeyMode::kBaked, engine::KeyMode::kSparse}) {
    engine::GltfExportSettings settings;
    settings.keys = keys;
    settings.scene_name = s.loaded.shot.name;
    const std::string name = keys == engine::KeyMode::kBaked ? "baked" : "sparse";
    const std::string file = dir + "/place_glasses_" + name + ".glb";
    start = std::chrono::steady_clock::now();
    const engine::GltfExportReport report =
        engine::writeGltf(file, s.scene.models, s.scene.instances, animation, settings);
    const double write_s = seconds(start);
    std::printf(
        "{\"bench\":\"export\",\"task\":\"place_glasses\",\"case\":\"glb_%s\",\"frames\":%d,"
        "\"seconds\":%.6f,\"bytes\":%zu,\"keys\":%d,\"baked_keys\":%d,"
        "\"blender_import_seconds\":%.3f}\n",
        name.c_str(), animation.frame_count, write_s, report.bytes, report.written_keys,
        report.baked_keys, blenderImport(file));
  }
  const std::string bvh = dir + "/place_glasses.bvh";
  start = std::chrono::steady_clock::now();
  engine::writeBvh(bvh, s.scene.models, s.scene.instances, s.scene.find("human"), animation);
  const double write_s = seconds(start);
  std::printf(
      "{\"bench\":\"export\",\"task\":\"place_glasses\",\"case\":\"bvh\",\"frames\":%d,"
      "\"seconds\":%.6f,\"bytes\":%ju,\"blender_import_seconds\":%.3f}\n",
      animation.frame_count, write_s,
      static_cast<std::uintmax_t>(std::filesystem::file_size(bvh)), blenderImport(bvh));
}

int main(int argc, char** argv) {
  using namespace intent;
  const bool planned = !(argc > 1 && std::string(argv[1]) == "--no-planned");
  {
    planner::testing::SyntheticScene scene;
    planner::TimingSettings settings;
    const auto start = std::chrono::steady_clock::now();
    const int runs = 20;
    planner::Motion motion;
    for (int i = 0; i < runs; ++i)
      motion = planner::timePlan(scene.plan, scene.kinematics(), settings);
    std::printf(
        "{\"bench\":\"export\",\"case\":\"time_plan\",\"segments\":%zu,\"frames\":%d,\"seconds\":%."
        "6f}\n",
        scene.plan.segments.size(), motion.frameCount(), seconds(start) / runs);
  }
  const engine::testing::SyntheticShot shot(240, 24);
  const std::string dir = std::filesystem::temp_directory_path() / "intent_bench_export";
  std::filesystem::create_directories(dir);
  for (engine::KeyMode keys : {engine::KeyMode::kBaked, engine::KeyMode::kSparse}) {
    engine::GltfExportSettings settings;
    settings.keys = keys;
    const std::string name = keys == engine::KeyMode::kBaked ? "baked" : "sparse";
    const std::string file = dir + "/shot_" + name + ".glb";
    const auto start = std::chrono::steady_clock::now();
    const engine::GltfExportReport report =
        engine::writeGltf(file, shot.models, shot.instances, shot.animation, settings);
    const double write_s = seconds(start);
    std::printf(
        "{\"bench\":\"export\",\"case\":\"glb_%s\",\"frames\":240,\"seconds\":%.6f,\"bytes\":%zu,"
        "\"keys\":%d,\"baked_keys\":%d,\"blender_import_seconds\":%.3f}\n",
        name.c_str(), write_s, report.bytes, report.written_keys, report.baked_keys,
        blenderImport(file));
  }
  const std::string bvh = dir + "/shot.bvh";
  const auto start = std::chrono::steady_clock::now();
  engine::writeBvh(bvh, shot.models, shot.instances, shot.human, shot.animation);
  const double write_s = seconds(start);
  std::printf(
      "{\"bench\":\"export\",\"case\":\"bvh\",\"frames\":240,\"seconds\":%.6f,\"bytes\":%ju,"
      "\"blender_import_seconds\":%.3f}\n",
      write_s, static_cast<std::uintmax_t>(std::filesystem::file_size(bvh)), blenderImport(bvh));
  if (planned) benchPlanned(dir);
  return 0;
}
