// bench_export: one JSON object per line. Times timePlan on the synthetic plan (human reach,
// carry, return; robot move), then writeGltf baked and sparse and writeBvh on the synthetic
// shot (stretched to 10 s at 24 fps), with sizes and key counts; the peer in the same run is
// Blender 3.4 importing each file headless (includes Blender's ~8 s start-up).
//   build/bench_export
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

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

int main() {
  using namespace intent;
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
  return 0;
}
