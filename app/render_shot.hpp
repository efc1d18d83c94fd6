#pragma once
// Renders a compiled shot's frames (the `intent render` command's work): PNG frames, an
// H.264 video and a contact sheet, from the shot's engine::Animation.
//
// renderShot takes the Animation from its caller. `intent render` passes the one bound from the
// plan (app/shot_motion.hpp: plan or --plan, time, bind - what `intent export` writes), or
// `--synthetic SECONDS`'s rehearsal motion (app/synthetic_animation.hpp), or stillAnimation()
// - the scene at rest - for `--rest`.

#include <filesystem>
#include <functional>

#include "app/shot.hpp"
#include "app/shot_scene.hpp"
#include "engine/animation/animation.hpp"
#include "engine/render/renderer.hpp"

namespace intent::app {

// How much the renderer does per frame.
enum class RenderQuality {
  kPreview,  // the playblast: no MSAA, a 1024 shadow map sampled once, open meshes one-sided
  kFinal,    // 4x MSAA, 2048 shadow map with PCF
};

// Which frames to render, where, how large and how well.
struct RenderRequest {
  std::filesystem::path output_dir;  // frames go to output_dir/<shot.name>.####.png; empty = none
  int first_frame = 1;               // 1-based, inclusive
  int last_frame = 0;                // inclusive; 0 = the shot's last frame
  int width = 1280;                  // [px]
  int height = 720;                  // [px]
  RenderQuality quality = RenderQuality::kFinal;
  bool resume = false;                  // keep frames already complete in output_dir
  std::filesystem::path video;          // H.264 .mp4 of the frames; empty = none
  std::filesystem::path contact_sheet;  // PNG grid of evenly spaced frames; empty = none
  int contact_sheet_frames = 12;        // thumbnails on the sheet
  // engine::RenderSettings::static_layer: draw the still instances once per shot (the same
  // pixels); false redraws everything every frame (tests compare the two).
  bool static_layer = true;
  // Renderers drawing frames at once, each its own GL context on its own thread (frame N+1 is set
  // up while frame N rasterises); the images are the same for any count. Clamped to the frames.
  int renderers = 2;
};

// What a render did.
struct RenderReport {
  int first_frame = 0, last_frame = 0;  // the range covered
  int rendered = 0;                     // frames drawn
  int skipped = 0;                      // frames kept from an earlier run (--resume)
  engine::Camera camera;                // the camera used (the script's, or the default framing)
  Eigen::AlignedBox3f shot_bounds;      // every instance's bounds over all frames of the shot
};

// Called after each frame is done (drawn, or found complete): (frames done, total).
using FrameProgress = std::function<void(int done, int total)>;

// Every instance's world bounds over all frames of `animation` (still instances once, moving
// ones at every frame, skinning applied): what the default camera frames and the key light's
// frustum is fitted to, for any frame range alike.
Eigen::AlignedBox3f shotBounds(const ShotScene& scene, const engine::Animation& animation);

// The shot's camera for an image of `aspect` (width / height): the script's (near/far fitted to
// `bounds`), else the default framing of `bounds` (engine::frameBounds from the front right,
// above). `intent render` draws through it and `intent export` writes it.
engine::Camera shotCamera(const Shot& shot, const Eigen::AlignedBox3f& bounds, float aspect);

// The renderer settings of a quality at a size.
engine::RenderSettings renderSettings(RenderQuality quality, int width, int height);

// The shot at rest: one frame, no tracks. Without tracks every frame shows the same picture,
// so any frame range may be asked of it.
engine::Animation stillAnimation(double fps);

// Renders frames [first_frame, last_frame] of `animation` over `scene`. The camera is the
// script's, else one framing every instance's bounds over ALL frames of the animation; the
// key light's frustum is fitted once to those bounds (no shimmering; a frame range gives the
// same pixels as the same frames of a full render). Validates the request (InputError) and
// makes the GL context (engine::GpuError) before anything is created; every file is written
// atomically. Throws engine::VideoError when ffmpeg fails.
RenderReport renderShot(const Shot& shot, const ShotScene& scene,
                        const engine::Animation& animation, const RenderRequest& request,
                        const FrameProgress& progress = {});

// loadShotScene + stillAnimation + the above.
RenderReport renderShot(const Shot& shot, const RenderRequest& request,
                        const FrameProgress& progress = {});

}  // namespace intent::app
