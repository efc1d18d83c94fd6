// bench_render: one JSON line per case.
//   case "frame":   end-to-end frames/s writing PNGs (draw + read-back on this thread, encode
//                   on the FrameWriter's worker), with the per-stage medians;
//   case "encode":  one 1280x720 frame encoded by libspng (fast and small) and by
//                   stb_image_write (the peer), same pixels, same run.
// Usage: bench_render [--frames N] [--size WxH] [--msaa N] [--shadow-map N] [--no-ground]
// (the last three exist to split the cost by pass)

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

#include "engine/assets/primitives.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  int frames = 48, width = 1280, height = 720, msaa = 4, shadow_map = 2048;
  bool ground = true;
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
    else {
      std::fprintf(stderr,
                   "usage: bench_render [--frames N] [--size WxH] [--msaa N] [--shadow-map N] "
                   "[--no-ground]\n");
      return 2;
    }
  }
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
