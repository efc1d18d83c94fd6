#pragma once
// The renderer: a headless GL context, uploaded models, and a fixed list of passes -
//   1. shadow map: depth of every opaque mesh from the key light (orthographic, fitted to
//      Scene::light_bounds - one frustum for a whole shot, so shadows do not shimmer - or to
//      the scene); the depth of instances marked `still` is rendered once and reused while
//      they and the light stay the same, only moving casters are drawn each frame;
//   2. main pass into a (multisampled) sRGB framebuffer: every opaque mesh, lit by the key
//      light with PCF shadows, a cool sky/warm ground hemisphere fill and a rim light; GPU
//      linear blend skinning (4 weights); then the ground plane (receives shadows, faint
//      10 cm / 1 m grid); then transparent materials (base colour alpha < 1), sorted back to
//      front and blended without writing depth;
//   3. resolve (MSAA -> single sample) and read back to an engine::Image (the main pass is
//      drawn upside down so GL's bottom-first rows arrive top-first: no CPU flip).
// Closed (watertight) meshes are drawn with back faces culled; open ones two-sided.
//
// Ownership/threading: a Renderer owns its GlContext and every GL object; use it on the
// thread that made it. Models are uploaded once and referred to by handle; the CPU copy is
// kept for bounds. Output is deterministic for a given machine and driver.

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "engine/assets/model.hpp"
#include "engine/media/image.hpp"
#include "engine/render/camera.hpp"

namespace intent::engine {

// Fixed settings of a Renderer (sokol-style: the defaults are the shot defaults).
struct RenderSettings {
  int width = 1280;            // [px]
  int height = 720;            // [px]
  int msaa_samples = 4;        // clamped to what the driver offers; 1 = off
  int shadow_map_size = 2048;  // [texels] per side; 0 = no shadows
  Eigen::Vector3f key_light_from{-0.45f, -0.75f, 1.1f};  // direction towards the key light
  float key_light_intensity = 2.0f;
  bool ground = true;                               // draw the ground plane
  float ground_height_m = 0.0f;                     // z of the ground plane
  Eigen::Vector3f background{0.60f, 0.64f, 0.70f};  // linear RGB behind everything
  // Cache the still instances and the ground as a colour + depth layer per camera, and per
  // frame draw only the moving instances over it (and re-shade the still surfaces where the
  // moving casters' shadows can fall). Same pixels as drawing everything; false draws all.
  bool static_layer = true;
  // Preview cuts: cull the back faces of open meshes too (two-sided otherwise: front faces, then
  // back faces), and sample the shadow map once (one hardware 2x2 comparison) instead of four
  // rotated-grid taps.
  bool cull_open_meshes = false;
  int shadow_taps = 4;  // 4 or 1
};

// A handle to an uploaded model.
using ModelHandle = int;

// One model placed in the world, in a pose.
struct SceneInstance {
  ModelHandle model = -1;
  Eigen::Affine3f world_from_model = Eigen::Affine3f::Identity();
  // Model-from-node transform of every node (Pose::worldTransforms()); empty = rest pose.
  std::vector<Eigen::Affine3f> node_transforms;
  // Multiplies every material's base colour (e.g. to mark an object); linear RGBA.
  Eigen::Vector4f tint = Eigen::Vector4f::Ones();
  // Never moves during the shot: its shadow-map depth is cached across frames.
  bool still = false;
};

// What to draw: a list of instances.
struct Scene {
  std::vector<SceneInstance> instances;
  // World box the key light's frustum (and the ground's fade) is fitted to: the bounds of the
  // whole shot over all its frames, so every frame shares one light. Empty = this scene's bounds.
  Eigen::AlignedBox3f light_bounds;
};

// Wall-clock cost of the last render() call, split by stage.
struct RenderTimings {
  double draw_s = 0;      // issuing the shadow and main passes (no glFinish: llvmpipe rasterises on)
  double readback_s = 0;  // resolve + glReadPixels, including the wait for rasterisation to end
};

class Renderer {
 public:
  // Makes the GL context, compiles shaders from shaders/, allocates the render targets.
  // Throws GpuError.
  explicit Renderer(const RenderSettings& settings = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads `model` (meshes, textures); the Renderer keeps a copy for bounds.
  ModelHandle upload(const Model& model);
  const Model& model(ModelHandle handle) const;

  // World-space bounds of everything in `scene`, in its poses (skinning applied on the CPU).
  Eigen::AlignedBox3f bounds(const Scene& scene) const;
  // World-space bounds of one instance in its pose.
  Eigen::AlignedBox3f bounds(const SceneInstance& instance) const;
  // Renders `scene` from `camera` and returns the sRGB image.
  Image render(const Scene& scene, const Camera& camera);

  const RenderSettings& settings() const;
  const RenderTimings& lastTimings() const;
  // "surfaceless: llvmpipe (...), 4.5 (Core Profile) Mesa ..." - for logs and reports.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace intent::engine
