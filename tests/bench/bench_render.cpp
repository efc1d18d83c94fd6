// bench_render: one JSON line per case.
//   case "frame":   end-to-end frames/s writing PNGs (draw + read-back on this thread, encode
//                   on the FrameWriter's worker), with the per-stage medians (draw = issuing
//                   the passes; read-back includes waiting for llvmpipe to finish them);
//   case "encode":  one 1280x720 frame encoded by engine::encodePng fast ("spng_fast": now
//                   libdeflate) and small (libspng level 6) and by stb_image_write (the peer);
//   case "shot":    a whole shot end to end, as `intent render` does it: the glasses task
//                   compiled and loaded, animated by the synthetic rehearsal motion for S
//                   seconds ("animation":"synthetic": a long shot), every frame rendered
//                   and written - PNGs at preview and final quality, and an H.264 video -
//                   with Blender (Debian, Workbench with shadows, under xvfb-run) rendering
//                   the same shot exported by Intent's glTF writer (models, camera, animation)
//                   at the same size as the peer, and a "shot_vs_blender" line with the ratios.
//                   Every shot line has "render_cpu_ms_per_frame" (this process's CPU, all
//                   threads, for the render alone) and the 1-minute "load" average.
// Usage: bench_render [--frames N] [--size WxH] [--msaa N] [--shadow-map N] [--no-ground]
//                     [--shot-seconds S] [--only-shot] [--no-planned] [--no-blender]
//                     [--blender-frames N] [--planned-task NAME] [--renderers N]
//   case "shot" with "animation":"planned": a shipped task (glasses_on_head, or NAME)
//                   planned, timed and bound (app/shot_motion), all its frames (--no-planned
//                   skips it); "prepare_s" includes planning, "render_fps" excludes it.
//   Every shot line has "renderers" (app::RenderRequest::renderers: GL contexts drawing frames
//   at once, 2 as `intent render`; --renderers sets it) and "cores_used" (render CPU time /
//   render wall time: how much of the machine the render kept busy).
// (--msaa, --shadow-map, --no-ground split the frame case's cost by pass; --shot-seconds 0
// skips the shot cases; the shot is 10 s at 24 frames/s by default)

#include <stb/stb_image_write.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "app/render_shot.hpp"
#include "app/shot_motion.hpp"
#include "app/synthetic_animation.hpp"
#include "app/task_script.hpp"
#include "engine/assets/primitives.hpp"
#include "engine/export/gltf_writer.hpp"
#include "engine/media/frame_writer.hpp"
#include "engine/render/renderer.hpp"

using namespace intent::engine;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// CPU seconds used by this process (all threads: llvmpipe's and the encoder's). Unlike wall time
// it does not grow when other processes compete for the cores.
double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// The 1-minute load average: the machine is shared, so every line says how busy it was.
double loadAverage() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

double seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

// A ~50k-triangle reference scene: a table-like slab, 11 spheres, cylinders, and a skinned
// tube posed per frame (so skinning runs every frame, as it will for a character).
struct ReferenceScene {
  Scene scene;
  size_t triangles = 0;
  Model tube;
  int tube_instance = -1;
};

ReferenceScene buildScene(Renderer& renderer) {
  ReferenceScene r;
  std::vector<Mesh> meshes;
  std::vector<Eigen::Vector3f> colors;
  Mesh slab = makeBox({1.2f, 0.8f, 0.04f});
  for (auto& p : slab.positions) p += Eigen::Vector3f(0, 0, 0.72f);
  meshes.push_back(slab);
  colors.emplace_back(0.45f, 0.3f, 0.18f);
  for (int i = 0; i < 11; ++i) {
    Mesh s = makeSphere(0.07f + 0.01f * static_cast<float>(i % 3), 64);  // 4096 triangles each
    const float a = 2 * std::numbers::pi_v<float> * static_cast<float>(i) / 11;
    for (auto& p : s.positions)
      p += Eigen::Vector3f(0.4f * std::cos(a), 0.25f * std::sin(a), 0.85f);
    meshes.push_back(s);
    colors.emplace_back(0.2f + 0.06f * static_cast<float>(i), 0.3f,
                        0.7f - 0.05f * static_cast<float>(i));
  }
  for (int i = 0; i < 4; ++i) {
    Mesh leg = makeCylinder(0.03f, 0.7f, 48);
    for (auto& p : leg.positions)
      p += Eigen::Vector3f(i % 2 ? 0.55f : -0.55f, i / 2 ? 0.35f : -0.35f, 0);
    meshes.push_back(leg);
    colors.emplace_back(0.3f, 0.3f, 0.32f);
  }
  const Model props = makeModel(meshes, colors, "reference");
  r.triangles += props.triangleCount();
  r.scene.instances.push_back({renderer.upload(props), Eigen::Affine3f::Identity(), {}});
  r.tube = makeSkinnedTube(0.05f, 0.7f, 48, 48);
  r.triangles += r.tube.triangleCount();
  r.tube_instance = static_cast<int>(r.scene.instances.size());
  r.scene.instances.push_back(
      {renderer.upload(r.tube), Eigen::Affine3f(Eigen::Translation3f(0.9f, 0, 0)), {}});
  return r;
}

// Runs a command and returns its stdout.
std::string capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

// The planned shot cases: a shipped task planned, timed and bound (app/shot_motion, what
// `intent render TASK -o DIR` does at the script's 24 frames/s), every frame of its timed motion
// rendered; "prepare_s" is compile + load + plan + time + bind.
void benchPlannedShot(const std::string& name, int width, int height, int renderers) {
  namespace fs = std::filesystem;
  using namespace intent::app;
  const fs::path task = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / (name + ".yaml");
  const fs::path out = fs::temp_directory_path() / "intent_bench_planned_shot";
  struct Case {
    const char* name;
    RenderQuality quality;
    bool video;
  };
  for (const Case& c : {Case{"preview", RenderQuality::kPreview, false},
                        Case{"final", RenderQuality::kFinal, false},
                        Case{"preview", RenderQuality::kPreview, true}}) {
    fs::remove_all(out);
    fs::create_directories(out);
    const auto start = Clock::now();
    const double cpu_start = cpuSeconds();
    ShotMotionRequest motion_request;
    motion_request.script = task;
    const ShotMotion motion = buildShotMotion(motion_request);
    const double prepare_s = seconds(start);
    if (!motion.plan.status.ok()) {
      std::printf(
          "{\"bench\":\"render\",\"case\":\"shot\",\"task\":\"%s\","
          "\"animation\":\"planned\",\"error\":\"no plan: %s\"}\n",
          name.c_str(), motion.plan.status.message.c_str());
      return;
    }
    RenderRequest request;
    request.width = width;
    request.height = height;
    request.quality = c.quality;
    request.renderers = renderers;
    if (c.video)
      request.video = out / "shot.mp4";
    else
      request.output_dir = out / "frames";
    const auto render_start = Clock::now();
    const double render_cpu_start = cpuSeconds();
    const RenderReport report =
        renderShot(motion.loaded.shot, motion.scene, motion.animation, request);
    const double render_s = seconds(render_start);
    const double render_cpu = cpuSeconds() - render_cpu_start;
    const double total = seconds(start);
    const double cpu = cpuSeconds() - cpu_start;
    std::uintmax_t bytes = 0;
    for (const auto& e : fs::recursive_directory_iterator(out))
      if (e.is_regular_file()) bytes += e.file_size();
    std::printf(
        "{\"bench\":\"render\",\"case\":\"shot\",\"task\":\"%s\","
        "\"animation\":\"planned\",\"quality\":\"%s\",\"output\":\"%s\",\"width\":%d,"
        "\"height\":%d,\"shot_s\":%.2f,\"frames\":%d,\"renderers\":%d,\"seconds\":%.2f,"
        "\"prepare_s\":%.2f,\"render_fps\":%.2f,\"fps\":%.2f,\"cpu_ms_per_frame\":%.1f,"
        "\"render_cpu_ms_per_frame\":%.1f,\"cores_used\":%.2f,\"bytes\":%ju,\"load\":%.2f}\n",
        name.c_str(), c.name, c.video ? "mp4" : "png", width, height, motion.motion.duration_s,
        report.rendered, renderers, total, prepare_s, report.rendered / render_s,
        report.rendered / total, 1e3 * cpu / report.rendered, 1e3 * render_cpu / report.rendered,
        render_cpu / render_s, bytes, loadAverage());
    std::fflush(stdout);
  }
  fs::remove_all(out);
}

// The shot cases: the glasses task, S seconds at 24 frames/s, end to end; then Blender
// (Workbench, shadows on) renders the same shot exported by Intent's glTF writer - skinned
// human, props, objects, camera, animation - at the same size, and a last line puts the frame
// rates side by side.
void benchShot(double seconds_of_shot, int width, int height, bool blender, int blender_frames,
               int renderers) {
  namespace fs = std::filesystem;
  using namespace intent::app;
  const fs::path task = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / "glasses_on_head.yaml";
  const fs::path out = fs::temp_directory_path() / "intent_bench_shot";
  struct Case {
    const char* name;
    RenderQuality quality;
    bool video;
  };
  double ours_fps[3] = {0, 0, 0};
  int index = 0;
  for (const Case& c : {Case{"preview", RenderQuality::kPreview, false},
                        Case{"final", RenderQuality::kFinal, false},
                        Case{"preview", RenderQuality::kPreview, true}}) {
    fs::remove_all(out);
    fs::create_directories(out);
    const auto start = Clock::now();
    const double cpu_start = cpuSeconds();
    // The synthetic rehearsal motion (everything moves: arms, fingers, chair, glasses) for a
    // long shot; the planned glasses_on_head is ~4 s (benchPlannedShot).
    Shot shot = compileTaskScript(task);
    shot.fps = 24;
    const ShotScene scene = loadShotScene(shot);
    const intent::engine::Animation animation =
        syntheticAnimation(shot, scene, seconds_of_shot, shot.fps);
    const double prepare_s = seconds(start);
    RenderRequest request;
    request.width = width;
    request.height = height;
    request.quality = c.quality;
    request.renderers = renderers;
    if (c.video)
      request.video = out / "shot.mp4";
    else
      request.output_dir = out / "frames";
    const auto render_start = Clock::now();
    const double render_cpu_start = cpuSeconds();
    const RenderReport report = renderShot(shot, scene, animation, request);
    const double render_cpu = cpuSeconds() - render_cpu_start;
    const double render_s = seconds(render_start);
    const double total = seconds(start);
    const double cpu = cpuSeconds() - cpu_start;
    std::uintmax_t bytes = 0;
    for (const auto& e : fs::recursive_directory_iterator(out))
      if (e.is_regular_file()) bytes += e.file_size();
    ours_fps[index++] = report.rendered / total;
    std::printf(
        "{\"bench\":\"render\",\"case\":\"shot\",\"task\":\"glasses_on_head\","
        "\"animation\":\"synthetic\",\"quality\":\"%s\",\"output\":\"%s\",\"width\":%d,"
        "\"height\":%d,\"shot_s\":%.1f,\"frames\":%d,\"renderers\":%d,\"seconds\":%.2f,"
        "\"prepare_s\":%.2f,\"fps\":%.2f,\"cpu_ms_per_frame\":%.1f,"
        "\"render_cpu_ms_per_frame\":%.1f,\"cores_used\":%.2f,\"cpu_bound_fps_2_cores\":%.1f,"
        "\"bytes\":%ju,\"load\":%.2f}\n",
        c.name, c.video ? "mp4" : "png", width, height, seconds_of_shot, report.rendered, renderers,
        total, prepare_s, report.rendered / total, 1e3 * cpu / report.rendered,
        1e3 * render_cpu / report.rendered, render_cpu / render_s, 2.0 * report.rendered / cpu,
        bytes, loadAverage());
    std::fflush(stdout);
  }
  fs::remove_all(out);
  if (!blender) return;
  // The peer: Blender renders the shot Intent exports (what an animator opens in Blender).
  Shot shot = compileTaskScript(task);
  shot.fps = 24;
  const ShotScene scene = loadShotScene(shot);
  const intent::engine::Animation animation =
      syntheticAnimation(shot, scene, seconds_of_shot, shot.fps);
  fs::create_directories(out);
  const fs::path glb = out / "shot.glb";
  intent::engine::GltfExportSettings settings;
  settings.aspect = static_cast<float>(width) / static_cast<float>(height);
  settings.camera = shotCamera(shot, shotBounds(scene, animation), settings.aspect);
  settings.scene_name = shot.name;
  intent::engine::writeGltf(glb, scene.models, scene.instances, animation, settings);
  const std::string command =
      "xvfb-run -a -s '-screen 0 1280x1024x24' blender -b --factory-startup "
      "--python-exit-code 1 --python '" +
      (fs::path(INTENT_SOURCE_DIR) / "tests" / "bench" / "blender_workbench.py").string() +
      "' -- '" + out.string() + "' " + std::to_string(blender_frames) + " " +
      std::to_string(width) + " " + std::to_string(height) + " 24 '" + glb.string() + "'";
  const std::string output = capture(command + " 2>/dev/null");
  const size_t at = output.rfind("{\"blender_frames\"");
  if (at == std::string::npos) {
    std::printf(
        "{\"bench\":\"render\",\"case\":\"shot_blender\",\"error\":\"blender did not "
        "report (is blender and xvfb installed?)\"}\n");
  } else {
    std::string line = output.substr(at, output.find('\n', at) - at);
    std::printf(
        "{\"bench\":\"render\",\"case\":\"shot_blender\",\"task\":\"glasses_on_head\","
        "\"scene\":\"the shot exported by intent's glTF writer (skinned, animated, camera)\","
        "\"width\":%d,\"height\":%d,\"load\":%.2f,%s\n",
        width, height, loadAverage(), line.substr(1).c_str());
    const size_t fps_at = line.find("\"blender_fps\": ");
    const double blender_fps =
        fps_at == std::string::npos ? 0 : std::atof(line.c_str() + fps_at + 15);
    if (blender_fps > 0)
      std::printf(
          "{\"bench\":\"render\",\"case\":\"shot_vs_blender\",\"task\":\"glasses_on_head\","
          "\"width\":%d,\"height\":%d,\"intent_preview_fps\":%.2f,\"intent_final_fps\":%.2f,"
          "\"intent_video_fps\":%.2f,\"blender_workbench_fps\":%.3f,\"preview_ratio\":%.1f,"
          "\"final_ratio\":%.1f,\"load\":%.2f}\n",
          width, height, ours_fps[0], ours_fps[1], ours_fps[2], blender_fps,
          ours_fps[0] / blender_fps, ours_fps[1] / blender_fps, loadAverage());
  }
  fs::remove_all(out);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 48, width = 1280, height = 720, msaa = 4, shadow_map = 2048;
  bool ground = true, only_shot = false, blender = true, planned = true;
  double shot_seconds = 10;
  int blender_frames = 6, renderers = intent::app::RenderRequest{}.renderers;
  std::string planned_task = "glasses_on_head";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--frames" && i + 1 < argc)
      frames = std::atoi(argv[++i]);
    else if (arg == "--size" && i + 1 < argc)
      std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (arg == "--msaa" && i + 1 < argc)
      msaa = std::atoi(argv[++i]);
    else if (arg == "--shadow-map" && i + 1 < argc)
      shadow_map = std::atoi(argv[++i]);
    else if (arg == "--no-ground")
      ground = false;
    else if (arg == "--shot-seconds" && i + 1 < argc)
      shot_seconds = std::atof(argv[++i]);
    else if (arg == "--only-shot")
      only_shot = true;
    else if (arg == "--no-planned")
      planned = false;
    else if (arg == "--no-blender")
      blender = false;
    else if (arg == "--blender-frames" && i + 1 < argc)
      blender_frames = std::atoi(argv[++i]);
    else if (arg == "--planned-task" && i + 1 < argc)
      planned_task = argv[++i];
    else if (arg == "--renderers" && i + 1 < argc)
      renderers = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr,
                   "usage: bench_render [--frames N] [--size WxH] [--msaa N] [--shadow-map N] "
                   "[--no-ground] [--shot-seconds S] [--only-shot] [--no-planned] [--no-blender] "
                   "[--blender-frames N] [--planned-task NAME] [--renderers N]\n");
      return 2;
    }
  }
  if (planned) benchPlannedShot(planned_task, width, height, renderers);
  if (shot_seconds > 0) benchShot(shot_seconds, width, height, blender, blender_frames, renderers);
  if (only_shot) return 0;
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.msaa_samples = msaa;
  settings.shadow_map_size = shadow_map;
  settings.ground = ground;
  Renderer renderer(settings);
  ReferenceScene ref = buildScene(renderer);
  Camera camera;
  camera.position = {2.0f, -2.2f, 1.7f};
  camera.look_at = {0.2f, 0, 0.7f};

  const auto out = std::filesystem::temp_directory_path() / "intent_bench_render";
  std::filesystem::create_directories(out);
  std::vector<double> draw, readback;
  Image last;
  const auto start = Clock::now();
  const double cpu_start = cpuSeconds();
  {
    FrameWriter writer;
    for (int f = 0; f < frames; ++f) {
      Pose pose(ref.tube);
      pose.setLocalRotation(2, Eigen::Quaternionf(Eigen::AngleAxisf(0.05f * static_cast<float>(f),
                                                                    Eigen::Vector3f::UnitX())));
      ref.scene.instances[static_cast<size_t>(ref.tube_instance)].node_transforms =
          pose.worldTransforms();
      Image image = renderer.render(ref.scene, camera);
      draw.push_back(renderer.lastTimings().draw_s);
      readback.push_back(renderer.lastTimings().readback_s);
      if (f + 1 == frames) last = image;
      char name[32];
      std::snprintf(name, sizeof name, "bench.%04d.png", f + 1);
      writer.push(out / name, std::move(image));
    }
    writer.finish();
    const double total = seconds(start);
    const double cpu = cpuSeconds() - cpu_start;
    std::printf(
        "{\"bench\":\"render\",\"case\":\"frame\",\"renderer\":\"%s\",\"width\":%d,\"height\":%d,"
        "\"msaa\":%d,\"shadow_map\":%d,\"ground\":%s,\"triangles\":%zu,\"frames\":%d,\"fps\":%.2f,"
        "\"draw_ms_median\":%.2f,\"readback_ms_median\":%.2f,"
        "\"encode_ms_mean\":%.2f,\"cpu_ms_per_frame\":%.2f}\n",
        renderer.description().c_str(), width, height, msaa, shadow_map, ground ? "true" : "false",
        ref.triangles, frames, frames / total, 1e3 * median(draw), 1e3 * median(readback),
        1e3 * writer.busySeconds() / frames, 1e3 * cpu / frames);
  }

  // Encoders on the same pixels, one thread each, several repetitions.
  const auto timeEncoder = [&](auto&& encode) {
    std::vector<double> t;
    size_t bytes = 0;
    for (int i = 0; i < 5; ++i) {
      const auto s = Clock::now();
      bytes = encode();
      t.push_back(seconds(s));
    }
    return std::make_pair(median(t), bytes);
  };
  const auto spng_fast = timeEncoder([&] { return encodePng(last, PngEffort::kFast).size(); });
  const auto spng_small = timeEncoder([&] { return encodePng(last, PngEffort::kSmall).size(); });
  const auto stb = timeEncoder([&] {
    std::vector<unsigned char> png;
    stbi_write_png_to_func(
        [](void* context, void* data, int size) {
          auto* bytes = static_cast<std::vector<unsigned char>*>(context);
          bytes->insert(bytes->end(), static_cast<unsigned char*>(data),
                        static_cast<unsigned char*>(data) + size);
        },
        &png, width, height, 3, last.rgb.data(), width * 3);
    return png.size();
  });
  std::printf(
      "{\"bench\":\"render\",\"case\":\"encode\",\"width\":%d,\"height\":%d,\"spng_fast_ms\":%.2f,"
      "\"spng_fast_bytes\":%zu,\"spng_small_ms\":%.2f,\"spng_small_bytes\":%zu,\"stb_ms\":%.2f,"
      "\"stb_bytes\":%zu,"
      "\"stb_over_spng_fast\":%.2f}\n",
      width, height, 1e3 * spng_fast.first, spng_fast.second, 1e3 * spng_small.first,
      spng_small.second, 1e3 * stb.first, stb.second, stb.first / spng_fast.first);
  std::filesystem::remove_all(out);
  return 0;
}
